//! Transcendental functions, in one place.
//!
//! `std`'s `sin`/`cos`/`atan2` call the platform's libm, which differs in the
//! last bit between glibc and wasm32. Routing every call through the pure-Rust
//! `libm` crate makes a solve bit-identical natively and in the browser.

use std::f64::consts::{PI, TAU};

#[inline]
pub fn sin_cos(theta: f64) -> (f64, f64) {
    (libm::sin(theta), libm::cos(theta))
}

#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[inline]
pub fn ln_1p(x: f64) -> f64 {
    libm::log1p(x)
}

/// Wraps an angle to (−π, π], the one convention for every angle in Springs.
///
/// Angles already in range come back unchanged (no rounding through `+ π`).
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI {
        r + TAU
    } else {
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_identity_in_range_and_lands_in_half_open_interval() {
        for a in [0.0, 1e-20, -1e-20, 1.0, -3.0, PI, -PI + 1e-12] {
            assert_eq!(wrap_angle(a), a);
        }
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(TAU + 0.5) - 0.5).abs() < 1e-12);
        assert!((wrap_angle(-TAU - 0.5) + 0.5).abs() < 1e-12);
        for k in -50..50 {
            let w = wrap_angle(0.3 + k as f64 * 1.7);
            assert!(w > -PI && w <= PI, "{w}");
        }
        assert!(wrap_angle(1e300).is_finite());
    }
}
