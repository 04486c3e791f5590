//! Sparse Cholesky: symbolic once per graph, numeric per iteration.
//!
//! Variable orderings below [`BLOCK_MAX_DIM`] unknowns are factored by our
//! 3×3-block code; scalar orderings and bigger systems by faer's simplicial
//! or supernodal factorization, with the `faer-cholesky` feature (default).
//! Without it (the figures' WebAssembly, where faer's numeric code, gemm and
//! pulp are ≈70 KB gzipped) the block code takes every system, and a scalar
//! ordering is first regrouped by variable ([`ScalarOrdering::blocked`]).
//!
//! The symbolic analysis (fill-reducing permutation, elimination tree,
//! supernodes) depends only on the pattern of Ω, so it is computed once and
//! every later factorization reuses it and its workspace.
//!
//! A pivot that is not positive, or whose value after elimination has lost
//! all but [`PIVOT_TOLERANCE`] of the diagonal it started from, means Ω is
//! singular along that direction; it is reported with the variable it
//! belongs to rather than letting a garbage step through.

#[cfg(feature = "faer-cholesky")]
use faer::dyn_stack::{MemBuffer, MemStack};
#[cfg(feature = "faer-cholesky")]
use faer::{
    dyn_stack::StackReq,
    linalg::solvers::LltError,
    perm::PermRef,
    sparse::linalg::cholesky::{
        factorize_symbolic_cholesky, simplicial, CholeskySymbolicParams, LltRef, SymbolicCholesky,
        SymbolicCholeskyRaw, SymmetricOrdering,
    },
    sparse::linalg::SupernodalThreshold,
    sparse::{SparseColMatRef, SymbolicSparseColMat},
    Conj, MatMut, Par, Side,
};

use super::block_cholesky::BlockCholesky;
use super::OmegaPattern;
use crate::ordering::faer_amd;

/// Relative pivot below which Ω is treated as singular: `L_jj² < tol·Ω_jj`.
pub const PIVOT_TOLERANCE: f64 = 1e-13;

/// Unknowns from which faer's supernodal factorization replaces our block
/// factorization. On city10000 (30,000 unknowns) the two take the same
/// instructions (callgrind: 142 M vs 140 M per factorization) but ours runs
/// in 11–17 ms against faer's 21–24 ms here, so the block code covers every
/// dataset we have; past this size dense supernodes should win.
#[cfg_attr(not(feature = "faer-cholesky"), allow(dead_code))]
pub const BLOCK_MAX_DIM: usize = 200_000;

/// Unknowns from which the supernodal factorization is always chosen.
///
/// faer's own rule (flops per nonzero of L) keeps M3500 (10,500 unknowns,
/// pose-graph flops ≈ 20 per nonzero) simplicial, yet its supernodal
/// factorization runs it in half the instructions (callgrind: 53.4 M →
/// 26.0 M per factorization). The Apartment (189 unknowns) stays simplicial
/// (0.50 M vs 0.37 M, not worth changing its figures' numbers).
pub const SUPERNODAL_MIN_DIM: usize = 2000;

/// How to permute scalars before factoring.
#[derive(Clone, Debug, PartialEq)]
pub enum ScalarOrdering {
    /// faer's approximate minimum degree.
    Amd,
    /// `perm[k]` is the natural scalar index eliminated k-th.
    Custom(Vec<usize>),
}

impl ScalarOrdering {
    /// A permutation that keeps each variable's scalars together, in
    /// order, for the block factorization: variables by the first position
    /// any of their scalars takes (`Amd`: faer's scalar AMD on Ω's pattern),
    /// those a `Custom` permutation leaves out last, by id.
    pub fn blocked(&self, pattern: &OmegaPattern) -> Result<Vec<usize>, FactorizeError> {
        let index = pattern.index();
        let n = pattern.dim();
        let scalar_order = match self {
            ScalarOrdering::Custom(fwd) => fwd.clone(),
            ScalarOrdering::Amd => faer_amd(n, pattern.col_ptr(), pattern.row_idx())
                .map_err(|_| FactorizeError::OutOfMemory)?,
        };
        let owner = index.owners();
        let mut placed = vec![false; index.num_variables()];
        let mut fwd = Vec::with_capacity(n);
        let firsts = scalar_order.iter().filter_map(|&s| owner.get(s).copied());
        for v in firsts.chain(0..index.num_variables()) {
            if !std::mem::replace(&mut placed[v], true) {
                fwd.extend(index.offset(v)..index.offset(v) + index.dim(v));
            }
        }
        Ok(fwd)
    }
}

