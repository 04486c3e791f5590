//! The kernels two `f64` lanes at a time (wasm32 `simd128`): the scalar
//! code's products in its order, mul then add or subtract per lane, so the
//! results are the scalar path's bits. Blocks go in and out through
//! `f64x2` and `f64x2_extract_lane` (safe: no `v128_load`), which the
//! compiler turns into whole-vector loads and stores where the two lanes
//! are neighbours in memory; each kernel picks its lanes so that they are.

use core::arch::wasm32::{
    f64x2, f64x2_add, f64x2_extract_lane, f64x2_mul, f64x2_splat, f64x2_sub, v128,
};

use super::{Block, ZERO};

#[inline(always)]
fn lanes(v: v128) -> [f64; 2] {
    [f64x2_extract_lane::<0>(v), f64x2_extract_lane::<1>(v)]
}

/// `v − a·b` per lane.
#[inline(always)]
fn sub_mul(v: v128, a: v128, b: v128) -> v128 {
    f64x2_sub(v, f64x2_mul(a, b))
}

/// `(M x)ᵀ`: columns 0 and 1 of `x` in the two lanes (rows of `yt`),
/// column 2 scalar when `DK` is 3.
#[inline(always)]
pub(crate) fn lower_mul_t<const DK: usize>(m: &Block, x: &Block) -> Block {
    const { assert!(DK == 2 || DK == 3) };
    let (x0, x1, x2) = (f64x2(x[0], x[3]), f64x2(x[1], x[4]), f64x2(x[2], x[5]));
    let (m0, m1, m2) = (f64x2_splat(m[0]), f64x2_splat(m[1]), f64x2_splat(m[2]));
    let (m4, m5, m8) = (f64x2_splat(m[4]), f64x2_splat(m[5]), f64x2_splat(m[8]));
    let r0 = f64x2_mul(m0, x0);
    let r1 = f64x2_add(f64x2_mul(m1, x0), f64x2_mul(m4, x1));
    let r2 = f64x2_add(
        f64x2_add(f64x2_mul(m2, x0), f64x2_mul(m5, x1)),
        f64x2_mul(m8, x2),
    );
    let mut yt = ZERO;
    [yt[0], yt[1]] = lanes(r0);
    [yt[3], yt[4]] = lanes(r1);
    [yt[6], yt[7]] = lanes(r2);
    if DK == 3 {
        let (x0, x1, x2) = (x[6], x[7], x[8]);
        yt[2] = m[0] * x0;
        yt[5] = m[1] * x0 + m[4] * x1;
        yt[8] = m[2] * x0 + m[5] * x1 + m[8] * x2;
    }
    yt
}

/// `x ← x − A·Y`: rows 0 and 1 of each column of `x` in the two lanes,
/// row 2 scalar.
#[inline(always)]
pub(crate) fn sub_mul_t<const DK: usize>(x: &mut Block, a: &Block, yt: &Block) {
    const { assert!(DK == 2 || DK == 3) };
    let a01 = [f64x2(a[0], a[1]), f64x2(a[3], a[4]), f64x2(a[6], a[7])];
    for c in 0..DK {
        let mut v = f64x2(x[3 * c], x[3 * c + 1]);
        let mut s = x[3 * c + 2];
        for (k, &ak) in a01.iter().enumerate() {
            let ykc = yt[c + 3 * k];
            v = sub_mul(v, ak, f64x2_splat(ykc));
            s -= a[2 + 3 * k] * ykc;
        }
        [x[3 * c], x[3 * c + 1]] = lanes(v);
        x[3 * c + 2] = s;
    }
}

/// `d ← d − Yᵀ Y` on the lower triangle. `DK` = 3: entries (1,0)–(2,0),
/// (1,1)–(2,1) and (0,0)–(2,2) in lanes; `DK` = 2: (0,0)–(1,0) in lanes,
/// (1,1) scalar.
#[inline(always)]
pub(crate) fn sub_gram_lower<const DK: usize>(d: &mut Block, yt: &Block) {
    const { assert!(DK == 2 || DK == 3) };
    let zero = f64x2_splat(0.0);
    if DK == 3 {
        let (mut c0, mut c1, mut diag) = (zero, zero, zero);
        for k in 0..3 {
            let (y0, y1, y2) = (yt[3 * k], yt[3 * k + 1], yt[3 * k + 2]);
            let y12 = f64x2(y1, y2);
            let y02 = f64x2(y0, y2);
            c0 = f64x2_add(c0, f64x2_mul(y12, f64x2_splat(y0)));
            c1 = f64x2_add(c1, f64x2_mul(y12, f64x2_splat(y1)));
            diag = f64x2_add(diag, f64x2_mul(y02, y02));
        }
        [d[1], d[2]] = lanes(f64x2_sub(f64x2(d[1], d[2]), c0));
        [d[4], d[5]] = lanes(f64x2_sub(f64x2(d[4], d[5]), c1));
        [d[0], d[8]] = lanes(f64x2_sub(f64x2(d[0], d[8]), diag));
    } else {
        let mut c0 = zero;
        let mut s11 = 0.0;
        for k in 0..3 {
            let (y0, y1) = (yt[3 * k], yt[3 * k + 1]);
            c0 = f64x2_add(c0, f64x2_mul(f64x2(y0, y1), f64x2_splat(y0)));
            s11 += y1 * y1;
        }
        [d[0], d[1]] = lanes(f64x2_sub(f64x2(d[0], d[1]), c0));
        d[4] -= s11;
    }
}

/// `w ← w − L y`: rows 0 and 1 in lanes, row 2 scalar.
#[inline(always)]
pub(crate) fn sub_apply(w: &mut [f64; 3], l: &Block, y: &[f64; 3]) {
    let mut v = f64x2(w[0], w[1]);
    let mut s = w[2];
    for c in 0..3 {
        v = sub_mul(v, f64x2(l[3 * c], l[3 * c + 1]), f64x2_splat(y[c]));
        s -= l[2 + 3 * c] * y[c];
    }
    [w[0], w[1]] = lanes(v);
    w[2] = s;
}

/// `v ← v − Lᵀ x`: entries 0 and 1 of `v` in lanes, entry 2 scalar.
#[inline(always)]
pub(crate) fn sub_apply_t(v: &mut [f64; 3], l: &Block, x: &[f64; 3]) {
    let mut p = f64x2(v[0], v[1]);
    let mut s = v[2];
    for (r, &xr) in x.iter().enumerate() {
        p = sub_mul(p, f64x2(l[r], l[r + 3]), f64x2_splat(xr));
        s -= l[r + 6] * xr;
    }
    [v[0], v[1]] = lanes(p);
    v[2] = s;
}
