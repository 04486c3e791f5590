//! Optimizers: Gauss–Newton and Levenberg–Marquardt (the chapter's boxes)
//! and Powell's dogleg over a [`Workspace`], graduated non-convexity as a
//! wrapper over Levenberg–Marquardt, and [`solve`], the default start and
//! back end for a whole graph.

mod dogleg;
mod gauss_newton;
mod gnc;
mod levenberg_marquardt;
mod report;
mod solve;
mod workspace;

pub use dogleg::{dogleg, Dogleg, DoglegConfig};
pub use gauss_newton::{gauss_newton, gauss_newton_with, GnConfig};
pub use gnc::{
    graduated_non_convexity, BackEnd, BackEndSolution, GncConfig, GncError, GncIteration,
    GncReport, GncSolution, GncTermination, GraduatedNonConvexity,
};
pub use levenberg_marquardt::{levenberg_marquardt, LevenbergMarquardt, LmConfig};
pub use report::{Report, Termination, Trial};
pub use solve::{solve, Method, SolveConfig, Solved, CONVERGED_PREDICTED_DECREASE};
pub use workspace::Workspace;

use crate::variables::Values;

/// An estimate and how it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub values: Values,
    pub report: Report,
}
