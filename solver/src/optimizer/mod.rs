//! Optimizers: Gauss–Newton and Levenberg–Marquardt (the chapter's boxes)
//! and Powell's dogleg over a [`Workspace`], graduated non-convexity as a
//! wrapper over Levenberg–Marquardt, the robust back ends as a typed menu
//! ([`BackEndKind`]), one stepping interface for all of them ([`Stepper`],
//! [`TrialMethod`]), and [`solve`], the default start and back end for a
//! whole graph.

mod back_end;
mod dogleg;
mod gauss_newton;
mod gnc;
mod levenberg_marquardt;
mod report;
mod solve;
mod stepper;
mod workspace;

pub use back_end::{BackEnd, BackEndKind, BackEndSolution, OutOfRange, Parameter, Unit};
pub use dogleg::{dogleg, Dogleg, DoglegConfig};
pub use gauss_newton::{gauss_newton, gauss_newton_with, GaussNewton, GnConfig};
pub use gnc::{
    graduated_non_convexity, GncConfig, GncError, GncIteration, GncReport, GncSolution,
    GncTermination, GraduatedNonConvexity,
};
pub use levenberg_marquardt::{levenberg_marquardt, LevenbergMarquardt, LmConfig};
pub use report::{Report, Termination, Trial};
pub use solve::{solve, Method, SolveConfig, Solved, CONVERGED_PREDICTED_DECREASE};
pub use stepper::{Bound, Iterate, Progress, Stepper, TrialMethod};
pub use workspace::Workspace;

use crate::variables::Values;

/// An estimate and how it was reached.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub values: Values,
    pub report: Report,
}
