//! Elimination orderings over variables — "ordering is the algorithm".
//!
//! An ordering is the sequence in which the elimination game removes
//! variables; it decides the fill, hence nnz(L) and the factorization flops,
//! while leaving the solution unchanged. Every ordering here returns
//! *variable ids, first eliminated first*; [`scalar_permutation`] expands
//! one to the stacked tangent vector in faer's forward convention.
//!
//! | [`Ordering`]       | name              | rule |
//! |--------------------|-------------------|------|
//! | `MinimumDegree`    | `min-degree`      | greedy: eliminate the live variable of least degree in the filled graph, ties by lowest id |
//! | `Amd`              | `amd`             | faer's approximate minimum degree on the variable graph |
//! | `Chronological`    | `chronological`   | poses by index, landmarks by first sighting, scalars, never-touched last |
//! | `PosesFirst`       | `poses-first`     | poses, landmarks, scalars, each by index |
//! | `LandmarksFirst`   | `landmarks-first` | landmarks, poses, scalars — the Schur trick |
//! | `Custom(perm)`     | `custom`          | a caller's permutation, validated |
//!
//! **Degree is counted in variables.** Minimum degree picks the variable
//! with the fewest live neighbours, not the fewest neighbouring *scalars*
//! (Σ dim). A scalar-weighted degree tracks the true cost of a step more
//! closely — eliminating v writes d_v·w scalar entries, w = Σ_{u∈C(v)} dim u —
//! but in SLAM graphs dimensions differ by at most 3:2 between poses and
//! landmarks, so the two rules agree except on ties, and the variable count
//! is what the elimination game shows on screen ("eliminate the node with
//! fewest edges"), is what AMD sees on the block graph, and gives ties that
//! a reader can predict. MODULE_MEASUREMENT
//!
//! ```
//! use springs_solver::ordering::Ordering;
//! use springs_solver::symbolic::{eliminate, GraphStructure};
//! use springs_solver::Key;
//!
//! // A landmark m0 (id 3) seen from three chained poses.
//! let s = GraphStructure {
//!     keys: vec![Key::Pose(0), Key::Pose(1), Key::Pose(2), Key::Landmark(0)],
//!     factors: vec![vec![0], vec![0, 1], vec![1, 2], vec![0, 3], vec![1, 3], vec![2, 3]],
//! };
//! let first = eliminate(&s, &Ordering::LandmarksFirst.variable_order(&s).unwrap());
//! let best = eliminate(&s, &Ordering::MinimumDegree.variable_order(&s).unwrap());
//! assert_eq!(first.fill_edges, 1); // x0–x2, welded by m0
//! assert_eq!(best.fill_edges, 0);
//! assert!(best.nnz_l < first.nnz_l);
//! ```

mod amd;
mod by_kind;
mod chronological;
mod custom;
mod error;
mod min_degree;
mod name;
mod scalar;

pub use custom::validate_permutation;
pub use error::OrderingError;
pub use name::ParseOrderingError;
pub use scalar::{inverse_permutation, scalar_permutation};

use crate::symbolic::GraphStructure;

/// How to order the variables for elimination.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Ordering {
    /// Greedy exact minimum degree (exercise 7), degree in variables.
    MinimumDegree,
    /// faer's approximate minimum degree, on the variable graph.
    Amd,
    /// Creation order: poses in time, landmarks as first seen.
    Chronological,
    /// Poses, then landmarks, then scalars, each by index.
    PosesFirst,
    /// Landmarks, then poses, then scalars — the "Schur trick".
    LandmarksFirst,
    /// A caller's order: variable ids, first eliminated first.
    Custom(Vec<usize>),
}

impl Ordering {
    /// The elimination order for `s`: variable ids, first eliminated first,
    /// a permutation of `0..n`.
    pub fn variable_order(&self, s: &GraphStructure) -> Result<Vec<usize>, OrderingError> {
        s.validate()?;
        match self {
            Ordering::MinimumDegree => Ok(min_degree::minimum_degree(s)),
            Ordering::Amd => amd::approximate_minimum_degree(s),
            Ordering::Chronological => Ok(chronological::chronological(s)),
            Ordering::PosesFirst => Ok(by_kind::poses_first(s)),
            Ordering::LandmarksFirst => Ok(by_kind::landmarks_first(s)),
            Ordering::Custom(perm) => {
                validate_permutation(perm, s.num_variables())?;
                Ok(perm.clone())
            }
        }
    }
}
