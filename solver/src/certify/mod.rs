//! A certificate of global optimality for SE(2) pose graphs — the chapter's
//! robustness ladder, step 4 (SE-Sync: Rosen, Carlone, Bandeira, Leonard,
//! IJRR 2019).
//!
//! **The chordal problem.** Stack the poses as `X = [t₁ R₁ | … | tₙ Rₙ]`
//! (2 × 3n: each pose is three columns of X, its translation and its
//! rotation's two columns). The chordal cost of an edge (i, j) with
//! measurement (R̃, t̃) and weights (κ, τ) ([`Weighting`], `weights.rs`)
//! is `κ‖Rⱼ − RᵢR̃‖²_F + τ‖tⱼ − tᵢ − Rᵢt̃‖²`, each a squared norm of
//! `X a` for a fixed column vector a, so `F(X) = tr(X M Xᵀ)` with a sparse
//! positive semidefinite 3n × 3n matrix M with one 3×3 block per pose pair
//! an edge joins (SE-Sync's objective; no ½ — city10000 under SE-Sync's
//! weights gives its published 6.386e2 this way).
//!
//! **Landmarks** seen as points or by range and bearing are minimised out
//! exactly (`problem.rs`): each pair of sightings of one landmark becomes a
//! translation-only pose-pose term, so everything below stays over poses;
//! two sightings from one pose leave a constant c in F.
//!
//! **First-order conditions.** With the constraints `RᵢᵀRᵢ = I` and the
//! Lagrangian `tr(XMXᵀ) − Σ tr(Λᵢ(RᵢᵀRᵢ − I))`, stationarity is
//! `X M = X Λ̄`, `Λ̄ = diag(0, Λ₁, …)`: the translation columns of `XM`
//! vanish and `Λᵢ = sym(Rᵢᵀ (XM)_{Rᵢ})` ([`multipliers`]). At a critical
//! point `F(X̂) = tr(Λ) + c`.
//!
//! **The certificate.** `S = M − Λ̄`. For any feasible X,
//! `F(X) = tr(S XᵀX) + tr(Λ)`, and minimising the translations out leaves
//! `tr(Q RᵀR)` with `Q − Λ` the Schur complement of S on the rotations; so
//! if `λ_min(Q − Λ) ≥ −η`, every feasible X has
//! `F(X) ≥ tr(Λ) − η‖R‖²_F = tr(Λ) − 2nη`: a lower bound on the global
//! minimum, `F(X̂) − (tr(Λ) − 2nη)` the suboptimality bound. We test
//! `Q − Λ + ηI ≻ 0` without forming the dense Q: `S + ηD` (D = I on the
//! rotation scalars, 0 on the translations) plus an anchor `c e₀e₀ᵀ` on
//! pose 0's translation (S's translation gauge `[1; 0]` is its only null
//! direction there) is positive definite exactly when `Q − Λ + ηI` is (a
//! Schur complement over the anchored Laplacian), and the solver's block
//! sparse Cholesky factors it — it fails on a non-positive pivot.
//! η = [`ETA_RELATIVE`] · max diag M. The rotation gauge `X̂ᵀ` (S X̂ᵀ = 0)
//! is lifted by η itself.
//!
//! **When it fails** the estimate is not the global minimum of the
//! relaxation (for 2-D sets the relaxation has been exact in every
//! published case): S has a negative eigenvalue, found as the largest of
//! `(Q − Λ + σI)⁻¹` by Lanczos through the same Cholesky, and its
//! eigenvector v is the direction out: in rank 3 (`[X; α vᵀ]`) it lowers F
//! at second order. [`escape`] takes that step, refines on (St(3,2) × ℝ³)ⁿ,
//! rounds back to SE(2) and refines again.
//!
//! **What it says about our cost.** Under [`Weighting::Bound`] each
//! chordal term is at most the geodesic term `½‖Log(z⁻¹xᵢ⁻¹xⱼ)‖²_Ω`, so the
//! dual bound is below the global minimum J* of the chapter's cost too, and
//! `(J(x̂) − bound) / bound` bounds how far x̂ is from the best map.
//!
//! ```
//! use springs_solver::certify::{certify, Weighting};
//! use springs_solver::factors::{Between, PosePrior};
//! use springs_solver::{FactorGraph, Noise, Se2, Values};
//!
//! // A square with one loop closure, solved exactly: certified.
//! let noise = Noise::from_sigmas([0.1, 0.1, 0.05]).unwrap();
//! let mut g = FactorGraph::new();
//! g.add(PosePrior::new(0, [0.0; 3], noise).unwrap());
//! for i in 0..4 {
//!     g.add(Between::new(i, (i + 1) % 4, [1.0, 0.0, std::f64::consts::FRAC_PI_2], noise).unwrap());
//! }
//! let values = Values {
//!     poses: vec![Se2::new(0.0, 0.0, 0.0), Se2::new(1.0, 0.0, 1.5708),
//!                 Se2::new(1.0, 1.0, 3.1416), Se2::new(0.0, 1.0, -1.5708)],
//!     ..Values::default()
//! };
//! let c = certify(&g, &values, Weighting::SeSync).unwrap();
//! assert!(c.certified);
//! assert!(c.objective < 1e-12 && c.lower_bound <= c.objective);
//! ```

mod certificate;
mod error;
mod escape;
mod lanczos;
mod problem;
mod refine;
mod system;
mod verdict;
mod weights;

#[cfg(test)]
mod tests;

