//! A scene: a factor graph, the estimate to start from, the ground truth it
//! was simulated from, and a ledger saying what every factor *is*.
//!
//! The ledger ([`FactorInfo`], one entry per factor, same index) lets a
//! figure colour the odometry, circle the loop closure or name the false
//! one, without the solver knowing any of that.
//!
//! The metrics the chapter quotes, all in metres unless marked σ:
//!
//! ```text
//! trajectory RMSE  = √( (1/T) Σₜ ‖t̂ₜ − tₜ‖² )        positions only, no alignment:
//!                                                   the prior on x₀ fixes the frame
//! landmark RMSE    = √( (1/M) Σⱼ ‖m̂ⱼ − mⱼ‖² )
//! final drift      = ‖t̂_last − t_last‖              where the estimate puts the last
//!                                                   pose, against where it truly is
//! factor error eₖ  = ‖r̃ₖ‖                            whitened, in sigmas
//! ```
//!
//! Rusty's last pose is home, where he started, so for dead reckoning the
//! final drift is the chapter's "finished 1.66 m from where he started";
//! for the smoothed estimate it is how far from home the map leaves him.

use std::fmt;

use springs_solver::{Factor, FactorGraph, Key, Values};

/// What a factor stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FactorKind {
    /// Anchors a pose to the world frame.
    Prior,
    /// A control: consecutive poses, from wheel odometry.
    Odometry,
    /// A recognised return to a place seen before.
    LoopClosure,
    /// A range–bearing observation of a landmark.
    Sighting,
    /// A loop closure that is wrong: the outlier of "One bad spring".
    FalseLoopClosure,
    /// Anything else.
    Other,
}

impl FactorKind {
    /// A short lower-case name for legends.
    pub fn name(&self) -> &'static str {
        match self {
            FactorKind::Prior => "prior",
            FactorKind::Odometry => "odometry",
            FactorKind::LoopClosure => "loop closure",
            FactorKind::Sighting => "sighting",
            FactorKind::FalseLoopClosure => "false loop closure",
            FactorKind::Other => "factor",
        }
    }
}

/// One ledger entry: the factor's kind, its variables, and a label such as
/// `odometry x12–x13`.
#[derive(Clone, Debug, PartialEq)]
pub struct FactorInfo {
    pub kind: FactorKind,
    pub keys: Vec<Key>,
    pub label: String,
}

impl FactorInfo {
    /// Labels the factor `"{kind} {key}–{key}"`.
    pub fn new(kind: FactorKind, keys: &[Key]) -> Self {
        let names: Vec<String> = keys.iter().map(Key::to_string).collect();
        FactorInfo {
            kind,
            keys: keys.to_vec(),
            label: format!("{} {}", kind.name(), names.join("–")),
        }
    }

    /// The pose indices among the keys.
    pub fn poses(&self) -> impl Iterator<Item = usize> + '_ {
        self.keys.iter().filter_map(|k| match k {
            Key::Pose(i) => Some(*i),
            _ => None,
        })
    }

    /// The landmark index, if the factor touches one.
    pub fn landmark(&self) -> Option<usize> {
        self.keys.iter().find_map(|k| match k {
            Key::Landmark(j) => Some(*j),
            _ => None,
        })
    }
}

/// Why a metric could not be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneError {
    /// The scene has no ground truth to compare with.
    NoTruth,
    /// Two sets of values disagree on how many variables of a kind exist.
    Mismatch {
        what: &'static str,
        expected: usize,
        found: usize,
    },
    /// There is nothing to average over.
    Empty { what: &'static str },
    /// A factor index past the end of the graph.
    NoSuchFactor { index: usize, len: usize },
    /// The factor at `index` is not of the kind an operation needs.
    WrongKind {
        index: usize,
        expected: FactorKind,
        found: FactorKind,
    },
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::NoTruth => write!(f, "the scene has no ground truth"),
            SceneError::Mismatch {
                what,
                expected,
                found,
            } => write!(f, "expected {expected} {what}, found {found}"),
            SceneError::Empty { what } => write!(f, "there are no {what} to measure"),
            SceneError::NoSuchFactor { index, len } => {
                write!(f, "factor {index} does not exist (the graph has {len})")
            }
            SceneError::WrongKind {
                index,
                expected,
                found,
            } => write!(
                f,
                "factor {index} is a {}, not a {}",
                found.name(),
                expected.name()
            ),
        }
    }
}

impl std::error::Error for SceneError {}

/// A factor graph with its initial estimate, ground truth and ledger.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub name: String,
    /// Where the optimizer starts.
    pub initial: Values,
    /// What the world really was, when the scene is simulated.
    pub truth: Option<Values>,
    /// Chained odometry alone, when the scene has any.
    pub dead_reckoning: Option<Values>,
    graph: FactorGraph,
    factors: Vec<FactorInfo>,
}

impl Scene {
    pub fn new(name: impl Into<String>, initial: Values) -> Self {
        Scene {
            name: name.into(),
            initial,
            truth: None,
            dead_reckoning: None,
            graph: FactorGraph::new(),
            factors: Vec::new(),
        }
    }

