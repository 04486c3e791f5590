//! The wasm build's kernels against the scalar reference, bit for bit, on
//! blocks whose every entry differs (a swapped or misplaced lane changes
//! some output), across magnitudes and with signed zeros.

#[cfg(target_feature = "simd128")]
use super::{scalar, simd128, Block};

#[test]
fn wasm_builds_have_simd128() {
    // `.cargo/config.toml` turns it on for both wasm32 targets; a RUSTFLAGS
    // in the environment would silently override that (and this test then
    // does not build).
    const {
        assert!(
            cfg!(target_feature = "simd128"),
            "wasm32 built without simd128: is RUSTFLAGS set?"
        )
    };
}

/// xorshift64*: deterministic entries of mixed sign and magnitude, with an
/// occasional ±0.
#[cfg(target_feature = "simd128")]
struct Entries(u64);

#[cfg(target_feature = "simd128")]
impl Entries {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        match u % 17 {
            0 => 0.0,
            1 => -0.0,
            _ => {
                let mantissa = (u >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                mantissa * f64::powi(2.0, (u % 61) as i32 - 30)
            }
        }
    }
    fn block(&mut self) -> Block {
        std::array::from_fn(|_| self.next())
    }
    fn vector(&mut self) -> [f64; 3] {
        std::array::from_fn(|_| self.next())
    }
}

#[cfg(target_feature = "simd128")]
fn bits<const N: usize>(b: &[f64; N]) -> [u64; N] {
    b.map(f64::to_bits)
}

#[cfg(target_feature = "simd128")]
#[test]
fn simd128_kernels_give_the_scalar_bits() {
    let mut e = Entries(0x9e37_79b9_7f4a_7c15);
    for round in 0..2000 {
        let (m, x, a, yt) = (e.block(), e.block(), e.block(), e.block());
        assert_eq!(
            bits(&simd128::lower_mul_t::<3>(&m, &x)),
            bits(&scalar::lower_mul_t::<3>(&m, &x)),
            "lower_mul_t::<3>, round {round}"
        );
        assert_eq!(
            bits(&simd128::lower_mul_t::<2>(&m, &x)),
            bits(&scalar::lower_mul_t::<2>(&m, &x)),
            "lower_mul_t::<2>, round {round}"
        );
        let (mut p, mut q) = (x, x);
        simd128::sub_mul_t::<3>(&mut p, &a, &yt);
        scalar::sub_mul_t::<3>(&mut q, &a, &yt);
        assert_eq!(bits(&p), bits(&q), "sub_mul_t::<3>, round {round}");
        let (mut p, mut q) = (x, x);
        simd128::sub_mul_t::<2>(&mut p, &a, &yt);
        scalar::sub_mul_t::<2>(&mut q, &a, &yt);
        assert_eq!(bits(&p), bits(&q), "sub_mul_t::<2>, round {round}");
        let (mut p, mut q) = (x, x);
        simd128::sub_gram_lower::<3>(&mut p, &yt);
        scalar::sub_gram_lower::<3>(&mut q, &yt);
        assert_eq!(bits(&p), bits(&q), "sub_gram_lower::<3>, round {round}");
        let (mut p, mut q) = (x, x);
        simd128::sub_gram_lower::<2>(&mut p, &yt);
        scalar::sub_gram_lower::<2>(&mut q, &yt);
        assert_eq!(bits(&p), bits(&q), "sub_gram_lower::<2>, round {round}");
        let (w, y) = (e.vector(), e.vector());
        let (mut p, mut q) = (w, w);
        simd128::sub_apply(&mut p, &a, &y);
        scalar::sub_apply(&mut q, &a, &y);
        assert_eq!(bits(&p), bits(&q), "sub_apply, round {round}");
        let (mut p, mut q) = (w, w);
        simd128::sub_apply_t(&mut p, &a, &y);
        scalar::sub_apply_t(&mut q, &a, &y);
        assert_eq!(bits(&p), bits(&q), "sub_apply_t, round {round}");
    }
}
