//! Optimizers: Gauss–Newton and Levenberg–Marquardt over a [`Workspace`],
//! and graduated non-convexity as a wrapper over Levenberg–Marquardt.

mod gauss_newton;
mod gnc;
mod levenberg_marquardt;
mod report;
mod workspace;

pub use gauss_newton::{gauss_newton, gauss_newton_with, GnConfig};
pub use gnc::{
    graduated_non_convexity, BackEnd, BackEndSolution, GncConfig, GncError, GncIteration,
    GncReport, GncSolution, GncTermination, GraduatedNonConvexity,
};
pub use levenberg_marquardt::{levenberg_marquardt, LevenbergMarquardt, LmConfig};
pub use report::{Report, Termination, Trial};
pub use workspace::Workspace;

use crate::variables::Values;

/// An estimate and how it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub values: Values,
    pub report: Report,
}
