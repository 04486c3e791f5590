//! One bad spring: a false loop closure, injected into a simulated scene.
//!
//! Place recognition that confuses two places reports that pose j, seen
//! from pose i, is somewhere it is not — in the Apartment, a spot in room
//! C's north-east (x31) mistaken for one by home (x2), half the route of
//! evidence apart. The lie is built from the truth: the true relative pose
//! `xᵢ⁻¹ xⱼ`, with its translation pushed `error` metres towards
//! `direction` φ in pose i's frame,
//!
//! ```text
//! xᵢ⁻¹ xⱼ = (tᵢⱼ, θᵢⱼ)   ⇒   δ_false = (tᵢⱼ + error·(cos φ, sin φ), θᵢⱼ)      in i's frame
//! ```
//!
//! and added as a between factor with the loop-closure σ. Its residual at
//! the truth is `error / σ` sigmas — 1.6 m / 0.05 m = 32σ for the chapter's
//! lie. Changing the lie later ([`set_false_closure_error`]) edits only the
//! measurement, never the keys, so a solver's symbolic factorization (its
//! [`Workspace`](springs_solver::optimizer::Workspace)) stays valid.
//!
//! ## Which factors get the kernel, and where the bad start is
//!
//! w15.1 puts the kernel on **every factor** ([`KernelScope::All`], the
//! default; the chapter's robustness table, as its factrs listing, guards
//! only the loop closures), and its bad start is the front end
//! that believed the lie ([`Start::Relocalized`](crate::apartment::Start)).
//! That is the setup in which the chapter's claims can be seen; measured
//! on the Apartment (seed 42, RMSE in m, `scenes/examples/robustness.rs`):
//!
//! * With the kernel on the loop closures only (the factrs listing's
//!   choice) or on the closures and the sightings, odometry under L2,
//!   Geman–McClure(1) lands on the map it finds from dead reckoning from
//!   every start tried — turns over-reported by a further 25 or 75 %, the
//!   relocalized start — at every lie from 0.5 to 5 m. A self-consistent
//!   wrong map has to *tear* somewhere (a 1.6 m lie cannot be spread over
//!   the chain without straining every step), and 54 L2 odometry springs
//!   pull any tear shut: a redescending factor's pull is capped (GM(1)'s
//!   never exceeds 0.33, an L2 spring's at 1σ), an L2 spring's grows with
//!   the stretch. Wheels slip too, so the odometry is guarded.
//! * With the kernel on every factor, from the relocalized start, Huber
//!   (convex) lands where it lands from dead reckoning; Geman–McClure
//!   keeps the tear open and the lie in, and fails from about 1.4 m of lie;
//!   graduated non-convexity, whose first stage is least squares, does not
//!   care where it starts.
//! * The bill: GM(1) on every factor also discounts honest 1–3σ residuals,
//!   so its clean map (0.207) is not the L2 one (0.202). "Clean" for a back
//!   end is that back end on the graph without the false closure.
//!
//! Which two poses and which way the lie points are calibrated
//! (`examples/calibrate_search`, `closure`: every pair at every direction,
//! scored on the chapter's robustness table, then w15.1's claims): x2 to
//! x31, 340° — ahead along x2's heading and a little to its right.
//!
//! ```
//! use springs_scenes::apartment::apartment;
//! use springs_scenes::outliers::{
//!     inject_false_closure, set_false_closure_error, FalseClosure, DEFAULT_DIRECTION,
//! };
//! let mut scene = apartment(42);
//! let k = inject_false_closure(&mut scene, &FalseClosure::default()).unwrap();
//! let truth = scene.truth.clone().unwrap();
//! assert!((scene.graph().factors()[k].error(&truth) - 32.0).abs() < 1e-6);
//! set_false_closure_error(&mut scene, 0.5, DEFAULT_DIRECTION).unwrap();
//! assert!((scene.graph().factors()[k].error(&truth) - 10.0).abs() < 1e-6);
//! ```

use std::fmt;

use springs_solver::factors::{Between, FactorError};
use springs_solver::geometry::LieGroup;
use springs_solver::{FactorModel, Kernel, Noise, Se2};

use crate::scene::{FactorKind, Scene, SceneError};

/// The chapter's lie, in metres.
pub const DEFAULT_LIE: f64 = 1.6;

/// Which way the Apartment's lie pushes, radians in the first pose's frame:
/// 340°, ahead of x2 and a little to its right (calibrated with the poses,
/// see [`FalseClosure::default`]).
pub const DEFAULT_DIRECTION: f64 = 340.0 * std::f64::consts::PI / 180.0;

/// Which poses the false closure joins, how big its lie is, and the σ it
/// claims.
#[derive(Clone, Debug, PartialEq)]
pub struct FalseClosure {
    pub from: usize,
    pub to: usize,
    /// Metres the reported position of `to` is displaced.
    pub error: f64,
    /// Which way it is displaced, radians in `from`'s frame (0: ahead
    /// along `from`'s heading, π: back along it).
    pub direction: f64,
    pub sigma: f64,
    pub kernel: Kernel,
}

impl Default for FalseClosure {
    /// The Apartment's: x2, by home, confused with x31 in room C, 1.6 m
    /// out towards [`DEFAULT_DIRECTION`], σ 0.05 like the true loop
    /// closure. (Which two poses and which way are calibrated:
    /// `examples/calibrate_search` (`closure`) scores every pair at every
    /// direction on the chapter's robustness table.)
    fn default() -> Self {
        FalseClosure {
            from: 2,
            to: 31,
            error: DEFAULT_LIE,
            direction: DEFAULT_DIRECTION,
            sigma: 0.05,
            kernel: Kernel::L2,
        }
    }
}

