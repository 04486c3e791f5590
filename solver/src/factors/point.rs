//! Body-frame point observation (g2o's `EDGE_SE2_XY`):
//! `r = R(θ)ᵀ(m − t) − z`.

use nalgebra::{Matrix2x3, Vector2};

use super::{finite, FactorError, Linearization};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct PointObservation {
    keys: [Key; 2],
    pub point: Vector2<f64>,
    pub noise: Noise<2>,
}

impl PointObservation {
    pub fn new(
        pose: usize,
        landmark: usize,
        point: [f64; 2],
        noise: Noise<2>,
    ) -> Result<Self, FactorError> {
        Ok(PointObservation {
            keys: [Key::Pose(pose), Key::Landmark(landmark)],
            point: Vector2::new(finite("x", point[0])?, finite("y", point[1])?),
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        let (p, l) = (self.keys[0].index(), self.keys[1].index());
        let x = &v.poses[p];
        let d = x.inverse_transform_point(&v.landmarks[l]);
        let mut lin = Linearization::new(self.noise.whiten(&(d - self.point)));
        if jacobians {
            let dd_dx = Matrix2x3::new(-1.0, 0.0, d.y, 0.0, -1.0, -d.x);
            let dd_dm = x.rotation().matrix().transpose();
            lin.set_jacobian(0, &self.noise.whiten_jacobian(&dd_dx));
            lin.set_jacobian(1, &self.noise.whiten_jacobian(&dd_dm));
        }
        lin
    }
}
