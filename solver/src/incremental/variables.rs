//! The smoother's variables: a slot per variable in the order they arrived,
//! its linearization point θ, and its current step δ (the estimate is
//! θ ⊞ δ).

use std::collections::HashMap;

use nalgebra::{Vector2, Vector3};

use crate::geometry::{LieGroup, Se2};
use crate::variables::{Key, Values};

/// A new variable's initial value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Pose(Se2),
    Landmark(Vector2<f64>),
    Scalar(f64),
}

impl Value {
    pub(crate) fn fits(&self, key: Key) -> bool {
        matches!(
            (self, key),
            (Value::Pose(_), Key::Pose(_))
                | (Value::Landmark(_), Key::Landmark(_))
                | (Value::Scalar(_), Key::Scalar(_))
        )
    }

    pub(crate) fn is_finite(&self) -> bool {
        match self {
            Value::Pose(x) => x.x().is_finite() && x.y().is_finite() && x.theta().is_finite(),
            Value::Landmark(m) => m.x.is_finite() && m.y.is_finite(),
            Value::Scalar(s) => s.is_finite(),
        }
    }
}

#[derive(Clone, Debug, Default)]
pub(crate) struct Slots {
    pub keys: Vec<Key>,
    pub offsets: Vec<usize>,
    slot_of: HashMap<Key, usize>,
    /// θ, laid out by key index (`poses[i]` is `Key::Pose(i)`), so factors
    /// linearize against it directly. Indices no slot holds are padding.
    pub theta: Values,
    /// δ, by slot offset.
    pub delta: Vec<f64>,
    /// δ as the cliques below last saw it, by slot offset: back-substitution
    /// measures a variable's change against this, not against its previous
    /// δ, so changes below the wildfire threshold cannot pile up unseen.
    pub sent: Vec<f64>,
}

impl Slots {
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    pub fn slot(&self, key: Key) -> Option<usize> {
        self.slot_of.get(&key).copied()
    }

    pub fn dim(&self, slot: usize) -> usize {
        self.keys[slot].dim()
    }

    pub fn total_dim(&self) -> usize {
        self.delta.len()
    }

    pub fn delta(&self, slot: usize) -> &[f64] {
        let o = self.offsets[slot];
        &self.delta[o..o + self.dim(slot)]
    }

    /// Adds a variable at θ = `value`, δ = 0.
    pub fn push(&mut self, key: Key, value: Value) -> usize {
        let slot = self.keys.len();
        self.keys.push(key);
        self.offsets.push(self.delta.len());
        self.delta.extend(std::iter::repeat_n(0.0, key.dim()));
        self.sent.extend(std::iter::repeat_n(0.0, key.dim()));
        self.slot_of.insert(key, slot);
        let i = key.index();
        match value {
            Value::Pose(x) => set_padded(&mut self.theta.poses, i, x, Se2::new(0.0, 0.0, 0.0)),
            Value::Landmark(m) => set_padded(&mut self.theta.landmarks, i, m, Vector2::zeros()),
            Value::Scalar(s) => set_padded(&mut self.theta.scalars, i, s, 0.0),
        }
        slot
    }

    /// `θ ⊞ δ` of one variable.
    pub fn estimate(&self, slot: usize) -> Value {
        self.estimate_with(slot, &self.delta)
    }

    /// `θ ⊞ δ` of one variable with δ taken from `delta` (laid out like
    /// [`Slots::delta`]).
    pub fn estimate_with(&self, slot: usize, delta: &[f64]) -> Value {
        let o = self.offsets[slot];
        let d = &delta[o..o + self.dim(slot)];
        match self.keys[slot] {
            Key::Pose(i) => {
                Value::Pose(self.theta.poses[i].retract(&Vector3::new(d[0], d[1], d[2])))
            }
            Key::Landmark(i) => Value::Landmark(self.theta.landmarks[i] + Vector2::new(d[0], d[1])),
            Key::Scalar(i) => Value::Scalar(self.theta.scalars[i] + d[0]),
        }
    }

    /// Moves θ to θ ⊞ δ and sets δ = 0 (relinearization of one variable).
    pub fn relinearize(&mut self, slot: usize) {
        let i = self.keys[slot].index();
        match self.estimate(slot) {
            Value::Pose(x) => self.theta.poses[i] = x,
            Value::Landmark(m) => self.theta.landmarks[i] = m,
            Value::Scalar(s) => self.theta.scalars[i] = s,
        }
        let o = self.offsets[slot];
        let d = self.dim(slot);
        self.delta[o..o + d].fill(0.0);
        // Every clique that saw the old δ is eliminated again.
        self.sent[o..o + d].fill(0.0);
    }
}

fn set_padded<T: Copy>(v: &mut Vec<T>, i: usize, x: T, pad: T) {
    if v.len() <= i {
        v.resize(i + 1, pad);
    }
    v[i] = x;
}
