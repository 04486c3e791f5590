//! The solver's errors: what went wrong, with the data to say where.

use std::fmt;

use crate::linear::SolveEstimate;
use crate::variables::Key;

#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// The graph has no factors.
    EmptyGraph,
    /// A factor names a variable that has no value.
    MissingVariable { factor: usize, key: Key },
    /// A variable no factor touches: Ω has an empty row for it.
    Unconstrained { key: Key },
    /// A connected part of the graph has nothing tying it to the world frame.
    MissingPrior { key: Key },
    /// Cholesky met a zero or negative pivot.
    Singular { key: Key, component: usize },
    /// A NaN or infinity appeared.
    NonFinite { what: &'static str },
    /// The ordering was refused.
    Ordering { message: String },
    /// The workspace was analysed for a graph with other factors.
    TopologyChanged,
    /// faer could not allocate its workspace.
    OutOfMemory,
    /// The solve would take more memory than its budget: refused before
    /// the factorization is set up, with the estimate and the first
    /// ordering whose estimate fits (`None`: none does).
    OverBudget {
        estimate: Box<SolveEstimate>,
        budget: u64,
        fits: Option<Box<SolveEstimate>>,
    },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::EmptyGraph => write!(f, "the graph has no factors: nothing to solve"),
            SolverError::MissingVariable { factor, key } => write!(
                f,
                "factor {factor} refers to {key}, which has no initial value"
            ),
            SolverError::Unconstrained { key } => write!(
                f,
                "{key} is not touched by any factor, so nothing determines it"
            ),
            SolverError::MissingPrior { key } => write!(
                f,
                "the part of the graph containing {key} has no prior: it can slide and turn \
                 freely (a gauge freedom), so Ω is singular. Add a prior on one of its poses"
            ),
            SolverError::Singular { key, component } => write!(
                f,
                "Ω is singular or indefinite at {key} (component {component}): the graph does \
                 not determine it. A prior (gauge) is probably missing, or its measurements \
                 are degenerate (e.g. parallel bearings)"
            ),
            SolverError::NonFinite { what } => {
                write!(f, "{what} is not a finite number; the solve was stopped")
            }
            SolverError::Ordering { message } => write!(f, "bad ordering: {message}"),
            SolverError::TopologyChanged => write!(
                f,
                "the graph's factors changed since its workspace was built; \
                 build a new workspace after adding or removing factors"
            ),
            SolverError::OutOfMemory => write!(f, "out of memory for the sparse factorization"),
            SolverError::OverBudget {
                estimate,
                budget,
                fits,
            } => {
                write!(
                    f,
                    "the solve would take about {} ({} bytes; nnz(L) = {} under the {} \
                     ordering), over the memory budget of {} ({budget} bytes); refused before \
                     factorizing",
                    bytes(estimate.bytes),
                    estimate.bytes,
                    estimate.counts.nnz_l,
                    estimate.ordering.name(),
                    bytes(*budget)
                )?;
                match fits {
                    Some(e) => write!(
                        f,
                        ". The {} ordering would fit: about {} (nnz(L) = {})",
                        e.ordering.name(),
                        bytes(e.bytes),
                        e.counts.nnz_l
                    ),
                    None => write!(f, ". No ordering fits; raise the budget"),
                }
            }
        }
    }
}

/// Bytes in MiB, or GiB from 1 GiB on.
fn bytes(b: u64) -> String {
    let mib = b as f64 / f64::from(1u32 << 20);
    if mib >= 1024.0 {
        format!("{:.1} GiB", mib / 1024.0)
    } else {
        format!("{mib:.1} MiB")
    }
}

impl SolverError {
    /// The variable the error is about, if it names one.
    pub fn key(&self) -> Option<Key> {
        match self {
            SolverError::MissingVariable { key, .. }
            | SolverError::Unconstrained { key }
            | SolverError::MissingPrior { key }
            | SolverError::Singular { key, .. } => Some(*key),
            _ => None,
        }
    }
}

impl std::error::Error for SolverError {}
