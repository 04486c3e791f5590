//! Why the incremental figure refused a request. Nothing here panics on
//! what the page sends.

use std::fmt;

use springs_scenes::g2o::{ConvertError, G2oError};
use springs_solver::incremental::IncrementalError as SmootherError;
use springs_solver::SolverError;

use crate::input::{CanvasError, OutOfRange};

#[derive(Clone, Debug, PartialEq)]
pub enum IncrementalError {
    /// The incremental smoother refused an update (never for the
    /// Apartment; a reader's file could).
    Smoother(SmootherError),
    /// The batch re-solve failed.
    Batch(SolverError),
    /// A measured time that is not a finite number of milliseconds ≥ 0.
    Time(OutOfRange),
    /// Times recorded before any step was taken.
    NoStep,
    Canvas(CanvasError),
    /// A reader's file ([`FileDrive`](super::FileDrive)) the g2o/TORO
    /// reader or the converter refused.
    File(G2oError),
    Convert(ConvertError),
}

impl fmt::Display for IncrementalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IncrementalError::Smoother(e) => write!(f, "incremental update: {e}"),
            IncrementalError::Batch(e) => write!(f, "batch solve: {e}"),
            IncrementalError::Time(e) => e.fmt(f),
            IncrementalError::NoStep => write!(f, "no step has been taken to time"),
            IncrementalError::Canvas(e) => e.fmt(f),
            IncrementalError::File(e) => e.fmt(f),
            IncrementalError::Convert(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for IncrementalError {}

impl From<SmootherError> for IncrementalError {
    fn from(e: SmootherError) -> Self {
        IncrementalError::Smoother(e)
    }
}

impl From<SolverError> for IncrementalError {
    fn from(e: SolverError) -> Self {
        IncrementalError::Batch(e)
    }
}

impl From<CanvasError> for IncrementalError {
    fn from(e: CanvasError) -> Self {
        IncrementalError::Canvas(e)
    }
}

impl From<G2oError> for IncrementalError {
    fn from(e: G2oError) -> Self {
        IncrementalError::File(e)
    }
}

impl From<ConvertError> for IncrementalError {
    fn from(e: ConvertError) -> Self {
        IncrementalError::Convert(e)
    }
}
