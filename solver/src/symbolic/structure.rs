//! The structure of a factor graph with the numbers taken out: which
//! variables exist, what kind each is, and which variables each factor
//! touches. Orderings and symbolic elimination need nothing more.

use crate::variables::{Key, VarKind};

/// Variables are numbered densely `0..n` ("variable ids"); factors are
/// listed in creation order, each as the ids it touches.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GraphStructure {
    /// The key of each variable id.
    pub keys: Vec<Key>,
    /// For each factor, in creation order, the variable ids it touches.
    pub factors: Vec<Vec<usize>>,
}

impl GraphStructure {
    pub fn num_variables(&self) -> usize {
        self.keys.len()
    }

    pub fn kind(&self, var: usize) -> VarKind {
        self.keys[var].kind()
    }

    pub fn dim(&self, var: usize) -> usize {
        self.keys[var].dim()
    }

    /// Total tangent dimension: 189 for the Apartment loop.
    pub fn total_dim(&self) -> usize {
        self.keys.iter().map(|k| k.dim()).sum()
    }
}
