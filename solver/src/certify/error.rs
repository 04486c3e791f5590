//! Why a graph cannot be certified.

use std::fmt;

/// The chordal relaxation covers pose graphs only: SE(2) poses joined by
/// relative-pose measurements under least squares.
#[derive(Clone, Debug, PartialEq)]
pub enum CertifyError {
    /// Landmarks seen so often that eliminating them pairwise (`problem.rs`)
    /// would make more than [`MAX_SIGHTING_PAIRS`](super::MAX_SIGHTING_PAIRS) terms.
    TooManySightings { pairs: usize },
    /// A factor that is neither a between factor nor the gauge prior.
    Unsupported { factor: usize, what: &'static str },
    /// A robust kernel: the certificate is for least squares.
    RobustKernel { factor: usize, kernel: &'static str },
    /// More than one pose prior: only one, fixing the gauge, is ignored.
    Priors { count: usize },
    /// No between factor.
    NoEdges,
    /// The between factors do not join every pose into one graph.
    Disconnected { pose: usize },
    /// A factor names a pose with no value.
    MissingPose { factor: usize, pose: usize },
    /// A NaN or infinity appeared.
    NonFinite { what: &'static str },
    /// A sparse factorization could not be set up.
    OutOfMemory,
}

impl CertifyError {
    /// Whether this says what kind of graph it is (landmarks, a robust
    /// kernel, several priors, another factor) rather than that something
    /// went wrong: "not certifiable", not an error in the input.
    pub fn about_the_graph(&self) -> bool {
        matches!(
            self,
            CertifyError::TooManySightings { .. }
                | CertifyError::Unsupported { .. }
                | CertifyError::RobustKernel { .. }
                | CertifyError::Priors { .. }
        )
    }
}

impl fmt::Display for CertifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CertifyError::TooManySightings { pairs } => write!(
                f,
                "not certifiable here: the landmarks' sightings make {pairs} pairs \
                 (at most {} are eliminated)",
                super::problem::MAX_SIGHTING_PAIRS
            ),
            CertifyError::Unsupported { factor, what } => {
                write!(f, "not certifiable: factor {factor} is a {what}")
            }
            CertifyError::RobustKernel { factor, kernel } => write!(
                f,
                "not certifiable: factor {factor} has the robust kernel {kernel} \
                 (the certificate is for least squares)"
            ),
            CertifyError::Priors { count } => write!(
                f,
                "not certifiable: {count} pose priors (one, fixing the gauge, is allowed)"
            ),
            CertifyError::NoEdges => write!(f, "not certifiable: no between factor"),
            CertifyError::Disconnected { pose } => write!(
                f,
                "not certifiable: pose {pose} is not joined to pose 0 by between factors"
            ),
            CertifyError::MissingPose { factor, pose } => {
                write!(
                    f,
                    "factor {factor} refers to pose {pose}, which has no value"
                )
            }
            CertifyError::NonFinite { what } => write!(f, "{what} is not finite"),
            CertifyError::OutOfMemory => write!(f, "out of memory for the sparse factorization"),
        }
    }
}

impl std::error::Error for CertifyError {}
