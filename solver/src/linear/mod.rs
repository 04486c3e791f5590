//! The linear layer: Ω's pattern, assembly, sparse Cholesky, the Schur
//! complement, and the memory a solve will take.

mod assemble;
mod block_cholesky;
mod block_kernels;
mod budget;
mod cholesky;
mod pattern;
mod schur;

pub use assemble::{linearize_graph, NormalEquations};
pub use budget::{check_budget, estimate_solve, SolveEstimate, PAGE_MEMORY_BUDGET};
pub use cholesky::{
    FactorizeError, ScalarOrdering, SparseCholesky, BLOCK_MAX_DIM, PIVOT_TOLERANCE,
    SUPERNODAL_MIN_DIM,
};
pub use pattern::OmegaPattern;
pub use schur::{schur_marginalize, SchurComplement};
