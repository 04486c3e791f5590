//! Sparse Cholesky through faer: symbolic once per graph, numeric per
//! iteration.
//!
//! The symbolic analysis (fill-reducing permutation, elimination tree,
//! supernodes) depends only on the pattern of Ω, so it is computed once and
//! every later factorization reuses it and its workspace.
//!
//! A pivot that is not positive, or whose value after elimination has lost
//! all but [`PIVOT_TOLERANCE`] of the diagonal it started from, means Ω is
//! singular along that direction; it is reported with the variable it
//! belongs to rather than letting a garbage step through.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::solvers::LltError;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, simplicial, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side};

use super::block_cholesky::BlockCholesky;
use super::OmegaPattern;

/// Relative pivot below which Ω is treated as singular: `L_jj² < tol·Ω_jj`.
pub const PIVOT_TOLERANCE: f64 = 1e-13;

/// Unknowns from which faer's supernodal factorization replaces our block
/// factorization. On city10000 (30,000 unknowns) the two take the same
/// instructions (callgrind: 142 M vs 140 M per factorization) but ours runs
/// in 11–17 ms against faer's 21–24 ms here, so the block code covers every
/// dataset we have; past this size dense supernodes should win.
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
            Backend::Faer { .. } if self.is_supernodal() => "supernodal",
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
        let (symbolic, l_values, scratch) = match &mut self.backend {
            Backend::Block { chol, .. } => {
                chol.factorize(omega)?;
                self.factored = true;
                return Ok(());
            }
            Backend::Faer {
                symbolic,
                l_values,
                scratch,
            } => (symbolic, l_values, scratch),
        };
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
                scalar: self.perm_fwd[k],
            });
        }
        // Positive but numerically zero pivots: compare L_kk² with Ω's diagonal.
        let diag_slots = pattern.diagonal_slots();
        let check = |k: usize, l_kk: f64| -> Result<(), FactorizeError> {
            let s = self.perm_fwd[k];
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
        self.factored = true;
        Ok(())
    }

    /// Solves `Ω x = rhs` in place with the last factorization.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        assert!(self.factored, "solve needs a successful factorization");
        let n = rhs.len();
        let (symbolic, l_values, scratch) = match &mut self.backend {
            Backend::Block { chol, work } => {
                chol.solve_in_place(rhs, work);
                return;
            }
            Backend::Faer {
                symbolic,
                l_values,
                scratch,
            } => (symbolic, l_values, scratch),
        };
        let llt = LltRef::new(symbolic, l_values);
        let stack = MemStack::new(scratch);
        llt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            stack,
        );
    }

    /// Solves for several right-hand sides at once (column-major, `n × k`).
    pub fn solve_many_in_place(&mut self, rhs: &mut [f64], k: usize) {
        assert!(self.factored, "solve needs a successful factorization");
        let n = self.perm_fwd.len();
        let symbolic = match &mut self.backend {
            Backend::Block { chol, work } => {
                for col in rhs.chunks_exact_mut(n.max(1)).take(k) {
                    chol.solve_in_place(col, work);
                }
                return;
            }
            Backend::Faer {
                symbolic, l_values, ..
            } => LltRef::new(symbolic, l_values),
        };
        let llt = symbolic;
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

/// nnz(L) from the elimination tree's column counts of the permuted pattern.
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
