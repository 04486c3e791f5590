//! Incremental smoothing on a Bayes tree — iSAM2 (Kaess et al., "iSAM2:
//! Incremental smoothing and mapping using the Bayes tree", IJRR 2012).
//!
//! The chapter's solver is batch: linearize every factor, factor Ω = L Lᵀ,
//! solve, repeat. Eliminating variables one at a time (the chapter's
//! "Elimination is the Schur complement") writes one column of L per
//! variable, and the columns group into **cliques**: a clique's *frontal*
//! variables F are eliminated together, its *separator* S is the set of
//! later variables their columns reach. The clique stores the columns of L
//! it owns, `[L_FF; L_SF]` with the right-hand side y_F — the conditional
//! `p(δ_F | δ_S)` — and a clique's parent is the clique of the first
//! variable of its separator to be eliminated. That tree of conditionals is
//! the **Bayes tree**; its root holds the variables eliminated last.
//!
//! A new measurement touches few variables. If the ordering puts the newest
//! variables last, they sit in the root, and only the cliques on the paths
//! from the touched variables up to the root depend on the new factor:
//!
//! 1. **mark** the variables the new factors touch (and, every
//!    `relinearize_skip` updates, every variable sharing a factor with one
//!    whose δ exceeds `relinearize_threshold`: *fluid relinearization*
//!    moves its θ to θ ⊞ δ, so those factors must be linearized again);
//! 2. **remove the top**: each marked variable's clique and its path to the
//!    root. Below it hang *orphans*, subtrees untouched by the change, each
//!    summarized by the Schur complement its root passed up last time — its
//!    cached *separator factor* `(Λ̃_SS, η̃_S)`;
//! 3. **re-eliminate** only the removed part — its factors, linearized at
//!    θ, and the orphans' separator factors — in a minimum-degree order
//!    constrained to put the new factors' variables last, and hang the
//!    orphans back under the clique of their separator's first variable;
//! 4. **back-substitute** from the root, `L_FFᵀ δ_F = y_F − L_SFᵀ δ_S`, into
//!    every new clique and below any clique whose δ moved by more than
//!    `wildfire_threshold` since the cliques below last saw it (so changes
//!    under the threshold cannot pile up unseen); elsewhere δ stays as it
//!    was. [`IncrementalSmoother::best_estimate`] back-substitutes through
//!    every clique instead (GTSAM's `calculateBestEstimate`).
//!
//! **How often to relinearize.** [`IncrementalParams::default`] is GTSAM's
//! (threshold 0.1 checked every 10th update): a drive of M3500 then ends
//! 1.2e-2 above the batch minimum, the linearization error the threshold
//! leaves. [`IncrementalParams::thorough`] (0.01 every 50th, `springs
//! incremental`'s default) ends within 1e-4 of it with no final
//! relinearization, in about the same time or less: a check that moves many
//! variables at once removes their paths to the root — which overlap near
//! the root — and re-eliminates that top once, where frequent loose checks
//! re-eliminate much the same top again and again.
//!
//! [`Drive`] feeds a graph to the smoother one pose at a time, as a robot
//! produces it ([`Schedule`]: each factor enters with its newest pose); the
//! CLI's `springs incremental`, the bench against GTSAM (`bench/`) and the
//! figure beyond the chapter all drive through it.
//!
//! With thresholds 0 and relinearization on every update every variable is
//! re-eliminated every time, and an update is one Gauss–Newton step of the
//! whole graph from θ; the tests check that, and that the cliques hold
//! exactly the nnz(L) of a batch factorization under the tree's order.
//!
//! The marginal covariance of a variable needs only the conditionals on the
//! path from its clique to the root — for the newest pose, the root itself.
//!
//! ```
//! use springs_solver::factors::{Between, PosePrior};
//! use springs_solver::incremental::{IncrementalParams, IncrementalSmoother, Value};
//! use springs_solver::{Key, Noise, Se2};
//!
//! let mut isam = IncrementalSmoother::new(IncrementalParams::default()).unwrap();
//! let prior = PosePrior::new(0, [0.0, 0.0, 0.0], Noise::isotropic(0.1).unwrap()).unwrap();
//! isam.update(&[prior.into()], &[(Key::Pose(0), Value::Pose(Se2::new(0.1, 0.0, 0.0)))])
//!     .unwrap();
//! let odo = Noise::from_sigmas([0.1, 0.1, 0.05]).unwrap();
//! let step = Between::new(0, 1, [1.0, 0.0, 0.0], odo).unwrap();
//! let report = isam
//!     .update(&[step.into()], &[(Key::Pose(1), Value::Pose(Se2::new(1.2, 0.0, 0.0)))])
//!     .unwrap();
//! assert_eq!(report.reeliminated, 2);
//! let Value::Pose(x1) = isam.estimate_of(Key::Pose(1)).unwrap() else { unreachable!() };
//! assert!((x1.x() - 1.0).abs() < 1e-9);
//! // x1's marginal: the prior's 0.1² plus the odometry's 0.1² along x.
//! let sigma = isam.marginal_covariance(Key::Pose(1)).unwrap();
//! assert!((sigma[(0, 0)] - 0.02).abs() < 1e-9);
//! ```

mod clique;
mod drive;
mod error;
mod params;
mod smoother;
mod solve;
mod symbolic;
mod tree;
mod variables;

pub use clique::Clique;
pub use drive::{Drive, DriveStep, Schedule, Step};
pub use error::IncrementalError;
pub use params::IncrementalParams;
pub use smoother::{IncrementalSmoother, UpdateReport};
pub use tree::BayesTree;
pub use variables::Value;
