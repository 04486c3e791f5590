//! Block sparse Cholesky over the variables' 3×3 blocks: symbolic once,
//! numeric per iteration, up-looking (one block row of L at a time).
//!
//! Every variable here has at most [`MAX_DIM`](crate::factors::MAX_DIM) = 3
//! scalars, so each block of L is stored as a zero-padded 3×3 array (the
//! padded diagonal of `L_KK` is 1): the inner loops are fixed-size and
//! unrolled, with no index lookups per scalar. The row patterns of L, the
//! slot each entry lands in, and where every value of Ω is scattered are
//! all computed once by [`BlockCholesky::analyze`], so a factorization
//! touches no index structure it has to build and allocates nothing. The
//! block products are in `linear/block_kernels/` (scalar,
//! and two lanes at a time for wasm32 + simd128, bit for bit the same).
//!
//! It needs an elimination order that keeps each variable's scalars
//! together (any variable ordering does); faer's scalar AMD does not, and
//! goes through faer.

use super::block_kernels::{
    lower_mul_t, sub_apply, sub_apply_t, sub_gram_lower, sub_mul_t, Block, ZERO,
};
use super::cholesky::{FactorizeError, PIVOT_TOLERANCE};
use super::OmegaPattern;

#[derive(Clone, Debug)]
pub(crate) struct BlockCholesky {
    /// Scalars of each block, in elimination order.
    dims: Vec<usize>,
    /// Natural offset of each block's first scalar, in elimination order.
    offsets: Vec<usize>,
    /// Off-diagonal blocks of L by block column, rows increasing.
    col_ptr: Vec<usize>,
    rows: Vec<u32>,
    /// Row K of L: `(J, slot)` for every J < K with `L_KJ ≠ 0`, J increasing.
    row_ptr: Vec<usize>,
    row_cols: Vec<u32>,
    row_slots: Vec<u32>,
    /// Block column K of Ω: `(target in x, slot in Ω's values)`.
    scatter_ptr: Vec<usize>,
    scatter: Vec<(u32, u32)>,
    /// Ω's diagonal slot of each scalar of each block (for the pivot test).
    diag_slots: Vec<[usize; 3]>,
    /// Numeric values: `L_IJ` (rows I's scalars, columns J's), and of each
    /// diagonal block only `L_KK⁻¹` (lower triangular): the factorization's
    /// inner loop and both triangular solves multiply by it instead of
    /// dividing.
    values: Vec<Block>,
    inverse: Vec<Block>,
    /// Dense accumulator, one block per block row (kept zero between rows).
    x: Vec<Block>,
}

