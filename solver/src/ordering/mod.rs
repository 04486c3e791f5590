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
//! | `MinimumDegree`    | `min-degree`      | greedy: eliminate the live variable of least scalar degree in the filled graph, ties by lowest id |
//! | `Amd`              | `amd`             | faer's approximate minimum degree on Ω's scalar pattern, compressed to variables |
//! | `Chronological`    | `chronological`   | poses by index, landmarks by first sighting, scalars, never-touched last |
//! | `PosesFirst`       | `poses-first`     | poses, landmarks, scalars, each by index |
//! | `LandmarksFirst`   | `landmarks-first` | landmarks, poses, scalars — the Schur trick |
//! | `Custom(perm)`     | `custom`          | a caller's permutation, validated |
//!
//! **Degree is counted in scalars.** Minimum degree picks the live variable
//! whose live neighbours hold the fewest scalars, w(v) = Σ_{u∈C(v)} dim u,
//! not the one with the fewest neighbours |C(v)|. Eliminating v writes a
//! d_v × w column of L and a w × w Schur update, so w — not |C(v)| — is v's
//! degree in Ω's scalar matrix: this is classical minimum degree on the
//! scalar pattern, restricted to orders that keep each block together, and
//! it is what AMD's supervariables measure too. We measured both rules (ties
//! by lowest id in each). On the hub, the Apartment loop and synthetic
//! landmark loops they pick the same order, since poses and landmarks
//! differ in dimension only 3 : 2. On 200 random pose + landmark graphs
//! (200 poses, 60 landmarks, shuffled ids) the scalar degree gave the
//! smaller nnz(L) on 198, with 5.6 % less nnz(L) and 13 % fewer flops in
//! total. The cost of tracking it is nil: the weighted degree is updated
//! during the same clique merge that updates the adjacency.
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

pub(crate) use amd::faer_amd;
pub use custom::validate_permutation;
pub use error::OrderingError;
pub use name::ParseOrderingError;
pub use scalar::{inverse_permutation, scalar_permutation};

use crate::symbolic::GraphStructure;

/// How to order the variables for elimination.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Ordering {
    /// Greedy exact minimum degree (exercise 7), degree in scalars.
    MinimumDegree,
    /// faer's approximate minimum degree, on Ω's scalar pattern.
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
