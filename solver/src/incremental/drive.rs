//! A graph driven through the smoother one pose at a time, as a robot
//! produces it: step k brings pose k and every factor whose newest pose is
//! k. Pose k starts at the current estimate of pose k−1 composed with the
//! odometry edge k−1 → k (the file's value when there is none); a landmark
//! (or any other variable) enters with the first factor that touches it, at
//! its value in the file.
//!
//! [`Schedule`] is the cut, shared by everything that drives a file (the
//! CLI, the bench against GTSAM, the figure); [`Drive`] runs it.
//!
//! ```
//! use springs_solver::factors::{Between, PosePrior};
//! use springs_solver::incremental::{Drive, IncrementalParams};
//! use springs_solver::{Factor, Noise, Se2, Values};
//!
//! let n = Noise::isotropic(0.1).unwrap();
//! let factors: Vec<Factor> = vec![
//!     PosePrior::new(0, [0.0; 3], n).unwrap().into(),
//!     Between::new(0, 1, [1.0, 0.0, 0.0], n).unwrap().into(),
//!     Between::new(1, 2, [1.0, 0.0, 0.0], n).unwrap().into(),
//!     Between::new(0, 2, [2.0, 0.0, 0.0], n).unwrap().into(),
//! ];
//! let mut initial = Values::new();
//! initial.poses = vec![Se2::new(0.0, 0.0, 0.0); 3];
//! let mut drive = Drive::new(factors, initial, IncrementalParams::default()).unwrap();
//! assert_eq!(drive.schedule().steps()[2].factors, vec![2, 3]);
//! while let Some(step) = drive.step().unwrap() {
//!     assert!(step.covariance[(0, 0)] > 0.0);
//! }
//! assert!(drive.cost() < 1e-12); // every measurement agrees
//! ```

use nalgebra::DMatrix;

use super::{IncrementalError, IncrementalParams, IncrementalSmoother, UpdateReport, Value};
use crate::factors::{Factor, FactorModel};
use crate::geometry::{LieGroup, Se2};
use crate::variables::{Key, Values};

/// One step of a drive.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The pose this step brings.
    pub pose: usize,
    /// Indices of the factors entering now, in file order.
    pub factors: Vec<usize>,
    /// The motion from pose k−1 to pose k measured by an odometry edge
    /// among them (`Between(k−1, k)`, or `Between(k, k−1)` inverted).
    pub odometry: Option<Se2>,
}

/// A graph cut into steps, one per pose.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Schedule {
    steps: Vec<Step>,
}

impl Schedule {
    /// Cuts `factors` over `poses` poses: a factor enters with its newest
    /// pose; one on no pose (a landmark prior) with the latest first sighting
    /// of its variables, or at step 0. A factor naming a pose past `poses`
    /// enters at the last step.
    pub fn new(factors: &[Factor], poses: usize) -> Schedule {
        let steps_n = poses.max(1);
        let newest_pose = |f: &Factor| {
            f.keys()
                .iter()
                .filter_map(|k| match k {
                    Key::Pose(i) => Some(*i),
                    _ => None,
                })
                .max()
        };
        let mut first_sighting: std::collections::HashMap<Key, usize> = Default::default();
        for f in factors {
            if let Some(k) = newest_pose(f) {
                for &key in f.keys() {
                    let at = first_sighting.entry(key).or_insert(k);
                    *at = (*at).min(k);
                }
            }
        }
        let mut steps: Vec<Step> = (0..steps_n)
            .map(|pose| Step {
                pose,
                factors: Vec::new(),
                odometry: None,
            })
            .collect();
        for (i, f) in factors.iter().enumerate() {
            let k = newest_pose(f).unwrap_or_else(|| {
                f.keys()
                    .iter()
                    .filter_map(|k| first_sighting.get(k).copied())
                    .max()
                    .unwrap_or(0)
            });
            let step = &mut steps[k.min(steps_n - 1)];
            step.factors.push(i);
            if step.odometry.is_none() && k > 0 {
                step.odometry = match &f.model {
                    FactorModel::Between(b) if b.poses() == (k - 1, k) => Some(b.delta),
                    FactorModel::Between(b) if b.poses() == (k, k - 1) => Some(b.delta.inverse()),
                    _ => None,
                };
            }
        }
        if poses == 0 && steps[0].factors.is_empty() {
            steps.clear();
        }
        Schedule { steps }
    }

