//! SE(2) and SO(2) as the angles a reader writes.

use serde::{Deserialize, Serialize};

use crate::geometry::{Se2, So2};
use crate::kernels::{KernelError, Scale};

#[derive(Serialize, Deserialize)]
pub struct PoseData {
    x: f64,
    y: f64,
    theta: f64,
}

impl From<Se2> for PoseData {
    fn from(p: Se2) -> Self {
        PoseData {
            x: p.x(),
            y: p.y(),
            theta: p.theta(),
        }
    }
}

impl From<PoseData> for Se2 {
    fn from(p: PoseData) -> Self {
        Se2::new(p.x, p.y, p.theta)
    }
}

#[derive(Serialize, Deserialize)]
pub struct AngleData {
    theta: f64,
}

impl From<So2> for AngleData {
    fn from(r: So2) -> Self {
        AngleData { theta: r.angle() }
    }
}

impl From<AngleData> for So2 {
    fn from(a: AngleData) -> Self {
        So2::from_angle(a.theta)
    }
}

// A kernel's parameter crosses as its number, checked on the way in.
impl TryFrom<f64> for Scale {
    type Error = KernelError;
    fn try_from(value: f64) -> Result<Self, KernelError> {
        Scale::new(value)
    }
}

impl From<Scale> for f64 {
    fn from(s: Scale) -> f64 {
        s.get()
    }
}
