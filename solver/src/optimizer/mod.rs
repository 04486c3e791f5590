//! Optimizers: Gauss–Newton and Levenberg–Marquardt over a [`Workspace`].

mod gauss_newton;
mod levenberg_marquardt;
mod report;
mod workspace;

pub use gauss_newton::{gauss_newton, gauss_newton_with, GnConfig};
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
