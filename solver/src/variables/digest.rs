//! A fingerprint of an estimate: FNV-1a (64 bit) over the IEEE 754 bits of
//! every stored number, so two estimates share a digest only when they are
//! bit-identical (`0.0` and `-0.0` differ, as do two NaN payloads).
//!
//! This is what the determinism test compares between the native build and
//! the wasm build (`wasm/tests/determinism.rs`): one place, one definition.
//!
//! ```
//! use springs_solver::{Se2, Values};
//! let a = Values { poses: vec![Se2::new(1.0, 2.0, 0.5)], ..Values::new() };
//! let mut b = a.clone();
//! assert_eq!(a.digest(), b.digest());
//! b.poses[0] = Se2::new(1.0, 2.0 + f64::EPSILON * 2.0, 0.5);
//! assert_ne!(a.digest(), b.digest());
//! ```

use super::Values;

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a over 64-bit words, byte by byte (little-endian, so the same on
/// every target).
#[derive(Clone, Copy, Debug)]
struct Fnv(u64);

impl Fnv {
    fn word(&mut self, w: u64) {
        for byte in w.to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(FNV_PRIME);
        }
    }

    fn number(&mut self, x: f64) {
        self.word(x.to_bits());
    }
}

impl Values {
    /// FNV-1a of the bits of every stored coordinate: the counts of poses,
    /// landmarks and scalars, then each pose's `x, y, cos θ, sin θ` (the
    /// rotation as stored, not a recomputed angle), each landmark's `x, y`,
    /// each scalar.
    pub fn digest(&self) -> u64 {
        let mut h = Fnv(FNV_OFFSET);
        for n in [self.poses.len(), self.landmarks.len(), self.scalars.len()] {
            h.word(n as u64);
        }
        for p in &self.poses {
            let r = p.rotation();
            for x in [p.x(), p.y(), r.cos(), r.sin()] {
                h.number(x);
            }
        }
        for m in &self.landmarks {
            h.number(m.x);
            h.number(m.y);
        }
        for &s in &self.scalars {
            h.number(s);
        }
        h.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_of_the_empty_estimate_matches_a_hand_computation() {
        // Three zero words (the counts) hashed byte by byte from the offset.
        let mut want = FNV_OFFSET;
        for _ in 0..24 {
            want = want.wrapping_mul(FNV_PRIME); // 0 xor'ed in changes nothing
        }
        assert_eq!(Values::new().digest(), want);
    }

    #[test]
    fn the_sign_of_zero_and_the_layout_count() {
        let a = Values::from_scalars(vec![0.0]);
        let b = Values::from_scalars(vec![-0.0]);
        assert_ne!(a.digest(), b.digest());
        // Same numbers, different kinds: the counts tell them apart.
        let s = Values::from_scalars(vec![1.0, 2.0]);
        let l = Values {
            landmarks: vec![nalgebra::Vector2::new(1.0, 2.0)],
            ..Values::new()
        };
        assert_ne!(s.digest(), l.digest());
    }
}