    /// Adds a factor and its ledger entry (labelled from its keys); returns
    /// the factor's index, the same in the graph and the ledger.
    pub fn add(&mut self, factor: impl Into<Factor>, kind: FactorKind) -> usize {
        let factor = factor.into();
        self.factors.push(FactorInfo::new(kind, factor.keys()));
        self.graph.add(factor)
    }

    pub fn graph(&self) -> &FactorGraph {
        &self.graph
    }

    /// The ledger, parallel to `graph().factors()`.
    pub fn factors(&self) -> &[FactorInfo] {
        &self.factors
    }

    pub fn info(&self, k: usize) -> Option<&FactorInfo> {
        self.factors.get(k)
    }

    /// Mutable access to one factor's measurement or kernel. Its keys must
    /// not change (the ledger and any solver workspace rely on them).
    pub fn factor_mut(&mut self, k: usize) -> Option<&mut Factor> {
        self.graph.factor_mut(k)
    }

    /// Indices of the factors of one kind, in graph order.
    pub fn indices_of(&self, kind: FactorKind) -> Vec<usize> {
        self.factors
            .iter()
            .enumerate()
            .filter(|(_, info)| info.kind == kind)
            .map(|(k, _)| k)
            .collect()
    }

    /// How many factors of one kind the scene holds.
    pub fn count(&self, kind: FactorKind) -> usize {
        self.factors.iter().filter(|info| info.kind == kind).count()
    }

    /// Puts `kernel` on every factor of the listed kinds, L2 on the rest.
    pub fn set_kernel_on(&mut self, kinds: &[FactorKind], kernel: springs_solver::Kernel) {
        for (k, info) in self.factors.iter().enumerate() {
            let chosen = if kinds.contains(&info.kind) {
                kernel
            } else {
                springs_solver::Kernel::L2
            };
            if let Some(f) = self.graph.factor_mut(k) {
                f.kernel = chosen;
            }
        }
    }

    /// Puts one kernel on every factor.
    pub fn set_kernel(&mut self, kernel: springs_solver::Kernel) {
        self.graph.set_kernel(kernel);
    }

    /// Total tangent dimension of the unknowns (189 for the Apartment).
    pub fn num_unknowns(&self) -> usize {
        self.initial.keys().iter().map(|k| k.dim()).sum()
    }

    fn truth_or_err(&self) -> Result<&Values, SceneError> {
        self.truth.as_ref().ok_or(SceneError::NoTruth)
    }

    /// Position RMSE of the poses against the truth, in metres.
    pub fn trajectory_rmse(&self, values: &Values) -> Result<f64, SceneError> {
        trajectory_rmse(values, self.truth_or_err()?)
    }

    /// Position RMSE of the landmarks against the truth, in metres.
    pub fn landmark_rmse(&self, values: &Values) -> Result<f64, SceneError> {
        landmark_rmse(values, self.truth_or_err()?)
    }

    /// Distance from the estimated last pose to the true one, in metres.
    pub fn final_drift(&self, values: &Values) -> Result<f64, SceneError> {
        final_drift(values, self.truth_or_err()?)
    }

    /// `eₖ = ‖r̃ₖ‖` for every factor, in sigmas.
    pub fn factor_errors(&self, values: &Values) -> Vec<f64> {
        self.graph
            .factors()
            .iter()
            .map(|f| f.error(values))
            .collect()
    }

    /// The mean of `eₖ` over all factors, in sigmas.
    pub fn mean_error(&self, values: &Values) -> Result<f64, SceneError> {
        let errors = self.factor_errors(values);
        if errors.is_empty() {
            return Err(SceneError::Empty { what: "factors" });
        }
        Ok(errors.iter().sum::<f64>() / errors.len() as f64)
    }

    /// The factor with the largest `eₖ`, and that error in sigmas.
    pub fn worst_factor(&self, values: &Values) -> Result<(usize, f64), SceneError> {
        self.factor_errors(values)
            .into_iter()
            .enumerate()
            .fold(None, |best: Option<(usize, f64)>, (k, e)| match best {
                Some((_, b)) if b >= e => best,
                _ => Some((k, e)),
            })
            .ok_or(SceneError::Empty { what: "factors" })
    }

    /// The IRLS weight `w = ρ′(e)/e` of factor `k` at `values`.
    pub fn weight(&self, k: usize, values: &Values) -> Result<f64, SceneError> {
        let f = self.graph.factor(k).ok_or(SceneError::NoSuchFactor {
            index: k,
            len: self.graph.len(),
        })?;
        Ok(f.kernel.weight(f.error(values)))
    }
}

fn check_len(what: &'static str, expected: usize, found: usize) -> Result<(), SceneError> {
    if expected == found {
        Ok(())
    } else {
        Err(SceneError::Mismatch {
            what,
            expected,
            found,
        })
    }
}

