//! A memory budget for a solve, checked before anything of L is allocated.
//!
//! The symbolic analysis already knows what a factorization will hold:
//! nnz(L) and its blocks follow from the order alone
//! ([`column_counts`], in time proportional to Ω even when L is dense). So
//! a solve that could not fit is refused with its estimate and an ordering
//! that would fit, instead of growing until the machine runs out.
//!
//! The estimate counts what the workspace and the factorization allocate,
//! per item (bytes, 64-bit):
//!
//! ```text
//! per unknown (scalar)      96   b, b_trial, Δ, saved diagonal, trial values, permutation, LM's copies
//! per stored entry of Ω     32   Ω and Ω_trial values (16), row index (8), scatter entry (8)
//! per factor               160   its value slots and layout
//! per variable             256   block column arrays, L_KK⁻¹, the accumulator, ordering scratch
//! per off-diagonal L block  88   3×3 values (72), row, column and slot indices (12), growth slack
//! per nonzero of L (faer)   20   values (8), row indices (8), supernode padding
//! ```
//!
//! The block factorization (every variable ordering below
//! [`BLOCK_MAX_DIM`] unknowns) stores L as 3×3 blocks; faer's (larger
//! systems) as scalars. The graph and the file it came from are not
//! counted: they exist before the check (BENCHMARKS.md, "Peak memory",
//! sets the estimate beside measured peaks).
//!
//! ```
//! use springs_solver::factors::{Between, PosePrior};
//! use springs_solver::linear::{check_budget, estimate_solve};
//! use springs_solver::{FactorGraph, Noise, Ordering, Se2, SolverError, Values};
//!
//! let noise = Noise::isotropic(0.1).unwrap();
//! let mut graph = FactorGraph::new();
//! graph.add(PosePrior::new(0, [0.0; 3], noise).unwrap());
//! for i in 0..99 {
//!     graph.add(Between::new(i, i + 1, [1.0, 0.0, 0.0], noise).unwrap());
//! }
//! let values = Values {
//!     poses: (0..100).map(|i| Se2::new(i as f64, 0.0, 0.0)).collect(),
//!     ..Values::new()
//! };
//! let estimate = check_budget(&graph, &values, &Ordering::Amd, 1 << 30)?;
//! assert_eq!(estimate.counts.nnz_l, 100 * 6 + 99 * 9); // a chain: no fill
//! let Err(SolverError::OverBudget { estimate, budget, .. }) =
//!     check_budget(&graph, &values, &Ordering::Amd, 1000)
//! else {
//!     panic!("a 1000-byte budget cannot hold it")
//! };
//! assert!(estimate.bytes > budget);
//! # Ok::<(), SolverError>(())
//! ```

use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::ordering::{Ordering, OrderingError};
use crate::symbolic::{column_counts, EliminationCounts, GraphStructure};
use crate::variables::Values;

#[cfg(feature = "faer-cholesky")]
use super::cholesky::BLOCK_MAX_DIM;

/// The page's fixed budget for a reader's file: 512 MiB, well inside the
/// 4 GiB a wasm32 memory can address and what a phone's browser tab can
/// usually grow to.
pub const PAGE_MEMORY_BUDGET: u64 = 512 << 20;

const PER_SCALAR: u64 = 96;
const PER_OMEGA_ENTRY: u64 = 32;
const PER_FACTOR: u64 = 160;
const PER_VARIABLE: u64 = 256;
const PER_L_BLOCK: u64 = 88;
#[cfg(feature = "faer-cholesky")]
const PER_L_SCALAR_FAER: u64 = 20;

/// What a solve under one ordering will hold.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveEstimate {
    /// The ordering estimated.
    pub ordering: Ordering,
    /// nnz(Ω), nnz(L), fill and flops of its order.
    pub counts: EliminationCounts,
    /// Off-diagonal blocks of L.
    pub l_blocks: usize,
    /// Which factorization would run: "block" or "supernodal".
    pub method: &'static str,
    /// Bytes the workspace and the factorization will allocate.
    pub bytes: u64,
}

/// The estimate for eliminating `structure` in `order` (variable ids,
/// first first), which `ordering` gave.
pub fn estimate_solve(
    structure: &GraphStructure,
    order: &[usize],
    ordering: Ordering,
) -> Result<SolveEstimate, OrderingError> {
    let column = column_counts(structure, order)?;
    let counts = column.counts;
    let n = structure.num_variables() as u64;
    let base = PER_SCALAR * counts.total_dim as u64
        + PER_OMEGA_ENTRY * counts.nnz_omega as u64
        + PER_FACTOR * structure.factors.len() as u64
        + PER_VARIABLE * n;
    let (method, factor_bytes) = factor_storage(&counts, column.l_blocks as u64);
    Ok(SolveEstimate {
        ordering,
        counts,
        l_blocks: column.l_blocks,
        method,
        bytes: base.saturating_add(factor_bytes),
    })
}

/// Bytes of L itself, as [`SparseCholesky::analyze`](super::SparseCholesky::analyze)
/// would store it: whole 3×3 blocks, or faer's scalars.
fn factor_storage(counts: &EliminationCounts, l_blocks: u64) -> (&'static str, u64) {
    #[cfg(feature = "faer-cholesky")]
    if counts.total_dim >= BLOCK_MAX_DIM {
        return (
            "supernodal",
            PER_L_SCALAR_FAER.saturating_mul(counts.nnz_l as u64),
        );
    }
    #[cfg(not(feature = "faer-cholesky"))]
    let _ = counts;
    ("block", PER_L_BLOCK.saturating_mul(l_blocks))
}

/// `Ok(estimate)` when a solve of `graph` from `values` under `ordering`
/// fits in `budget` bytes; otherwise [`SolverError::OverBudget`] with the
/// estimate and the first of AMD, chronological, poses-first and
/// landmarks-first that fits (`None` when none does). The graph is checked
/// (and the order computed) exactly as the solve would.
pub fn check_budget(
    graph: &FactorGraph,
    values: &Values,
    ordering: &Ordering,
    budget: u64,
) -> Result<SolveEstimate, SolverError> {
    let structure = graph.validate(values)?;
    let wanted = estimate_ordering(&structure, ordering)?;
    if wanted.bytes <= budget {
        return Ok(wanted);
    }
    let fits = [
        Ordering::Amd,
        Ordering::Chronological,
        Ordering::PosesFirst,
        Ordering::LandmarksFirst,
    ]
    .into_iter()
    .filter(|o| o != ordering)
    .find_map(|o| {
        estimate_ordering(&structure, &o)
            .ok()
            .filter(|e| e.bytes <= budget)
    });
    Err(SolverError::OverBudget {
        estimate: Box::new(wanted),
        budget,
        fits: fits.map(Box::new),
    })
}

fn estimate_ordering(
    structure: &GraphStructure,
    ordering: &Ordering,
) -> Result<SolveEstimate, SolverError> {
    let ordering_error = |e: OrderingError| SolverError::Ordering {
        message: e.to_string(),
    };
    let order = ordering.variable_order(structure).map_err(ordering_error)?;
    estimate_solve(structure, &order, ordering.clone()).map_err(ordering_error)
}
