//! Pose prior: `r = x ⊟ x̄ = Log(x̄⁻¹ x)`, `∂r/∂τ = J_r⁻¹(r)`.

use super::{finite, FactorError, Linearization};
use crate::geometry::{LieGroup, Se2};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct PosePrior {
    keys: [Key; 1],
    pub mean: Se2,
    pub noise: Noise<3>,
}

impl PosePrior {
    pub fn new(pose: usize, mean: [f64; 3], noise: Noise<3>) -> Result<Self, FactorError> {
        let [x, y, t] = mean;
        let mean = Se2::new(finite("x", x)?, finite("y", y)?, finite("theta", t)?);
        Ok(PosePrior {
            keys: [Key::Pose(pose)],
            mean,
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    pub fn pose(&self) -> usize {
        self.keys[0].index()
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        // r = x ⊟ μ = Log(μ⁻¹ x).
        let error = self.mean.inverse().compose(&v.poses[self.pose()]);
        if !jacobians {
            return Linearization::new(self.noise.whiten(&error.log()));
        }
        let (r, j) = error.log_and_right_jacobian_inv();
        let mut lin = Linearization::new(self.noise.whiten(&r));
        lin.set_jacobian(0, &self.noise.whiten_jacobian(&j));
        lin
    }
}