    pub fn steps(&self) -> &[Step] {
        &self.steps
    }

    pub fn len(&self) -> usize {
        self.steps.len()
    }

    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }
}

/// What one step of a drive did.
#[derive(Clone, Debug, PartialEq)]
pub struct DriveStep {
    /// The step's index (its pose).
    pub step: usize,
    /// The update's report.
    pub update: UpdateReport,
    /// The newest pose's estimate after the update.
    pub pose: Se2,
    /// Its marginal covariance (3 × 3, in its own frame).
    pub covariance: DMatrix<f64>,
}

/// A smoother driving a graph through its [`Schedule`].
#[derive(Clone, Debug)]
pub struct Drive {
    factors: Vec<Factor>,
    initial: Values,
    schedule: Schedule,
    isam: IncrementalSmoother,
    next: usize,
}

impl Drive {
    /// A drive of `factors` from the file's values `initial` (one step per
    /// pose of `initial`); nothing is added yet.
    pub fn new(
        factors: Vec<Factor>,
        initial: Values,
        params: IncrementalParams,
    ) -> Result<Drive, IncrementalError> {
        let schedule = Schedule::new(&factors, initial.poses.len());
        Ok(Drive {
            factors,
            initial,
            schedule,
            isam: IncrementalSmoother::new(params)?,
            next: 0,
        })
    }

    pub fn schedule(&self) -> &Schedule {
        &self.schedule
    }

    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// The file's values the drive starts new variables from.
    pub fn initial(&self) -> &Values {
        &self.initial
    }

    pub fn smoother(&self) -> &IncrementalSmoother {
        &self.isam
    }

    pub fn smoother_mut(&mut self) -> &mut IncrementalSmoother {
        &mut self.isam
    }

    /// Steps taken so far.
    pub fn steps_done(&self) -> usize {
        self.next
    }

    pub fn is_done(&self) -> bool {
        self.next >= self.schedule.len()
    }

    /// The new variables of step `k` and their starting values, against the
    /// smoother's current estimate: every variable its factors touch that
    /// the smoother does not hold yet.
    pub fn new_values(&self, k: usize) -> Result<Vec<(Key, Value)>, IncrementalError> {
        let step = &self.schedule.steps[k];
        let mut values: Vec<(Key, Value)> = Vec::new();
        for &f in &step.factors {
            for &key in self.factors[f].keys() {
                if self.isam.contains(key) || values.iter().any(|(v, _)| *v == key) {
                    continue;
                }
                let value = self.start_value(key, step)?;
                values.push((key, value));
            }
        }
        Ok(values)
    }

    fn start_value(&self, key: Key, step: &Step) -> Result<Value, IncrementalError> {
        let missing = IncrementalError::UnknownKey { key };
        Ok(match key {
            Key::Pose(i) => {
                let composed = match (step.odometry, i == step.pose && i > 0) {
                    (Some(delta), true) => match self.isam.estimate_of(Key::Pose(i - 1)) {
                        Ok(Value::Pose(prev)) => Some(prev.compose(&delta)),
                        _ => None,
                    },
                    _ => None,
                };
                match composed {
                    Some(x) => Value::Pose(x),
                    None => Value::Pose(*self.initial.poses.get(i).ok_or(missing)?),
                }
            }
            Key::Landmark(i) => Value::Landmark(*self.initial.landmarks.get(i).ok_or(missing)?),
            Key::Scalar(i) => Value::Scalar(*self.initial.scalars.get(i).ok_or(missing)?),
        })
    }