/// Factorization failure at a natural scalar index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FactorizeError {
    NotPositiveDefinite { scalar: usize },
    OutOfMemory,
}

pub struct SparseCholesky {
    backend: Backend,
    /// Elimination position → natural scalar.
    perm_fwd: Vec<usize>,
    nnz_l: usize,
    factored: bool,
}

enum Backend {
    /// Our 3×3-block up-looking factorization (variable orderings).
    Block {
        chol: BlockCholesky,
        work: Vec<[f64; 3]>,
    },
    /// faer's simplicial or supernodal factorization.
    #[cfg(feature = "faer-cholesky")]
    Faer {
        symbolic: SymbolicCholesky<usize>,
        l_values: Vec<f64>,
        scratch: MemBuffer,
    },
}

impl std::fmt::Debug for SparseCholesky {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseCholesky")
            .field("n", &self.perm_fwd.len())
            .field("nnz_l", &self.nnz_l)
            .finish()
    }
}

impl SparseCholesky {
    /// Symbolic analysis of Ω's pattern under `ordering`.
    ///
    /// A variable ordering below [`BLOCK_MAX_DIM`] unknowns is factored by
    /// our block code; otherwise faer's, supernodal past
    /// [`SUPERNODAL_MIN_DIM`] unknowns and chosen by faer's flop ratio below.
    /// Without the `faer-cholesky` feature, always our block code, on
    /// [`ScalarOrdering::blocked`].
    #[cfg(not(feature = "faer-cholesky"))]
    pub fn analyze(
        pattern: &OmegaPattern,
        ordering: &ScalarOrdering,
    ) -> Result<Self, FactorizeError> {
        let blocked = ScalarOrdering::Custom(ordering.blocked(pattern)?);
        // `None` only for a variable of dimension 0 or above 3: no key has one.
        Self::analyze_block(pattern, &blocked).ok_or(FactorizeError::OutOfMemory)
    }

    /// Symbolic analysis of Ω's pattern under `ordering`.
    ///
    /// A variable ordering below [`BLOCK_MAX_DIM`] unknowns is factored by
    /// our block code; otherwise faer's, supernodal past
    /// [`SUPERNODAL_MIN_DIM`] unknowns and chosen by faer's flop ratio below.
    #[cfg(feature = "faer-cholesky")]
    pub fn analyze(
        pattern: &OmegaPattern,
        ordering: &ScalarOrdering,
    ) -> Result<Self, FactorizeError> {
        if pattern.dim() < BLOCK_MAX_DIM {
            if let Some(chol) = Self::analyze_block(pattern, ordering) {
                return Ok(chol);
            }
        }
        let threshold = if pattern.dim() >= SUPERNODAL_MIN_DIM {
            SupernodalThreshold::FORCE_SUPERNODAL
        } else {
            SupernodalThreshold::AUTO
        };
        Self::analyze_with(pattern, ordering, threshold)
    }

    /// Our block factorization, when `ordering` keeps each variable's
    /// scalars together (`None` for faer's scalar AMD).
    pub fn analyze_block(pattern: &OmegaPattern, ordering: &ScalarOrdering) -> Option<Self> {
        let ScalarOrdering::Custom(fwd) = ordering else {
            return None;
        };
        let chol = BlockCholesky::analyze(pattern, fwd)?;
        let nnz_l = chol.nnz_l();
        Some(SparseCholesky {
            backend: Backend::Block {
                chol,
                work: Vec::with_capacity(pattern.index().num_variables()),
            },
            perm_fwd: fwd.clone(),
            nnz_l,
            factored: false,
        })
    }

