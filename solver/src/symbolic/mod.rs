//! Structure only: the graph with the numbers taken out, and what
//! eliminating it in a given order costs.
//!
//! - [`GraphStructure`] — variables (by key) and which ids each factor touches;
//! - [`variable_graph`] / [`nnz_omega`] — the block pattern of Ω, which is the
//!   adjacency of the factor graph ("Ω is a picture of the graph");
//! - [`eliminate`] → [`Elimination`] — the elimination game played along an
//!   order: nnz(L), fill edges, flops, the block pattern of L with each block
//!   marked original or fill, and a step-by-step trace for animation;
//! - [`count_elimination`] → [`EliminationCounts`] — the same counts without
//!   storing L, in O(nnz(L)) time: for sweeps over large graphs;
//! - [`column_counts`] — the same counts in O(nnz(Ω)) time, before anything
//!   of L exists: what a memory budget asks before a solve starts.

mod column_counts;
mod column_structure;
mod counts;
mod elimination;
pub(crate) mod elimination_graph;
mod error;
mod fill_origin;
mod pattern;
mod structure;
mod trace;
mod variable_graph;

pub use column_counts::{column_counts, ColumnCounts};
pub use counts::{count_elimination, EliminationCounts};
pub use elimination::{eliminate, try_eliminate, Elimination};
pub use error::StructureError;
pub use pattern::{BlockOrigin, LBlock};
pub use structure::GraphStructure;
pub use trace::{EliminationStep, FillEdge};
pub use variable_graph::{nnz_omega, variable_graph};