    /// Takes the next step: its factors and new variables in one update,
    /// then the newest pose's estimate and marginal covariance. `None` once
    /// every step is taken. A step that brings no factor only advances.
    pub fn step(&mut self) -> Result<Option<DriveStep>, IncrementalError> {
        let Some(step) = self.schedule.steps.get(self.next) else {
            return Ok(None);
        };
        let k = self.next;
        let pose = step.pose;
        let new: Vec<Factor> = step
            .factors
            .iter()
            .map(|&f| self.factors[f].clone())
            .collect();
        let values = self.new_values(k)?;
        let update = self.isam.update(&new, &values)?;
        self.next += 1;
        let key = Key::Pose(pose);
        let (pose, covariance) = match self.isam.estimate_of(key) {
            Ok(Value::Pose(x)) => (x, self.isam.marginal_covariance(key)?),
            // A pose no factor has reached yet.
            _ => (self.initial.poses[pose], DMatrix::zeros(3, 3)),
        };
        Ok(Some(DriveStep {
            step: k,
            update,
            pose,
            covariance,
        }))
    }

    /// J = Σ ρ(e) over the factors entered so far, at the current estimate.
    pub fn cost(&self) -> f64 {
        self.cost_at(&self.isam.estimate())
    }

    /// J at the [best estimate](IncrementalSmoother::best_estimate): δ
    /// back-substituted through every clique.
    pub fn best_cost(&self) -> f64 {
        self.cost_at(&self.isam.best_estimate())
    }

    /// J = Σ ρ(e) over the factors entered so far, at `values`.
    pub fn cost_at(&self, values: &Values) -> f64 {
        self.isam.factors().iter().map(|f| f.cost(values)).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::factors::{Between, PosePrior};
    use crate::Noise;

    #[test]
    fn factors_enter_with_their_newest_pose_and_odometry_is_found() {
        let n = Noise::isotropic(0.1).unwrap();
        let f: Vec<Factor> = vec![
            PosePrior::new(0, [0.0; 3], n).unwrap().into(),
            Between::new(0, 1, [1.0, 0.0, 0.0], n).unwrap().into(),
            Between::new(3, 1, [1.0, 0.0, 0.0], n).unwrap().into(),
            Between::new(2, 1, [0.0, 2.0, 0.0], n).unwrap().into(),
        ];
        let s = Schedule::new(&f, 4);
        let entered: Vec<Vec<usize>> = s.steps().iter().map(|s| s.factors.clone()).collect();
        assert_eq!(entered, vec![vec![0], vec![1], vec![3], vec![2]]);
        assert!(s.steps()[1].odometry.is_some());
        // Between(2, 1) read backwards: 1 → 2 is the inverse of (0, 2, 0).
        let back = s.steps()[2].odometry.unwrap();
        assert!((back.y() + 2.0).abs() < 1e-12);
        assert!(s.steps()[3].odometry.is_none());
    }

    #[test]
    fn a_new_pose_starts_from_the_estimate_composed_with_odometry() {
        let n = Noise::isotropic(0.1).unwrap();
        let f: Vec<Factor> = vec![
            PosePrior::new(0, [1.0, 2.0, 0.5], n).unwrap().into(),
            Between::new(0, 1, [1.0, 0.0, 0.0], n).unwrap().into(),
        ];
        let mut initial = Values::new();
        initial.poses = vec![Se2::new(0.0, 0.0, 0.0), Se2::new(9.0, 9.0, 0.0)];
        let mut d = Drive::new(f, initial, IncrementalParams::exact()).unwrap();
        d.step().unwrap();
        let Value::Pose(x1) = d.new_values(1).unwrap()[0].1 else {
            panic!("a pose");
        };
        // x0's estimate is the prior's mean; one metre ahead along θ = 0.5.
        assert!((x1.x() - (1.0 + 0.5f64.cos())).abs() < 1e-9);
        assert!((x1.y() - (2.0 + 0.5f64.sin())).abs() < 1e-9);
        d.step().unwrap();
        assert!(d.is_done() && d.step().unwrap().is_none());
    }
}
