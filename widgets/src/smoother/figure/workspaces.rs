//! Workspaces kept between solves of the same topology.
//!
//! A slider or a kernel change keeps the graph's topology (only the false
//! closure's toggle adds or removes a factor), so the ordering, Ω's pattern
//! and the symbolic factorization of the last solve are still right: the
//! next solve takes that workspace instead of analysing the graph again.
//! Reuse is invisible in the result — a solve only reads the workspace's
//! structure and overwrites every number in it (pinned by a test).

use springs_solver::optimizer::Workspace;
use springs_solver::{FactorGraph, Ordering, Values};

use super::error::SmootherError;

/// At most this many are kept: the figure's main run and its bad-start
/// row, each with the false closure in or out.
const KEEP: usize = 4;

#[derive(Default)]
pub(crate) struct Workspaces {
    /// Boxed: each moves between a run and this list as a pointer.
    #[allow(clippy::vec_box)]
    kept: Vec<Box<Workspace>>,
}

impl Workspaces {
    /// A workspace for `graph` over `values`: a kept one whose topology
    /// matches, else a new one.
    pub(crate) fn take(
        &mut self,
        graph: &FactorGraph,
        values: &Values,
        ordering: &Ordering,
    ) -> Result<Box<Workspace>, SmootherError> {
        match self.kept.iter().position(|w| w.matches(graph, values)) {
            Some(i) => Ok(self.kept.swap_remove(i)),
            None => Ok(Box::new(Workspace::new(graph, values, ordering)?)),
        }
    }

    #[cfg(test)]
    pub(crate) fn is_empty(&self) -> bool {
        self.kept.is_empty()
    }

    /// Keeps `workspace` for a later solve (the oldest goes past [`KEEP`]).
    pub(crate) fn give(&mut self, workspace: Box<Workspace>) {
        if self.kept.len() == KEEP {
            self.kept.remove(0);
        }
        self.kept.push(workspace);
    }
}
