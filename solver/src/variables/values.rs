//! `Values`: the current estimate of every unknown, and `⊞` over all of them.

use nalgebra::{Vector2, Vector3};

use super::{BlockIndex, Key};
use crate::geometry::{LieGroup, Se2};

/// Every unknown in the problem. Variable ids are dense: poses first, then
/// landmarks, then scalars (`x₀…, m₀…, y₀…`).
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        from = "crate::serialize::ValuesData",
        into = "crate::serialize::ValuesData"
    )
)]
pub struct Values {
    pub poses: Vec<Se2>,
    pub landmarks: Vec<Vector2<f64>>,
    pub scalars: Vec<f64>,
}

impl Values {
    pub fn new() -> Self {
        Self::default()
    }

    /// The 1-D worked example's unknowns.
    pub fn from_scalars(scalars: Vec<f64>) -> Self {
        Values {
            scalars,
            ..Self::default()
        }
    }

    pub fn num_variables(&self) -> usize {
        self.poses.len() + self.landmarks.len() + self.scalars.len()
    }

    pub fn contains(&self, key: Key) -> bool {
        match key {
            Key::Pose(i) => i < self.poses.len(),
            Key::Landmark(i) => i < self.landmarks.len(),
            Key::Scalar(i) => i < self.scalars.len(),
        }
    }

    /// Dense variable id of a key, if the variable exists.
    pub fn id(&self, key: Key) -> Option<usize> {
        if !self.contains(key) {
            return None;
        }
        let (p, l) = (self.poses.len(), self.landmarks.len());
        Some(match key {
            Key::Pose(i) => i,
            Key::Landmark(i) => p + i,
            Key::Scalar(i) => p + l + i,
        })
    }

    /// The key of a dense variable id. Panics on an id past the end (a
    /// caller's bug: ids come from this `Values`).
    pub fn key(&self, id: usize) -> Key {
        let (p, l) = (self.poses.len(), self.landmarks.len());
        assert!(id < self.num_variables(), "variable id {id} out of range");
        if id < p {
            Key::Pose(id)
        } else if id < p + l {
            Key::Landmark(id - p)
        } else {
            Key::Scalar(id - p - l)
        }
    }

    /// All keys in id order.
    pub fn keys(&self) -> Vec<Key> {
        (0..self.num_variables()).map(|id| self.key(id)).collect()
    }

    /// True when every coordinate is a finite number.
    pub fn all_finite(&self) -> bool {
        self.poses
            .iter()
            .all(|x| x.x().is_finite() && x.y().is_finite() && x.theta().is_finite())
            && self
                .landmarks
                .iter()
                .all(|m| m.x.is_finite() && m.y.is_finite())
            && self.scalars.iter().all(|s| s.is_finite())
    }

    /// `y ⊞ Δ` into `out` (which is overwritten), `Δ` laid out by `index`.
    /// Poses retract through SE(2); landmarks and scalars add.
    pub fn retract_into(&self, delta: &[f64], index: &BlockIndex, out: &mut Values) {
        // Field by field: `Vec::clone_from` reuses `out`'s buffers, where the
        // derived `Values::clone_from` would allocate new ones every trial.
        out.poses.clone_from(&self.poses);
        out.landmarks.clone_from(&self.landmarks);
        out.scalars.clone_from(&self.scalars);
        let p = self.poses.len();
        let l = self.landmarks.len();
        for (i, x) in out.poses.iter_mut().enumerate() {
            let o = index.offset(i);
            *x = x.retract(&Vector3::new(delta[o], delta[o + 1], delta[o + 2]));
        }
        for (j, m) in out.landmarks.iter_mut().enumerate() {
            let o = index.offset(p + j);
            *m += Vector2::new(delta[o], delta[o + 1]);
        }
        for (s, y) in out.scalars.iter_mut().enumerate() {
            *y += delta[index.offset(p + l + s)];
        }
    }

    /// `y ⊞ Δ` as a new `Values`.
    pub fn retract(&self, delta: &[f64], index: &BlockIndex) -> Values {
        let mut out = Values::default();
        self.retract_into(delta, index, &mut out);
        out
    }
}
