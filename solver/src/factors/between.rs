//! Between factor (a control or a loop closure):
//! `r = (xᵢ⁻¹ xⱼ) ⊟ δ = Log(δ⁻¹ xᵢ⁻¹ xⱼ)`.
//!
//! Perturbing `xⱼ` on the right gives `Log(E·Exp(τⱼ)) ≈ r + J_r⁻¹(r) τⱼ`;
//! perturbing `xᵢ` first carries `τᵢ` into j's frame through the adjoint:
//! `∂r/∂τᵢ = −J_r⁻¹(r) Ad(xⱼ⁻¹ xᵢ)`, `∂r/∂τⱼ = J_r⁻¹(r)`.

use super::{finite, FactorError, Linearization};
use crate::geometry::{LieGroup, Se2};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct Between {
    keys: [Key; 2],
    pub delta: Se2,
    pub noise: Noise<3>,
}

impl Between {
    /// `delta = (dx, dy, dθ)`: pose j in the frame of pose i.
    pub fn new(i: usize, j: usize, delta: [f64; 3], noise: Noise<3>) -> Result<Self, FactorError> {
        if i == j {
            return Err(FactorError::SelfLoop { key: Key::Pose(i) });
        }
        let [x, y, t] = delta;
        Ok(Between {
            keys: [Key::Pose(i), Key::Pose(j)],
            delta: Se2::new(finite("dx", x)?, finite("dy", y)?, finite("dtheta", t)?),
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    pub fn poses(&self) -> (usize, usize) {
        (self.keys[0].index(), self.keys[1].index())
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        let (i, j) = self.poses();
        let (xi, xj) = (&v.poses[i], &v.poses[j]);
        // r = (xᵢ⁻¹ xⱼ) ⊟ δ = Log(δ⁻¹ · xᵢ⁻¹ xⱼ).
        let error = self.delta.inverse().compose(&xi.inverse().compose(xj));
        if !jacobians {
            return Linearization::new(self.noise.whiten(&error.log()));
        }
        let (r, jr_inv) = error.log_and_right_jacobian_inv();
        let mut lin = Linearization::new(self.noise.whiten(&r));
        let dj = self.noise.whiten_jacobian(&jr_inv);
        let di = -dj * xj.inverse().compose(xi).adjoint();
        lin.set_jacobian(0, &di);
        lin.set_jacobian(1, &dj);
        lin
    }
}
