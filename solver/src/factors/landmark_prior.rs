//! Landmark prior: `r = m − m̄`.

use nalgebra::{Matrix2, Vector2};

use super::{finite, FactorError, Linearization};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct LandmarkPrior {
    keys: [Key; 1],
    pub mean: Vector2<f64>,
    pub noise: Noise<2>,
}

impl LandmarkPrior {
    pub fn new(landmark: usize, mean: [f64; 2], noise: Noise<2>) -> Result<Self, FactorError> {
        Ok(LandmarkPrior {
            keys: [Key::Landmark(landmark)],
            mean: Vector2::new(finite("x", mean[0])?, finite("y", mean[1])?),
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        let m = v.landmarks[self.keys[0].index()];
        let mut lin = Linearization::new(self.noise.whiten(&(m - self.mean)));
        if jacobians {
            let j: &Matrix2<f64> = self.noise.sqrt_information();
            lin.set_jacobian(0, j);
        }
        lin
    }
}