pub use certificate::{multipliers, ETA_RELATIVE};
pub use error::CertifyError;
pub use escape::{escape, Escape};
pub use lanczos::largest_eigenpair;
pub use problem::{ChordalProblem, Edge, MAX_SIGHTING_PAIRS};
pub use refine::{refine, Refinement};
pub use verdict::{verdict, Verdict};
pub use weights::Weighting;

use certificate::Outcome;
use system::SparseSystem;

use crate::geometry::Se2;
use crate::graph::FactorGraph;
use crate::variables::Values;

/// Iterations of the refinement to a critical point.
pub const REFINE_ITERATIONS: usize = 100;

/// The verdict on one estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    pub weighting: Weighting,
    /// The critical point of F the estimate was refined to.
    pub poses: Vec<Se2>,
    /// `F(x̂)` there.
    pub objective: f64,
    /// `tr(Λ)`.
    pub multipliers_trace: f64,
    /// The shift of the Cholesky test.
    pub eta: f64,
    /// `tr(Λ) + c − 2nη` (c: [`ChordalProblem::constant`]): a lower bound
    /// on F's global minimum when certified.
    pub lower_bound: f64,
    pub certified: bool,
    /// The most negative eigenvalue of S and its eigenvector (translation
    /// and rotation scalars, pose by pose), when not certified.
    pub escape: Option<(f64, Vec<f64>)>,
    pub refinement: RefinementSummary,
    /// The chapter's cost J at the estimate given.
    pub geodesic_cost: f64,
}

/// How the refinement went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefinementSummary {
    pub iterations: usize,
    /// `‖∇F‖∞` at the last linearization.
    pub gradient: f64,
    /// `max ‖(XM)_{tᵢ}‖` at the refined point (zero at a critical point).
    pub translation_gradient: f64,
    /// F at the estimate given, before refining.
    pub initial_objective: f64,
}

impl Certificate {
    /// `F(x̂) − lower bound`.
    pub fn suboptimality(&self) -> f64 {
        self.objective - self.lower_bound
    }

    /// `(F(x̂) − bound) / bound`.
    pub fn relative_suboptimality(&self) -> f64 {
        self.suboptimality() / self.lower_bound.abs().max(f64::MIN_POSITIVE)
    }

    /// Under [`Weighting::Bound`] and certified: `(J(x̂) − bound) / bound`,
    /// how far the given estimate's cost can be above the best possible.
    pub fn geodesic_gap(&self) -> Option<f64> {
        (self.certified && self.weighting == Weighting::Bound && self.lower_bound > 0.0)
            .then(|| (self.geodesic_cost - self.lower_bound) / self.lower_bound)
    }
}

/// Refines `values` to a critical point of the chordal objective of
/// `graph` under `weighting` and tests the certificate there.
pub fn certify(
    graph: &FactorGraph,
    values: &Values,
    weighting: Weighting,
) -> Result<Certificate, CertifyError> {
    let problem = ChordalProblem::from_graph(graph, values.poses.len(), weighting)?;
    let geodesic_cost = graph.cost(values);
    certify_problem(&problem, &values.poses, geodesic_cost, REFINE_ITERATIONS)
}

/// The certificate at `values` exactly as given, without refining: a
/// candidate that is not a critical point of F is refused.
pub fn verify(
    graph: &FactorGraph,
    values: &Values,
    weighting: Weighting,
) -> Result<Certificate, CertifyError> {
    let problem = ChordalProblem::from_graph(graph, values.poses.len(), weighting)?;
    certify_problem(&problem, &values.poses, graph.cost(values), 0)
}

/// [`certify`] for a chordal problem and poses directly, refining for at
/// most `iterations` (`geodesic_cost` is only reported).
pub fn certify_problem(
    problem: &ChordalProblem,
    poses: &[Se2],
    geodesic_cost: f64,
    iterations: usize,
) -> Result<Certificate, CertifyError> {
    let initial_objective = problem.cost(poses);
    let n = problem.poses;
    let mut system = SparseSystem::new(n, problem.pairs())?;
    let refined = refine::refine_with(problem, poses, iterations, &mut system)?;
    let (lambda, translation_gradient) = multipliers(problem, &refined.poses);
    let trace: f64 = lambda.iter().map(|l| l.trace()).sum();
    certificate::assemble(problem, &lambda, &mut system);
    let max_m = (0..n)
        .flat_map(|p| [3 * p + 1, 3 * p + 2])
        .zip(lambda.iter().flat_map(|l| [l[(0, 0)], l[(1, 1)]]))
        .map(|(s, l)| system.diagonal(s) + l)
        .fold(0.0, f64::max)
        .max((0..n).map(|p| system.diagonal(3 * p)).fold(0.0, f64::max));
    let eta = ETA_RELATIVE * max_m;
    let outcome = certificate::test(&mut system, n, eta)?;
    let (certified, escape) = match outcome {
        Outcome::Certified => (true, None),
        Outcome::Refused {
            eigenvalue,
            direction,
        } => (false, Some((eigenvalue, direction))),
    };
    Ok(Certificate {
        weighting: problem.weighting,
        objective: refined.cost,
        multipliers_trace: trace,
        eta,
        lower_bound: trace + problem.constant - 2.0 * n as f64 * eta,
        certified,
        escape,
        refinement: RefinementSummary {
            iterations: refined.iterations,
            gradient: refined.gradient,
            translation_gradient,
            initial_objective,
        },
        poses: refined.poses,
        geodesic_cost,
    })
}
