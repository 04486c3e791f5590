//! The structure of a factor graph with the numbers taken out: which
//! variables exist, what kind each is, and which variables each factor
//! touches. Orderings and symbolic elimination need nothing more.

use super::StructureError;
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

    /// Where each variable's scalars start in the natural layout of the
    /// stacked tangent vector: `offset(v) = Σ_{u < v} dim(u)`. One entry per
    /// variable; the last block ends at [`total_dim`](Self::total_dim).
    pub fn offsets(&self) -> Vec<usize> {
        let mut next = 0;
        self.keys
            .iter()
            .map(|k| {
                let at = next;
                next += k.dim();
                at
            })
            .collect()
    }

    /// Checks that every factor names only ids in `0..n`. Orderings and
    /// elimination call this first, so a malformed structure is an error,
    /// never a panic. (Repeated ids inside a factor and empty factors are
    /// allowed: a factor is read as the *set* of ids it touches.)
    pub fn validate(&self) -> Result<(), StructureError> {
        let n = self.num_variables();
        for (factor, ids) in self.factors.iter().enumerate() {
            if let Some(&variable) = ids.iter().find(|&&v| v >= n) {
                return Err(StructureError::FactorOutOfRange {
                    factor,
                    variable,
                    num_variables: n,
                });
            }
        }
        Ok(())
    }
}