/// Position RMSE over poses between two sets of values, in metres.
pub fn trajectory_rmse(values: &Values, truth: &Values) -> Result<f64, SceneError> {
    check_len("poses", truth.poses.len(), values.poses.len())?;
    if truth.poses.is_empty() {
        return Err(SceneError::Empty { what: "poses" });
    }
    let sum: f64 = values
        .poses
        .iter()
        .zip(&truth.poses)
        .map(|(a, b)| (a.translation() - b.translation()).norm_squared())
        .sum();
    Ok((sum / truth.poses.len() as f64).sqrt())
}

/// Position RMSE over landmarks between two sets of values, in metres.
pub fn landmark_rmse(values: &Values, truth: &Values) -> Result<f64, SceneError> {
    check_len("landmarks", truth.landmarks.len(), values.landmarks.len())?;
    if truth.landmarks.is_empty() {
        return Err(SceneError::Empty { what: "landmarks" });
    }
    let sum: f64 = values
        .landmarks
        .iter()
        .zip(&truth.landmarks)
        .map(|(a, b)| (a - b).norm_squared())
        .sum();
    Ok((sum / truth.landmarks.len() as f64).sqrt())
}

/// `‖t̂_last − t_last‖`: how far from its true place the estimate leaves the
/// last pose, in metres.
pub fn final_drift(values: &Values, truth: &Values) -> Result<f64, SceneError> {
    check_len("poses", truth.poses.len(), values.poses.len())?;
    match (values.poses.last(), truth.poses.last()) {
        (Some(a), Some(b)) => Ok((a.translation() - b.translation()).norm()),
        _ => Err(SceneError::Empty { what: "poses" }),
    }
}

/// How far each pose's position moved from `before` to `after`, in metres:
/// the chapter's "pose 0 does not move, room C moves 0.4 m, the last pose
/// 1.65 m".
pub fn pose_shifts(before: &Values, after: &Values) -> Result<Vec<f64>, SceneError> {
    check_len("poses", before.poses.len(), after.poses.len())?;
    Ok(before
        .poses
        .iter()
        .zip(&after.poses)
        .map(|(a, b)| (a.translation() - b.translation()).norm())
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use springs_solver::factors::{Between, PosePrior};
    use springs_solver::{Noise, Se2};

    fn two_poses() -> Scene {
        let mut values = Values::new();
        values.poses = vec![Se2::new(0.0, 0.0, 0.0), Se2::new(1.0, 0.0, 0.0)];
        let mut s = Scene::new("two", values.clone());
        let n = Noise::isotropic(0.1).unwrap();
        s.add(PosePrior::new(0, [0.0; 3], n).unwrap(), FactorKind::Prior);
        s.add(
            Between::new(0, 1, [1.2, 0.0, 0.0], n).unwrap(),
            FactorKind::Odometry,
        );
        values.poses[1] = Se2::new(1.0, 0.3, 0.0);
        s.truth = Some(values);
        s
    }

    #[test]
    fn ledger_is_parallel_and_labelled() {
        let s = two_poses();
        assert_eq!(s.factors().len(), s.graph().len());
        assert_eq!(s.factors()[1].label, "odometry x0–x1");
        assert_eq!(s.factors()[0].label, "prior x0");
        assert_eq!(s.indices_of(FactorKind::Odometry), vec![1]);
        assert_eq!(s.factors()[1].poses().collect::<Vec<_>>(), vec![0, 1]);
        assert_eq!(s.num_unknowns(), 6);
    }

    #[test]
    fn metrics_by_hand() {
        let s = two_poses();
        let rmse = s.trajectory_rmse(&s.initial).unwrap();
        assert!((rmse - (0.09f64 / 2.0).sqrt()).abs() < 1e-15);
        assert!((s.final_drift(&s.initial).unwrap() - 0.3).abs() < 1e-15);
        let e = s.factor_errors(&s.initial);
        assert!(e[0].abs() < 1e-15 && (e[1] - 2.0).abs() < 1e-12);
        assert_eq!(s.worst_factor(&s.initial).unwrap().0, 1);
        assert!((s.mean_error(&s.initial).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(
            s.landmark_rmse(&s.initial),
            Err(SceneError::Empty { what: "landmarks" })
        );
        let shifts = pose_shifts(&s.initial, s.truth.as_ref().unwrap()).unwrap();
        assert!(shifts[0] == 0.0 && (shifts[1] - 0.3).abs() < 1e-15);
    }

    #[test]
    fn mismatches_are_errors() {
        let s = two_poses();
        let mut short = s.initial.clone();
        short.poses.pop();
        assert_eq!(
            s.trajectory_rmse(&short),
            Err(SceneError::Mismatch {
                what: "poses",
                expected: 2,
                found: 1
            })
        );
        let mut bare = s.clone();
        bare.truth = None;
        assert_eq!(bare.final_drift(&s.initial), Err(SceneError::NoTruth));
        assert!(matches!(
            s.weight(9, &s.initial),
            Err(SceneError::NoSuchFactor { .. })
        ));
        assert!(!SceneError::NoTruth.to_string().is_empty());
    }
}
