//! Why an incremental update was refused. A refused update leaves the
//! smoother as it was, except for [`IncrementalError::Singular`] and
//! [`IncrementalError::NonFinite`], found while factoring: the smoother
//! must then be rebuilt.

use std::fmt;

use crate::variables::Key;

#[derive(Clone, Debug, PartialEq)]
pub enum IncrementalError {
    /// A parameter out of its range.
    BadParameter { name: &'static str, value: f64 },
    /// A new factor names a variable that has no value, old or new.
    MissingValue { factor: usize, key: Key },
    /// A new value for a variable the smoother already has (or given twice).
    DuplicateValue { key: Key },
    /// A new variable that no factor touches: nothing determines it.
    Unconstrained { key: Key },
    /// A new value with a NaN or infinite coordinate.
    NonFiniteValue { key: Key },
    /// A new value of another kind than its key (a point for a pose).
    KindMismatch { key: Key },
    /// The information along this variable's component is (numerically)
    /// zero: the new factors leave it undetermined.
    Singular { key: Key, component: usize },
    /// A factor's residual or Jacobian was not finite at the linearization
    /// point.
    NonFinite { key: Key },
    /// A question about a variable the smoother does not have.
    UnknownKey { key: Key },
}

impl fmt::Display for IncrementalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IncrementalError::BadParameter { name, value } => {
                write!(
                    f,
                    "{name} must be a finite number ≥ 0 (skip ≥ 1), got {value}"
                )
            }
            IncrementalError::MissingValue { factor, key } => {
                write!(f, "new factor {factor} touches {key}, which has no value")
            }
            IncrementalError::DuplicateValue { key } => {
                write!(f, "{key} already has a value")
            }
            IncrementalError::Unconstrained { key } => {
                write!(f, "no factor touches the new variable {key}")
            }
            IncrementalError::NonFiniteValue { key } => {
                write!(f, "the new value of {key} is not finite")
            }
            IncrementalError::KindMismatch { key } => {
                write!(f, "the new value of {key} is not a {:?}", key.kind())
            }
            IncrementalError::Singular { key, component } => write!(
                f,
                "the system is singular along component {component} of {key}"
            ),
            IncrementalError::NonFinite { key } => {
                write!(f, "a factor on {key} has a non-finite residual or Jacobian")
            }
            IncrementalError::UnknownKey { key } => write!(f, "{key} is not in the smoother"),
        }
    }
}

impl std::error::Error for IncrementalError {}
