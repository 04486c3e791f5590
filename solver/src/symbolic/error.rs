//! What can be wrong with a [`GraphStructure`](super::GraphStructure) handed
//! in from outside.

use std::fmt;

/// A structure that does not describe a graph over its own variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StructureError {
    /// Factor `factor` (creation index) names variable id `variable`, but only
    /// ids `0..num_variables` exist.
    FactorOutOfRange {
        factor: usize,
        variable: usize,
        num_variables: usize,
    },
}

impl fmt::Display for StructureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StructureError::FactorOutOfRange {
                factor,
                variable,
                num_variables,
            } => write!(
                f,
                "factor {factor} touches variable {variable}, \
                 but the graph has only {num_variables} variables"
            ),
        }
    }
}

impl std::error::Error for StructureError {}