/// Why a false closure could not be injected or changed.
#[derive(Clone, Debug, PartialEq)]
pub enum OutlierError {
    /// The scene has no truth to build the lie from.
    Scene(SceneError),
    /// A pose index past the end of the trajectory.
    NoSuchPose { pose: usize, poses: usize },
    /// `from == to`.
    SamePose { pose: usize },
    /// The lie or σ is not a finite number (σ must also be > 0).
    BadNumber { what: &'static str, value: f64 },
    /// The scene has no false closure to change.
    NoFalseClosure,
    /// The solver refused the factor.
    Factor(FactorError),
}

impl fmt::Display for OutlierError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OutlierError::Scene(e) => write!(f, "{e}"),
            OutlierError::NoSuchPose { pose, poses } => {
                write!(f, "pose x{pose} does not exist (the scene has {poses})")
            }
            OutlierError::SamePose { pose } => {
                write!(
                    f,
                    "a false loop closure must join two poses, not x{pose} to itself"
                )
            }
            OutlierError::BadNumber { what, value } => {
                write!(
                    f,
                    "the false closure's {what} is {value}, which is not usable"
                )
            }
            OutlierError::NoFalseClosure => write!(f, "the scene has no false loop closure"),
            OutlierError::Factor(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for OutlierError {}

/// The lie: the true `xᵢ⁻¹ xⱼ` with its translation moved `error` metres
/// towards `direction` in i's frame.
fn lie(
    scene: &Scene,
    (from, to): (usize, usize),
    error: f64,
    direction: f64,
) -> Result<[f64; 3], OutlierError> {
    for (what, value) in [("error", error), ("direction", direction)] {
        if !value.is_finite() {
            return Err(OutlierError::BadNumber { what, value });
        }
    }
    let truth = scene
        .truth
        .as_ref()
        .ok_or(OutlierError::Scene(SceneError::NoTruth))?;
    let poses = truth.poses.len();
    for pose in [from, to] {
        if pose >= poses {
            return Err(OutlierError::NoSuchPose { pose, poses });
        }
    }
    if from == to {
        return Err(OutlierError::SamePose { pose: from });
    }
    let d: Se2 = truth.poses[from].inverse().compose(&truth.poses[to]);
    let (sin, cos) = direction.sin_cos();
    Ok([d.x() + error * cos, d.y() + error * sin, d.theta()])
}

/// Adds the false closure to `scene` and returns its factor index.
pub fn inject_false_closure(scene: &mut Scene, spec: &FalseClosure) -> Result<usize, OutlierError> {
    let delta = lie(scene, (spec.from, spec.to), spec.error, spec.direction)?;
    let noise = Noise::isotropic(spec.sigma).map_err(|_| OutlierError::BadNumber {
        what: "sigma",
        value: spec.sigma,
    })?;
    let factor = Between::new(spec.from, spec.to, delta, noise).map_err(OutlierError::Factor)?;
    Ok(scene.add(
        springs_solver::Factor::from(factor).with_kernel(spec.kernel),
        FactorKind::FalseLoopClosure,
    ))
}

/// The index of the scene's (first) false closure.
pub fn false_closure(scene: &Scene) -> Option<usize> {
    scene
        .indices_of(FactorKind::FalseLoopClosure)
        .first()
        .copied()
}

/// Changes the false closure's lie to `metres` towards `direction` (as
/// [`FalseClosure`]'s) without touching its keys.
pub fn set_false_closure_error(
    scene: &mut Scene,
    metres: f64,
    direction: f64,
) -> Result<(), OutlierError> {
    let k = false_closure(scene).ok_or(OutlierError::NoFalseClosure)?;
    let (from, to) = match scene.graph().factor(k).map(|f| &f.model) {
        Some(FactorModel::Between(b)) => b.poses(),
        _ => return Err(OutlierError::NoFalseClosure),
    };
    let [x, y, t] = lie(scene, (from, to), metres, direction)?;
    if let Some(FactorModel::Between(b)) = scene.factor_mut(k).map(|f| &mut f.model) {
        b.delta = Se2::new(x, y, t);
    }
    Ok(())
}

/// Which factors a robust kernel goes on (see the module doc for why the
/// default is every factor).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum KernelScope {
    /// The loop closures, true and false: the factrs listing's choice, and
    /// the one the chapter's robustness table is computed with
    /// ([`crate::chapter`]).
    LoopClosures,
    /// Every factor: w15.1's choice.
    #[default]
    All,
}

/// `scene` with a false closure and `kernel` on the factors `scope` names;
/// returns the scene and the false factor's index.
pub fn with_false_closure(
    scene: &Scene,
    spec: &FalseClosure,
    kernel: Kernel,
    scope: KernelScope,
) -> Result<(Scene, usize), OutlierError> {
    let mut bad = scene.clone();
    let k = inject_false_closure(&mut bad, spec)?;
    match scope {
        KernelScope::LoopClosures => bad.set_kernel_on(
            &[FactorKind::LoopClosure, FactorKind::FalseLoopClosure],
            kernel,
        ),
        KernelScope::All => bad.set_kernel(kernel),
    }
    Ok((bad, k))
}