impl BlockCholesky {
    /// Symbolic analysis when `perm_fwd` (elimination position → natural
    /// scalar) keeps every variable's scalars consecutive and in order;
    /// `None` otherwise.
    pub fn analyze(pattern: &OmegaPattern, perm_fwd: &[usize]) -> Option<Self> {
        let index = pattern.index();
        let n = pattern.dim();
        let nb = index.num_variables();
        if perm_fwd.len() != n {
            return None;
        }
        // Scalar → (variable, component), once (`variable_of_scalar` scans).
        let mut owner = vec![(0usize, 0usize); n];
        for v in 0..nb {
            for q in 0..index.dim(v) {
                *owner.get_mut(index.offset(v) + q)? = (v, q);
            }
        }
        let owner_of = |s: usize| owner.get(s).copied();
        // Block order: position K → natural variable.
        let mut order = Vec::with_capacity(nb);
        let mut k = 0;
        while k < n {
            let (v, comp) = owner_of(perm_fwd[k])?;
            let d = index.dim(v);
            if comp != 0 || d == 0 || d > 3 || k + d > n {
                return None;
            }
            for q in 0..d {
                if perm_fwd[k + q] != index.offset(v) + q {
                    return None;
                }
            }
            order.push(v);
            k += d;
        }
        if order.len() != nb {
            return None;
        }
        let mut position = vec![usize::MAX; nb];
        for (p, &v) in order.iter().enumerate() {
            position[v] = p;
        }

        // Where each stored entry of Ω (natural upper triangle) goes: block
        // column max(P(a), P(c)), block row min, local (row, column).
        // Two passes (count, then place) so the scatter list is laid out
        // per block column without a growing vector per column.
        let col_ptr_s = pattern.col_ptr();
        let row_idx = pattern.row_idx();
        let mut scatter_ptr = vec![0usize; nb + 1];
        let mut upper: Vec<Vec<usize>> = vec![Vec::new(); nb];
        for c in 0..n {
            let (vc, qc) = owner_of(c)?;
            for &r in row_idx.get(*col_ptr_s.get(c)?..*col_ptr_s.get(c + 1)?)? {
                let (vr, qr) = owner_of(r)?;
                let (pr, pc) = (position[vr], position[vc]);
                if pr == pc {
                    scatter_ptr[pc + 1] += 1;
                } else {
                    let (lo, hi) = if pr < pc { (pr, pc) } else { (pc, pr) };
                    scatter_ptr[hi + 1] += 1;
                    // Off-diagonal blocks are stored whole: one entry each.
                    if qr == 0 && qc == 0 {
                        upper[hi].push(lo);
                    }
                }
            }
        }
        for k in 0..nb {
            scatter_ptr[k + 1] += scatter_ptr[k];
        }
        let mut next = scatter_ptr[..nb].to_vec();
        let mut scatter = vec![(0u32, 0u32); scatter_ptr[nb]];
        let mut place = |col: usize, t: usize, s: u32| -> Option<()> {
            *scatter.get_mut(next[col])? = (u32::try_from(t).ok()?, s);
            next[col] += 1;
            Some(())
        };
        for c in 0..n {
            let (vc, qc) = owner_of(c)?;
            let (start, end) = (*col_ptr_s.get(c)?, *col_ptr_s.get(c + 1)?);
            for (s, &r) in row_idx.get(start..end)?.iter().enumerate() {
                let (vr, qr) = owner_of(r)?;
                let (pr, pc) = (position[vr], position[vc]);
                let s = u32::try_from(start + s).ok()?;
                if pr == pc {
                    // Diagonal block: its lower triangle, all that
                    // `chol_3` reads (the natural upper entry has qr ≤ qc).
                    place(pc, 9 * pc + qc + 3 * qr, s)?;
                } else if pr < pc {
                    place(pc, 9 * pr + qr + 3 * qc, s)?;
                } else {
                    place(pr, 9 * pc + qc + 3 * qr, s)?;
                }
            }
        }
        for list in &mut upper {
            list.sort_unstable();
            list.dedup();
        }

        // Elimination tree (Liu, with path compression) and row patterns
        // of L (the reach of each column's upper entries in the tree).
        let mut parent = vec![usize::MAX; nb];
        let mut ancestor = vec![usize::MAX; nb];
        for (k, list) in upper.iter().enumerate() {
            for &i in list {
                let mut i = i;
                while ancestor[i] != usize::MAX && ancestor[i] != k {
                    let next = ancestor[i];
                    ancestor[i] = k;
                    i = next;
                }
                if ancestor[i] == usize::MAX {
                    ancestor[i] = k;
                    parent[i] = k;
                }
            }
        }
        let mut mark = vec![usize::MAX; nb];
        let mut row_ptr = Vec::with_capacity(nb + 1);
        let mut row_cols: Vec<u32> = Vec::new();
        row_ptr.push(0);
        let mut counts = vec![0usize; nb];
        let mut reach = Vec::new();
        for k in 0..nb {
            mark[k] = k;
            reach.clear();
            for &i in &upper[k] {
                let mut i = i;
                while mark[i] != k {
                    mark[i] = k;
                    reach.push(i);
                    i = parent[i];
                    if i == usize::MAX {
                        return None;
                    }
                }
            }
            reach.sort_unstable();
            for &j in &reach {
                counts[j] += 1;
                row_cols.push(j as u32);
            }
            row_ptr.push(row_cols.len());
        }
        let mut col_ptr = Vec::with_capacity(nb + 1);
        col_ptr.push(0);
        for &c in &counts {
            col_ptr.push(col_ptr[col_ptr.len() - 1] + c);
        }
        let total = col_ptr[nb];
        let mut rows = vec![0u32; total];
        let mut fill = col_ptr[..nb].to_vec();
        let mut row_slots = Vec::with_capacity(row_cols.len());
        for k in 0..nb {
            for &j in &row_cols[row_ptr[k]..row_ptr[k + 1]] {
                let slot = fill[j as usize];
                fill[j as usize] += 1;
                rows[slot] = k as u32;
                row_slots.push(u32::try_from(slot).ok()?);
            }
        }

        let dims: Vec<usize> = order.iter().map(|&v| index.dim(v)).collect();
        let offsets: Vec<usize> = order.iter().map(|&v| index.offset(v)).collect();
        let diag = pattern.diagonal_slots();
        let diag_slots = offsets
            .iter()
            .zip(&dims)
            .map(|(&o, &d)| {
                let mut s = [0; 3];
                for (q, slot) in s.iter_mut().enumerate().take(d) {
                    *slot = diag[o + q];
                }
                s
            })
            .collect();
        Some(BlockCholesky {
            values: vec![ZERO; total],
            inverse: vec![ZERO; nb],
            x: vec![ZERO; nb],
            dims,
            offsets,
            col_ptr,
            rows,
            row_ptr,
            row_cols,
            row_slots,
            scatter_ptr,
            scatter,
            diag_slots,
        })
    }

