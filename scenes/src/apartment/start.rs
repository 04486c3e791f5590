//! Where the optimizer starts: Thrun's `EIF_initialize`, read off the
//! graph itself.
//!
//! Poses chain the odometry factors from the prior's mean,
//! `x̂ₜ₊₁ = x̂ₜ · δₜ`; each landmark is placed by its first sighting through
//! the pose that made it, `m̂ = x̂ₜ · r(cos β, sin β)`.
//!
//! [`Start::Relocalized`] is w15.1's bad start, the one its stat tiles
//! solve from: the start a front end hands over when it *believed* its own
//! false loop closure `xᵢ⁻¹ xⱼ ≈ δ_false` (i < j). The odometry is chained as
//! reported until the robot reaches xⱼ; there it relocalizes,
//! `x̂ⱼ = x̂ᵢ · δ_false`, and chains on from the lie. The estimate is
//! self-consistent with the lie everywhere but at the odometry step into
//! xⱼ, where it tears, and at the true loop closure. With no false closure
//! in the scene it is dead reckoning.
//!
//! [`Start::BadOdometry`] chains the same measurements as if the wheels
//! over-reported every turn by a further fraction: a start that is bad
//! whatever the lie (the solver tests use it).

use nalgebra::Vector2;
use springs_solver::factors::RangeBearing;
use springs_solver::{FactorModel, LieGroup, Se2, Values};

use crate::scene::{FactorKind, Scene};

/// How to build the initial estimate.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Start {
    /// Chain the odometry as reported: the chapter's default.
    #[default]
    DeadReckoning,
    /// Chain it with every turn scaled by `1 + extra_turn_bias`.
    BadOdometry { extra_turn_bias: f64 },
    /// Chain it as reported, relocalizing through the scene's (first) false
    /// loop closure when the later of its two poses is reached.
    Relocalized,
}

/// Why an initial estimate could not be built from a scene.
#[derive(Clone, Debug, PartialEq)]
pub enum StartError {
    /// The scene has no pose prior to start the chain from.
    NoPrior,
    /// Odometry factor `factor` does not join pose t to pose t + 1.
    BrokenChain { factor: usize },
    /// A pose the odometry chain never reaches.
    UnreachedPose { pose: usize },
    /// A landmark no sighting ever reaches.
    UnseenLandmark { landmark: usize },
    /// The extra turn bias is not a finite number.
    BadBias { value: f64 },
}

impl std::fmt::Display for StartError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StartError::NoPrior => write!(f, "the scene has no prior on x0 to start from"),
            StartError::BrokenChain { factor } => write!(
                f,
                "odometry factor {factor} does not join consecutive poses, so it cannot be chained"
            ),
            StartError::UnreachedPose { pose } => {
                write!(f, "no odometry factor leads to x{pose}")
            }
            StartError::UnseenLandmark { landmark } => {
                write!(f, "landmark m{landmark} has no sighting to place it")
            }
            StartError::BadBias { value } => write!(f, "turn bias {value} is not a finite number"),
        }
    }
}

impl std::error::Error for StartError {}

/// The initial estimate for `scene` (whose `initial` only supplies the
/// number of poses and landmarks).
pub fn initial_estimate(scene: &Scene, start: Start) -> Result<Values, StartError> {
    let scale = match start {
        Start::DeadReckoning | Start::Relocalized => 1.0,
        Start::BadOdometry { extra_turn_bias } if extra_turn_bias.is_finite() => {
            1.0 + extra_turn_bias
        }
        Start::BadOdometry { extra_turn_bias } => {
            return Err(StartError::BadBias {
                value: extra_turn_bias,
            })
        }
    };
    let graph = scene.graph();
    let (num_poses, num_landmarks) = (scene.initial.poses.len(), scene.initial.landmarks.len());

    let origin = graph
        .factors()
        .iter()
        .find_map(|f| match &f.model {
            FactorModel::PosePrior(p) if p.pose() == 0 => Some(p.mean),
            _ => None,
        })
        .ok_or(StartError::NoPrior)?;
    let relocalize = match start {
        Start::Relocalized => false_closure(scene),
        _ => None,
    };
    let mut poses = vec![origin; num_poses];
    let mut placed = vec![false; num_poses];
    placed[0] = true;
    for k in scene.indices_of(FactorKind::Odometry) {
        let Some(FactorModel::Between(b)) = graph.factor(k).map(|f| &f.model) else {
            return Err(StartError::BrokenChain { factor: k });
        };
        let (i, j) = b.poses();
        if j != i + 1 || j >= num_poses || !placed[i] {
            return Err(StartError::BrokenChain { factor: k });
        }
        let d = b.delta;
        let step = Se2::new(d.x(), d.y(), scale * d.theta());
        poses[j] = poses[i].compose(&step);
        placed[j] = true;
        if let Some((earlier, later, delta)) = relocalize {
            if j == later && placed[earlier] {
                poses[j] = poses[earlier].compose(&delta);
            }
        }
    }
    if let Some(pose) = placed.iter().position(|p| !p) {
        return Err(StartError::UnreachedPose { pose });
    }

    let mut landmarks: Vec<Option<Vector2<f64>>> = vec![None; num_landmarks];
    for f in graph.factors() {
        if let FactorModel::RangeBearing(z) = &f.model {
            let (t, j) = z.ends();
            if j < num_landmarks && t < num_poses && landmarks[j].is_none() {
                landmarks[j] = Some(place(&poses[t], z));
            }
        }
    }
    let landmarks = landmarks
        .into_iter()
        .enumerate()
        .map(|(j, m)| m.ok_or(StartError::UnseenLandmark { landmark: j }))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Values {
        poses,
        landmarks,
        scalars: Vec::new(),
    })
}

/// The false closure as (earlier pose, later pose, δ from the earlier to
/// the later), when the scene has one.
fn false_closure(scene: &Scene) -> Option<(usize, usize, Se2)> {
    let k = *scene.indices_of(FactorKind::FalseLoopClosure).first()?;
    match scene.graph().factor(k).map(|f| &f.model) {
        Some(FactorModel::Between(b)) => {
            let (i, j) = b.poses();
            Some(if i < j {
                (i, j, b.delta)
            } else {
                (j, i, b.delta.inverse())
            })
        }
        _ => None,
    }
}

/// `x · r(cos β, sin β)`: where a sighting says the landmark is.
fn place(x: &Se2, z: &RangeBearing) -> Vector2<f64> {
    let (s, c) = (libm::sin(z.bearing), libm::cos(z.bearing));
    x.transform_point(&Vector2::new(z.range * c, z.range * s))
}
