#![forbid(unsafe_code)]
//! # springs-solver
//!
//! SLAM as least squares: SE(2) factor graphs, whitened factors with their
//! Jacobians, robust kernels, sparse Cholesky through faer, Gauss–Newton and
//! Levenberg–Marquardt, orderings and symbolic elimination, marginals.

pub mod geometry;
pub mod ordering;
pub mod symbolic;
pub mod variables;

pub use symbolic::GraphStructure;
pub use variables::{Key, VarKind};