    /// Structural nonzeros of L in scalars, lower triangle with diagonal.
    pub fn nnz_l(&self) -> usize {
        let mut nnz = 0;
        for (j, &dj) in self.dims.iter().enumerate() {
            nnz += dj * (dj + 1) / 2;
            for &i in &self.rows[self.col_ptr[j]..self.col_ptr[j + 1]] {
                nnz += dj * self.dims[i as usize];
            }
        }
        nnz
    }

    /// Numeric factorization of Ω (values in the pattern's slots).
    pub fn factorize(&mut self, omega: &[f64]) -> Result<(), FactorizeError> {
        let nb = self.dims.len();
        let mut tolerance_failure = None;
        for k in 0..nb {
            let x = self.x.as_flattened_mut();
            for &(t, s) in &self.scatter[self.scatter_ptr[k]..self.scatter_ptr[k + 1]] {
                x[t as usize] += omega[s as usize];
            }
            let mut d = std::mem::replace(&mut self.x[k], ZERO);
            let dk = self.dims[k];
            // A two-scalar K (a landmark) pads the third column of y and of
            // every x_I with zeros: its rows skip those products (0·0, so
            // bit for bit the same).
            if dk == 2 {
                self.eliminate_row::<2>(k, &mut d);
            } else {
                self.eliminate_row::<3>(k, &mut d);
            }
            match chol_3(&mut d, dk) {
                Ok(()) => {}
                Err(q) => {
                    return Err(FactorizeError::NotPositiveDefinite {
                        scalar: self.offsets[k] + q,
                    })
                }
            }
            if tolerance_failure.is_none() {
                for q in 0..dk {
                    let l = d[q + 3 * q];
                    let healthy =
                        l.is_finite() && l * l > PIVOT_TOLERANCE * omega[self.diag_slots[k][q]];
                    if !healthy {
                        tolerance_failure = Some(self.offsets[k] + q);
                        break;
                    }
                }
            }
            self.inverse[k] = lower_inverse(&d);
        }
        match tolerance_failure {
            Some(scalar) => Err(FactorizeError::NotPositiveDefinite { scalar }),
            None => Ok(()),
        }
    }

