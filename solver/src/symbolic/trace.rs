//! The elimination game, step by step — what an animation needs.
//!
//! Step k eliminates one variable v. Its *clique* is the set of v's live
//! neighbours at that moment; eliminating v (a Schur complement on v's
//! block) makes every pair in the clique adjacent. The pairs that were not
//! adjacent before are the step's fill edges: a clique of size c creates at
//! most c(c−1)/2 of them (exercise 2: a landmark seen from p otherwise
//! unconnected poses creates exactly p(p−1)/2).

use super::pattern::BlockOrigin;

/// An edge of the filled graph that no factor supplies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FillEdge {
    /// The endpoint with the smaller id.
    pub a: usize,
    /// The endpoint with the larger id.
    pub b: usize,
    /// The variable whose elimination created the edge.
    pub created_by: usize,
}

/// One move of the elimination game.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EliminationStep {
    /// The variable eliminated at this step.
    pub variable: usize,
    /// Its live neighbours when it was eliminated, in elimination order:
    /// the rows of its column of L, top to bottom.
    pub clique: Vec<usize>,
    /// How the edge `variable–clique[i]` came to exist, for each `i`.
    pub origins: Vec<BlockOrigin>,
    /// The edges this step created, sorted by `(a, b)`.
    pub fill: Vec<FillEdge>,
}
