//! Why an ordering could not be produced.

use std::fmt;

use crate::symbolic::StructureError;

/// An ordering request that cannot be honoured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OrderingError {
    /// The graph structure itself is malformed.
    Structure(StructureError),
    /// A custom order lists `got` variables; the graph has `expected`.
    WrongLength { expected: usize, got: usize },
    /// Entry `position` of a custom order names `variable`, which is not an
    /// id in `0..num_variables`.
    OutOfRange {
        position: usize,
        variable: usize,
        num_variables: usize,
    },
    /// A custom order names `variable` twice, at `first` and `second`.
    Duplicate {
        variable: usize,
        first: usize,
        second: usize,
    },
    /// faer's approximate minimum degree refused the pattern.
    Amd(faer::sparse::FaerError),
}

impl fmt::Display for OrderingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OrderingError::Structure(e) => write!(f, "malformed graph: {e}"),
            OrderingError::WrongLength { expected, got } => write!(
                f,
                "an order over {expected} variables must list {expected} ids, not {got}"
            ),
            OrderingError::OutOfRange {
                position,
                variable,
                num_variables,
            } => write!(
                f,
                "entry {position} of the order is {variable}, \
                 but ids run from 0 to {}",
                num_variables.saturating_sub(1)
            ),
            OrderingError::Duplicate {
                variable,
                first,
                second,
            } => write!(
                f,
                "variable {variable} appears twice in the order, \
                 at entries {first} and {second}"
            ),
            OrderingError::Amd(e) => write!(f, "approximate minimum degree failed: {e:?}"),
        }
    }
}

impl std::error::Error for OrderingError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            OrderingError::Structure(e) => Some(e),
            _ => None,
        }
    }
}

impl From<StructureError> for OrderingError {
    fn from(e: StructureError) -> Self {
        OrderingError::Structure(e)
    }
}