    /// Row K of L from the accumulated column K of Ω (`x`, and `d` for the
    /// diagonal block): for each J in the row pattern, `L_KJ = (L_JJ⁻¹
    /// x_J)ᵀ`, then every `x_I` below J (and above K) in column J, and
    /// `L_KK L_KKᵀ = d − Σ L_KJ L_KJᵀ`. `DK` is K's scalar count.
    #[inline(always)]
    fn eliminate_row<const DK: usize>(&mut self, k: usize, d: &mut Block) {
        let row = self.row_ptr[k]..self.row_ptr[k + 1];
        for (&j, &slot) in self.row_cols[row.clone()].iter().zip(&self.row_slots[row]) {
            let (j, slot) = (j as usize, slot as usize);
            let yt = lower_mul_t::<DK>(&self.inverse[j], &std::mem::replace(&mut self.x[j], ZERO));
            let above = self.col_ptr[j]..slot;
            for (&i, l) in self.rows[above.clone()].iter().zip(&self.values[above]) {
                sub_mul_t::<DK>(&mut self.x[i as usize], l, &yt);
            }
            sub_gram_lower::<DK>(d, &yt);
            self.values[slot] = yt;
        }
    }

    /// Solves `Ω x = rhs` in place (natural scalar order) with the last
    /// factorization; `work` holds one block per variable.
    pub fn solve_in_place(&self, rhs: &mut [f64], work: &mut Vec<[f64; 3]>) {
        let nb = self.dims.len();
        work.clear();
        work.extend(self.offsets.iter().zip(&self.dims).map(|(&o, &d)| {
            let mut v = [0.0; 3];
            v[..d].copy_from_slice(&rhs[o..o + d]);
            v
        }));
        // L y = b.
        for j in 0..nb {
            let yj = lower_apply(&self.inverse[j], work[j]);
            work[j] = yj;
            for q in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.rows[q] as usize;
                sub_apply(&mut work[i], &self.values[q], &yj);
            }
        }
        // Lᵀ x = y.
        for j in (0..nb).rev() {
            let mut v = work[j];
            for q in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.rows[q] as usize;
                sub_apply_t(&mut v, &self.values[q], &work[i]);
            }
            work[j] = upper_apply(&self.inverse[j], v);
        }
        for ((&o, &d), v) in self.offsets.iter().zip(&self.dims).zip(work.iter()) {
            rhs[o..o + d].copy_from_slice(&v[..d]);
        }
    }
}

/// `L⁻¹` of a lower-triangular block with a positive diagonal (the
/// padding's identity stays the identity).
#[inline(always)]
fn lower_inverse(l: &Block) -> Block {
    let (m00, m11, m22) = (1.0 / l[0], 1.0 / l[4], 1.0 / l[8]);
    let m10 = -(l[1] * m00) * m11;
    let m21 = -(l[5] * m11) * m22;
    let m20 = -(l[2] * m00 + l[5] * m10) * m22;
    [m00, m10, m20, 0.0, m11, m21, 0.0, 0.0, m22]
}

/// `M v` for lower-triangular `M` (= L_JJ⁻¹: the forward solve without a
/// division on the sequential path).
#[inline(always)]
fn lower_apply(m: &Block, v: [f64; 3]) -> [f64; 3] {
    [
        m[0] * v[0],
        m[1] * v[0] + m[4] * v[1],
        m[2] * v[0] + m[5] * v[1] + m[8] * v[2],
    ]
}

/// `Mᵀ v` for lower-triangular `M` (= L_JJ⁻ᵀ: the backward solve).
#[inline(always)]
fn upper_apply(m: &Block, v: [f64; 3]) -> [f64; 3] {
    [
        m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
        m[4] * v[1] + m[5] * v[2],
        m[8] * v[2],
    ]
}

