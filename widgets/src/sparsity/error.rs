//! Why a Sparsity Scope request was refused. Every setter validates; none
//! panics on what the page sends.

use std::fmt;

use springs_solver::ordering::{OrderingError, ParseOrderingError};
use springs_solver::SolverError;

use super::ParsePresetError;
use crate::input::{CanvasError, OutOfRange};

#[derive(Clone, Debug, PartialEq)]
pub enum SparsityError {
    /// Not a preset's name.
    Preset(ParsePresetError),
    /// Not an ordering's name.
    OrderingName(ParseOrderingError),
    /// An ordering that does not fit the graph (a custom order that is not
    /// a permutation of its variables).
    Ordering(OrderingError),
    /// A variable id past the end of the graph.
    NoSuchVariable {
        variable: usize,
        num_variables: usize,
    },
    /// The scene's graph and values disagree.
    Scene(SolverError),
    /// A reader's variable id that is not a whole number in range.
    NotAVariable {
        id: f64,
        num_variables: usize,
    },
    /// A move with nothing selected to move.
    NothingSelected,
    /// A step outside `0..=steps`.
    Step(OutOfRange),
    /// A step between two whole ones.
    StepNotWhole {
        step: f64,
        steps: usize,
    },
    Canvas(CanvasError),
}

impl fmt::Display for SparsityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SparsityError::Preset(e) => e.fmt(f),
            SparsityError::OrderingName(e) => e.fmt(f),
            SparsityError::Ordering(e) => e.fmt(f),
            SparsityError::NoSuchVariable {
                variable,
                num_variables,
            } => write!(
                f,
                "there is no variable {variable}: the graph has {num_variables} (ids 0 to {})",
                num_variables.saturating_sub(1)
            ),
            SparsityError::Scene(e) => write!(f, "scene: {e}"),
            SparsityError::NotAVariable { id, num_variables } => write!(
                f,
                "variable must be a whole number between 0 and {}, got {id}",
                num_variables.saturating_sub(1)
            ),
            SparsityError::NothingSelected => f.write_str(
                "no variable is selected: click one, or focus the figure and use the arrow keys",
            ),
            SparsityError::Step(e) => e.fmt(f),
            SparsityError::StepNotWhole { step, steps } => write!(
                f,
                "step must be a whole number between 0 and {steps}, got {step}"
            ),
            SparsityError::Canvas(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SparsityError {}

impl From<ParsePresetError> for SparsityError {
    fn from(e: ParsePresetError) -> Self {
        SparsityError::Preset(e)
    }
}

impl From<ParseOrderingError> for SparsityError {
    fn from(e: ParseOrderingError) -> Self {
        SparsityError::OrderingName(e)
    }
}

impl From<OrderingError> for SparsityError {
    fn from(e: OrderingError) -> Self {
        SparsityError::Ordering(e)
    }
}

impl From<SolverError> for SparsityError {
    fn from(e: SolverError) -> Self {
        SparsityError::Scene(e)
    }
}

impl From<CanvasError> for SparsityError {
    fn from(e: CanvasError) -> Self {
        SparsityError::Canvas(e)
    }
}