    /// As [`analyze`](Self::analyze) with faer's factorization, choosing
    /// simplicial or supernodal explicitly.
    #[cfg(feature = "faer-cholesky")]
    pub fn analyze_with(
        pattern: &OmegaPattern,
        ordering: &ScalarOrdering,
        threshold: SupernodalThreshold,
    ) -> Result<Self, FactorizeError> {
        let n = pattern.dim();
        let inverse;
        let ord = match ordering {
            ScalarOrdering::Amd => SymmetricOrdering::Amd,
            ScalarOrdering::Custom(fwd) => {
                assert_eq!(fwd.len(), n, "a scalar permutation must cover Δ");
                let mut inv = vec![usize::MAX; n];
                for (k, &s) in fwd.iter().enumerate() {
                    assert!(inv[s] == usize::MAX, "scalar {s} appears twice");
                    inv[s] = k;
                }
                inverse = inv;
                SymmetricOrdering::Custom(PermRef::new_checked(fwd, &inverse, n))
            }
        };
        let params = CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: threshold,
            ..Default::default()
        };
        let symbolic = factorize_symbolic_cholesky(pattern.symbolic(), Side::Upper, ord, params)
            .map_err(|_| FactorizeError::OutOfMemory)?;
        let perm_fwd: Vec<usize> = match symbolic.perm() {
            Some(p) => p.arrays().0.to_vec(),
            None => (0..n).collect(),
        };
        let nnz_l = count_nnz_l(pattern, &perm_fwd)?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let scratch = MemBuffer::try_new(req).map_err(|_| FactorizeError::OutOfMemory)?;
        Ok(SparseCholesky {
            backend: Backend::Faer {
                l_values: vec![0.0; symbolic.len_val()],
                symbolic,
                scratch,
            },
            perm_fwd,
            nnz_l,
            factored: false,
        })
    }

    /// Structural nonzeros of L, lower triangle with the diagonal.
    pub fn nnz_l(&self) -> usize {
        self.nnz_l
    }

    /// Elimination position → natural scalar index.
    pub fn permutation(&self) -> &[usize] {
        &self.perm_fwd
    }

    /// True for faer's supernodal factorization.
    pub fn is_supernodal(&self) -> bool {
        match &self.backend {
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer { symbolic, .. } => {
                matches!(symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_))
            }
            Backend::Block { .. } => false,
        }
    }

    /// Which factorization runs: "block", "simplicial" or "supernodal".
    pub fn method(&self) -> &'static str {
        match &self.backend {
            Backend::Block { .. } => "block",
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer { .. } if self.is_supernodal() => "supernodal",
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer { .. } => "simplicial",
        }
    }

    /// Numeric factorization of Ω (values in `pattern`'s slots).
    pub fn factorize(
        &mut self,
        pattern: &OmegaPattern,
        omega: &[f64],
    ) -> Result<(), FactorizeError> {
        self.factored = false;
        match &mut self.backend {
            Backend::Block { chol, .. } => chol.factorize(omega)?,
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer {
                symbolic,
                l_values,
                scratch,
            } => faer_factorize(symbolic, l_values, scratch, &self.perm_fwd, pattern, omega)?,
        }
        #[cfg(not(feature = "faer-cholesky"))]
        let _ = pattern;
        self.factored = true;
        Ok(())
    }

    /// Solves `Ω x = rhs` in place with the last factorization.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        assert!(self.factored, "solve needs a successful factorization");
        match &mut self.backend {
            Backend::Block { chol, work } => chol.solve_in_place(rhs, work),
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer {
                symbolic,
                l_values,
                scratch,
            } => {
                let n = rhs.len();
                LltRef::new(symbolic, l_values).solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(rhs, n, 1),
                    Par::Seq,
                    MemStack::new(scratch),
                );
            }
        }
    }

    /// Solves for several right-hand sides at once (column-major, `n × k`).
    pub fn solve_many_in_place(&mut self, rhs: &mut [f64], k: usize) {
        assert!(self.factored, "solve needs a successful factorization");
        let n = self.perm_fwd.len();
        match &mut self.backend {
            Backend::Block { chol, work } => {
                for col in rhs.chunks_exact_mut(n.max(1)).take(k) {
                    chol.solve_in_place(col, work);
                }
            }
            #[cfg(feature = "faer-cholesky")]
            Backend::Faer {
                symbolic, l_values, ..
            } => {
                let llt = LltRef::new(symbolic, l_values);
                let req = llt.symbolic().solve_in_place_scratch::<f64>(k, Par::Seq);
                let mut buf = MemBuffer::new(req);
                llt.solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(rhs, n, k),
                    Par::Seq,
                    MemStack::new(&mut buf),
                );
            }
        }
    }
}