/// Dense Cholesky of the leading `dim × dim` part of `d` in place (lower
/// triangle; the padding becomes the identity). `Err(q)`: pivot q is not
/// positive.
#[inline(always)]
fn chol_3(d: &mut Block, dim: usize) -> Result<(), usize> {
    for c in 0..3 {
        if c >= dim {
            for r in 0..3 {
                d[r + 3 * c] = if r == c { 1.0 } else { 0.0 };
                d[c + 3 * r] = if r == c { 1.0 } else { 0.0 };
            }
            continue;
        }
        let mut p = d[c + 3 * c];
        for k in 0..c {
            p -= d[c + 3 * k] * d[c + 3 * k];
        }
        let positive = p > 0.0 && p.is_finite();
        if !positive {
            return Err(c);
        }
        let l = p.sqrt();
        d[c + 3 * c] = l;
        for r in c + 1..dim {
            let mut s = d[r + 3 * c];
            for k in 0..c {
                s -= d[r + 3 * k] * d[c + 3 * k];
            }
            d[r + 3 * c] = s / l;
        }
        // Clear the upper triangle so the block is purely lower.
        for r in 0..c {
            d[r + 3 * c] = 0.0;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[cfg(feature = "faer-cholesky")]
    use faer::sparse::linalg::SupernodalThreshold;
    use nalgebra::Vector2;

    use crate::factors::{Between, PointObservation, PosePrior};
    use crate::linear::{ScalarOrdering, SparseCholesky};
    use crate::optimizer::Workspace;
    use crate::{FactorGraph, Noise, Ordering, Se2, SolverError, Values};

    /// A loop of poses with landmarks seen from several of them, started
    /// off the truth so Ω has no special structure.
    fn scene(with_prior: bool) -> (FactorGraph, Values) {
        let n = 9;
        let mut g = FactorGraph::new();
        let noise = Noise::from_sigmas([0.1, 0.2, 0.05]).unwrap();
        if with_prior {
            g.add(PosePrior::new(0, [0.0; 3], noise).unwrap());
        }
        for i in 0..n {
            let j = (i + 1) % n;
            g.add(Between::new(i, j, [1.0, 0.1 * i as f64, 0.7], noise).unwrap());
        }
        let pn = Noise::from_sigmas([0.3, 0.1]).unwrap();
        for m in 0..3 {
            for i in (m..n).step_by(3) {
                g.add(PointObservation::new(i, m, [1.0, 0.5 - m as f64], pn).unwrap());
            }
        }
        let values = Values {
            poses: (0..n)
                .map(|i| Se2::new(i as f64 * 0.9, (i * i) as f64 * 0.1, 0.3 * i as f64))
                .collect(),
            landmarks: (0..3)
                .map(|m| Vector2::new(m as f64, 2.0 - m as f64))
                .collect(),
            scalars: Vec::new(),
        };
        (g, values)
    }

    #[cfg(feature = "faer-cholesky")]
    #[test]
    fn block_factorization_solves_as_faer_does_for_every_ordering() {
        let (g, values) = scene(true);
        for ordering in [
            Ordering::Amd,
            Ordering::MinimumDegree,
            Ordering::Chronological,
            Ordering::LandmarksFirst,
            Ordering::PosesFirst,
        ] {
            let mut ws = Workspace::new(&g, &values, &ordering).unwrap();
            assert_eq!(ws.cholesky().method(), "block");
            ws.linearize(&g, &values).unwrap();
            let perm = ScalarOrdering::Custom(ws.cholesky().permutation().to_vec());
            let omega = ws.normal_equations().omega.clone();
            let mut faer = SparseCholesky::analyze_with(
                ws.pattern(),
                &perm,
                SupernodalThreshold::FORCE_SIMPLICIAL,
            )
            .unwrap();
            assert_eq!(faer.nnz_l(), ws.cholesky().nnz_l(), "{ordering:?}");
            let mut block = SparseCholesky::analyze_block(ws.pattern(), &perm).unwrap();
            assert_eq!(block.nnz_l(), faer.nnz_l(), "{ordering:?}");
            faer.factorize(ws.pattern(), &omega).unwrap();
            block.factorize(ws.pattern(), &omega).unwrap();
            let n = ws.pattern().dim();
            let rhs: Vec<f64> = (0..n).map(|i| ((i * 7) % 5) as f64 - 2.0).collect();
            let (mut a, mut b) = (rhs.clone(), rhs.clone());
            faer.solve_in_place(&mut a);
            block.solve_in_place(&mut b);
            let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() <= 1e-10 * scale, "{ordering:?}: {x} vs {y}");
            }
            // Two right-hand sides at once give the same columns.
            let mut two = [rhs.clone(), rhs.iter().map(|v| -v).collect()].concat();
            block.solve_many_in_place(&mut two, 2);
            for (k, (x, y)) in two[..n].iter().zip(&b).enumerate() {
                assert_eq!(x, y, "column 0, scalar {k}");
                assert_eq!(-two[n + k], *y, "column 1, scalar {k}");
            }
        }
    }

    #[test]
    fn a_factorization_after_a_failed_one_is_clean() {
        let (g, values) = scene(true);
        let mut ws = Workspace::new(&g, &values, &Ordering::MinimumDegree).unwrap();
        ws.linearize(&g, &values).unwrap();
        let good = ws.normal_equations().omega.clone();
        let perm = ScalarOrdering::Custom(ws.cholesky().permutation().to_vec());
        let mut block = SparseCholesky::analyze_block(ws.pattern(), &perm).unwrap();
        let mut bad = good.clone();
        for &s in ws.pattern().diagonal_slots() {
            bad[s] = -1.0;
        }
        assert!(block.factorize(ws.pattern(), &bad).is_err());
        block.factorize(ws.pattern(), &good).unwrap();
        let mut again = SparseCholesky::analyze_block(ws.pattern(), &perm).unwrap();
        again.factorize(ws.pattern(), &good).unwrap();
        let n = ws.pattern().dim();
        let (mut a, mut b) = (vec![1.0; n], vec![1.0; n]);
        block.solve_in_place(&mut a);
        again.solve_in_place(&mut b);
        assert_eq!(a, b);
    }

    #[test]
    fn a_gauge_freedom_names_the_variable() {
        // No prior: validation refuses it before any factorization...
        let (g, values) = scene(false);
        assert!(matches!(
            Workspace::new(&g, &values, &Ordering::MinimumDegree),
            Err(SolverError::MissingPrior { .. })
        ));
        // ...and the factorization itself reports the first dependent pivot.
        let (g, values) = scene(true);
        let mut ws = Workspace::new(&g, &values, &Ordering::Chronological).unwrap();
        ws.linearize(&g, &values).unwrap();
        let perm = ScalarOrdering::Custom(ws.cholesky().permutation().to_vec());
        let mut block = SparseCholesky::analyze_block(ws.pattern(), &perm).unwrap();
        let mut omega = ws.normal_equations().omega.clone();
        // Zero the first pose's heading row and column: a zero pivot.
        let n = ws.pattern().dim();
        let (col_ptr, row_idx) = (ws.pattern().col_ptr(), ws.pattern().row_idx());
        for c in 0..n {
            for (v, &r) in omega[col_ptr[c]..col_ptr[c + 1]]
                .iter_mut()
                .zip(&row_idx[col_ptr[c]..col_ptr[c + 1]])
            {
                if c == 2 || r == 2 {
                    *v = 0.0;
                }
            }
        }
        assert_eq!(
            block.factorize(ws.pattern(), &omega),
            Err(crate::linear::FactorizeError::NotPositiveDefinite { scalar: 2 })
        );
    }
}
