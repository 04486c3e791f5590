//! `Values`: poses, landmarks as `[x, y]`, scalars.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::geometry::Se2;
use crate::variables::Values;

#[derive(Serialize, Deserialize)]
pub struct ValuesData {
    poses: Vec<Se2>,
    landmarks: Vec<[f64; 2]>,
    scalars: Vec<f64>,
}

impl From<Values> for ValuesData {
    fn from(v: Values) -> Self {
        ValuesData {
            poses: v.poses,
            landmarks: v.landmarks.iter().map(|l| [l.x, l.y]).collect(),
            scalars: v.scalars,
        }
    }
}

impl From<ValuesData> for Values {
    fn from(v: ValuesData) -> Self {
        Values {
            poses: v.poses,
            landmarks: v
                .landmarks
                .iter()
                .map(|&[x, y]| Vector2::new(x, y))
                .collect(),
            scalars: v.scalars,
        }
    }
}
