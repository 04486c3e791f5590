//! The block Cholesky's inner products on zero-padded 3×3 blocks
//! (column-major, `b[r + 3c]`), written twice: `scalar` everywhere, and
//! `simd128` — the same products in the same order, two `f64` lanes at a
//! time — when the build targets wasm32 with the `simd128` feature (see
//! `.cargo/config.toml`). Natively LLVM pairs the scalar code into SSE2 by
//! itself; for wasm it does not, so the lanes are written out.
//!
//! Both paths give the same bits: every lane does exactly the scalar
//! multiply, then the scalar add or subtract, in the scalar order (wasm has
//! no fused multiply-add to change a rounding). The tests below compare the
//! two bit for bit on the wasm build.

/// A zero-padded 3×3 block, column-major: `b[r + 3c]`.
pub(super) type Block = [f64; 9];

pub(super) const ZERO: Block = [0.0; 9];

#[cfg(any(test, not(all(target_arch = "wasm32", target_feature = "simd128"))))]
mod scalar;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd128;

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
pub(super) use scalar::{lower_mul_t, sub_apply, sub_apply_t, sub_gram_lower, sub_mul_t};
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(super) use simd128::{lower_mul_t, sub_apply, sub_apply_t, sub_gram_lower, sub_mul_t};

#[cfg(all(test, target_arch = "wasm32"))]
mod tests;