/// faer's numeric factorization of Ω, with the same pivot test as the block
/// code (`perm_fwd`: elimination position → natural scalar).
#[cfg(feature = "faer-cholesky")]
fn faer_factorize(
    symbolic: &SymbolicCholesky<usize>,
    l_values: &mut [f64],
    scratch: &mut MemBuffer,
    perm_fwd: &[usize],
    pattern: &OmegaPattern,
    omega: &[f64],
) -> Result<(), FactorizeError> {
    let n = pattern.dim();
    let a = SparseColMatRef::new(pattern.symbolic(), omega);
    let stack = MemStack::new(scratch);
    let result = symbolic.factorize_numeric_llt::<f64>(
        l_values,
        a,
        Side::Upper,
        Default::default(),
        Par::Seq,
        stack,
        Default::default(),
    );
    if let Err(LltError::NonPositivePivot { index }) = result {
        let k = index.saturating_sub(1).min(n.saturating_sub(1));
        return Err(FactorizeError::NotPositiveDefinite {
            scalar: perm_fwd[k],
        });
    }
    // Positive but numerically zero pivots: compare L_kk² with Ω's diagonal.
    let diag_slots = pattern.diagonal_slots();
    let check = |k: usize, l_kk: f64| -> Result<(), FactorizeError> {
        let s = perm_fwd[k];
        let d = omega[diag_slots[s]];
        let healthy = l_kk.is_finite() && l_kk * l_kk > PIVOT_TOLERANCE * d;
        if !healthy {
            return Err(FactorizeError::NotPositiveDefinite { scalar: s });
        }
        Ok(())
    };
    match symbolic.raw() {
        SymbolicCholeskyRaw::Simplicial(sym) => {
            for (k, &start) in sym.col_ptr()[..n].iter().enumerate() {
                check(k, l_values[start])?;
            }
        }
        SymbolicCholeskyRaw::Supernodal(sym) => {
            for s in 0..sym.n_supernodes() {
                let begin = sym.supernode_begin()[s];
                let end = sym.supernode_end()[s];
                let ncols = end - begin;
                let nrows = ncols + sym.supernode(s).pattern().len();
                let base = sym.col_ptr_for_val()[s];
                for j in 0..ncols {
                    check(begin + j, l_values[base + j * nrows + j])?;
                }
            }
        }
    }
    Ok(())
}

