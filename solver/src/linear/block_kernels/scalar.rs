//! The kernels one scalar at a time: the reference, and what every build
//! but wasm32 + simd128 runs.

use super::{Block, ZERO};

/// `(M x)ᵀ` for lower-triangular `M`, each of x's first `DK` columns (no
/// dependent chain: the columns' rows are independent products; the
/// padding columns stay zero).
#[inline(always)]
pub(crate) fn lower_mul_t<const DK: usize>(m: &Block, x: &Block) -> Block {
    let mut yt = ZERO;
    for c in 0..DK {
        let (x0, x1, x2) = (x[3 * c], x[3 * c + 1], x[3 * c + 2]);
        yt[c] = m[0] * x0;
        yt[c + 3] = m[1] * x0 + m[4] * x1;
        yt[c + 6] = m[2] * x0 + m[5] * x1 + m[8] * x2;
    }
    yt
}

/// `x ← x − A·Y` where `A` holds `L_IJ` stored as (I rows, J columns), and
/// `yt = Yᵀ`, `Y = L_JJ⁻¹ x_J` (J rows, K columns); only K's first `DK`
/// columns (the rest are padding).
#[inline(always)]
pub(crate) fn sub_mul_t<const DK: usize>(x: &mut Block, a: &Block, yt: &Block) {
    for c in 0..DK {
        for k in 0..3 {
            let ykc = yt[c + 3 * k];
            for r in 0..3 {
                x[r + 3 * c] -= a[r + 3 * k] * ykc;
            }
        }
    }
}

/// `d ← d − Yᵀ Y` on the lower triangle (the only part `chol_3` reads)
/// of the leading `DK × DK` block (the rest is padding), with `yt = Yᵀ`.
#[inline(always)]
pub(crate) fn sub_gram_lower<const DK: usize>(d: &mut Block, yt: &Block) {
    for c in 0..DK {
        for r in c..DK {
            let mut s = 0.0;
            for k in 0..3 {
                s += yt[r + 3 * k] * yt[c + 3 * k];
            }
            d[r + 3 * c] -= s;
        }
    }
}

/// `w ← w − L y` (the forward solve's update of a later block).
#[inline(always)]
pub(crate) fn sub_apply(w: &mut [f64; 3], l: &Block, y: &[f64; 3]) {
    for c in 0..3 {
        for (r, wr) in w.iter_mut().enumerate() {
            *wr -= l[r + 3 * c] * y[c];
        }
    }
}

/// `v ← v − Lᵀ x` (the backward solve's gather from a later block).
#[inline(always)]
pub(crate) fn sub_apply_t(v: &mut [f64; 3], l: &Block, x: &[f64; 3]) {
    for (c, vc) in v.iter_mut().enumerate() {
        for (r, xr) in x.iter().enumerate() {
            *vc -= l[r + 3 * c] * xr;
        }
    }
}
