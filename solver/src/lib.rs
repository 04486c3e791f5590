#![forbid(unsafe_code)]
//! # springs-solver
//!
//! SLAM as least squares: SE(2) factor graphs, whitened factors with their
//! Jacobians, robust kernels, sparse Cholesky through faer, Gauss–Newton and
//! Levenberg–Marquardt, orderings and symbolic elimination, marginals.
//!
//! Layers, bottom up: `geometry` → `variables`, `noise`, `kernels` →
//! `factors` → `graph` → `symbolic`, `ordering` → `linear` → `optimizer`,
//! `marginals`.

pub mod certify;
pub mod error;
pub mod factors;
pub mod geometry;
pub mod graph;
pub mod incremental;
pub mod initialize;
pub mod kernels;
pub mod linear;
pub mod marginals;
pub mod noise;
pub mod optimizer;
pub mod ordering;
#[cfg(feature = "serde")]
pub mod serialize;
pub mod sort;
pub mod symbolic;
pub mod variables;

pub use error::SolverError;
pub use factors::{Factor, FactorModel};
pub use geometry::{LieGroup, Se2, So2};
pub use graph::FactorGraph;
pub use kernels::Kernel;
pub use marginals::Marginals;
pub use noise::Noise;
pub use ordering::{scalar_permutation, Ordering, OrderingError};
pub use symbolic::{eliminate, try_eliminate, Elimination, GraphStructure};
pub use variables::{BlockIndex, Key, Values, VarKind};