/// nnz(L) from the elimination tree's column counts of the permuted pattern.
#[cfg(feature = "faer-cholesky")]
fn count_nnz_l(pattern: &OmegaPattern, perm_fwd: &[usize]) -> Result<usize, FactorizeError> {
    let n = pattern.dim();
    let mut inv = vec![0usize; n];
    for (k, &s) in perm_fwd.iter().enumerate() {
        inv[s] = k;
    }
    // Permuted upper triangle: entry (r, c) goes to (min, max) of (inv r, inv c).
    let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
    for c in 0..n {
        for &r in &pattern.row_idx()[pattern.col_ptr()[c]..pattern.col_ptr()[c + 1]] {
            let (pr, pc) = (inv[r], inv[c]);
            let (lo, hi) = if pr <= pc { (pr, pc) } else { (pc, pr) };
            columns[hi].push(lo);
        }
    }
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::with_capacity(pattern.nnz());
    col_ptr.push(0);
    for col in &mut columns {
        col.sort_unstable();
        row_idx.extend_from_slice(col);
        col_ptr.push(row_idx.len());
    }
    let permuted = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
    let mut etree = vec![0isize; n];
    let mut counts = vec![0usize; n];
    let mut buf = MemBuffer::try_new(simplicial::prefactorize_symbolic_cholesky_scratch::<usize>(
        n,
        pattern.nnz(),
    ))
    .map_err(|_| FactorizeError::OutOfMemory)?;
    simplicial::prefactorize_symbolic_cholesky(
        &mut etree,
        &mut counts,
        permuted.as_ref(),
        MemStack::new(&mut buf),
    );
    Ok(counts.iter().sum())
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector, Vector2};

    use super::{ScalarOrdering, SparseCholesky};
    use crate::factors::{Between, PointObservation, PosePrior};
    use crate::optimizer::Workspace;
    use crate::{FactorGraph, Noise, Ordering, Se2, Values};

    /// Poses in a loop and two landmarks, linearized off the truth: Ω, its
    /// pattern, and the workspace that holds them.
    fn linearized() -> Workspace {
        let n = 6;
        let mut g = FactorGraph::new();
        let noise = Noise::from_sigmas([0.1, 0.2, 0.05]).unwrap();
        g.add(PosePrior::new(0, [0.0; 3], noise).unwrap());
        for i in 0..n {
            g.add(Between::new(i, (i + 1) % n, [1.0, 0.2, 1.0], noise).unwrap());
        }
        let pn = Noise::from_sigmas([0.3, 0.1]).unwrap();
        for (i, m) in [(0, 0), (2, 0), (3, 1), (5, 1)] {
            g.add(PointObservation::new(i, m, [1.0, 0.5], pn).unwrap());
        }
        let values = Values {
            poses: (0..n)
                .map(|i| Se2::new(i as f64, 0.3 * (i * i) as f64, 0.9 * i as f64))
                .collect(),
            landmarks: vec![Vector2::new(0.5, 2.0), Vector2::new(3.0, -1.0)],
            scalars: Vec::new(),
        };
        let mut ws = Workspace::new(&g, &values, &Ordering::Chronological).unwrap();
        ws.linearize(&g, &values).unwrap();
        ws
    }

    #[test]
    fn a_scalar_ordering_is_regrouped_by_variable_in_first_seen_order() {
        let ws = linearized();
        let (pattern, index) = (ws.pattern(), ws.pattern().index());
        let n = pattern.dim();
        // Reversed scalars: the last variable comes first, its scalars in order.
        let reversed = ScalarOrdering::Custom((0..n).rev().collect());
        let fwd = reversed.blocked(pattern).unwrap();
        let expected: Vec<usize> = (0..index.num_variables())
            .rev()
            .flat_map(|v| index.offset(v)..index.offset(v) + index.dim(v))
            .collect();
        assert_eq!(fwd, expected);
        // A permutation naming only pose 1's heading: pose 1 first, the rest by id.
        let partial = ScalarOrdering::Custom(vec![index.offset(1) + 2]);
        let fwd = partial.blocked(pattern).unwrap();
        assert_eq!(&fwd[..3], &[3, 4, 5]);
        assert_eq!(&fwd[3..6], &[0, 1, 2]);
        // Scalar AMD regrouped: a permutation of every scalar, blocks intact.
        let mut fwd = ScalarOrdering::Amd.blocked(pattern).unwrap();
        assert!(
            SparseCholesky::analyze_block(pattern, &ScalarOrdering::Custom(fwd.clone())).is_some()
        );
        fwd.sort_unstable();
        assert_eq!(fwd, (0..n).collect::<Vec<_>>());
    }

    #[test]
    fn every_scalar_ordering_solves_as_a_dense_cholesky_does() {
        let ws = linearized();
        let pattern = ws.pattern();
        let omega = &ws.normal_equations().omega;
        let n = pattern.dim();
        let mut dense = DMatrix::zeros(n, n);
        for c in 0..n {
            let slots = pattern.col_ptr()[c]..pattern.col_ptr()[c + 1];
            for (&r, &v) in pattern.row_idx()[slots.clone()].iter().zip(&omega[slots]) {
                dense[(r, c)] = v;
                dense[(c, r)] = v;
            }
        }
        let rhs = DVector::from_fn(n, |i, _| ((i * 7) % 5) as f64 - 2.0);
        let expected = dense.cholesky().unwrap().solve(&rhs);
        let scale = expected.amax();
        for ordering in [
            ScalarOrdering::Amd,
            ScalarOrdering::Custom((0..n).rev().collect()),
            ScalarOrdering::Custom((0..n).collect()),
        ] {
            let mut chol = SparseCholesky::analyze(pattern, &ordering).unwrap();
            // faer's factorization takes what the block code cannot, if present.
            let blocked = SparseCholesky::analyze_block(pattern, &ordering).is_some();
            let faer = cfg!(feature = "faer-cholesky") && !blocked;
            assert_eq!(chol.method() != "block", faer, "{ordering:?}");
            chol.factorize(pattern, omega).unwrap();
            let mut x = rhs.as_slice().to_vec();
            chol.solve_in_place(&mut x);
            for (a, b) in x.iter().zip(expected.iter()) {
                assert!((a - b).abs() <= 1e-10 * scale, "{ordering:?}: {a} vs {b}");
            }
        }
    }
}
