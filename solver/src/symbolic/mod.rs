//! Structure only: the graph with the numbers taken out.

mod structure;

pub use structure::GraphStructure;
