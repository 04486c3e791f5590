//! Range–bearing sighting: `r = h(x, m) − z` with `ᵇm = R(θ)ᵀ(m − t)`,
//! `h = (‖ᵇm‖, atan2(ᵇmᵧ, ᵇmₓ))`, the bearing difference wrapped to (−π, π].
//!
//! For a right perturbation of the pose, `∂ᵇm/∂τ = [−I | (ᵇmᵧ, −ᵇmₓ)ᵀ]`;
//! for the landmark, `∂ᵇm/∂m = Rᵀ`.

use nalgebra::{Matrix2, Matrix2x3, Vector2};

use super::{finite, FactorError, Linearization};
use crate::geometry::{atan2, wrap_angle};
use crate::noise::Noise;
use crate::variables::{Key, Values};

/// Below this range (in metres) a sighting has no defined bearing; the
/// Jacobian is evaluated at this distance instead of dividing by zero.
const MIN_RANGE: f64 = 1e-9;

#[derive(Clone, Debug, PartialEq)]
pub struct RangeBearing {
    keys: [Key; 2],
    pub range: f64,
    pub bearing: f64,
    pub noise: Noise<2>,
}

impl RangeBearing {
    pub fn new(
        pose: usize,
        landmark: usize,
        range: f64,
        bearing: f64,
        noise: Noise<2>,
    ) -> Result<Self, FactorError> {
        Ok(RangeBearing {
            keys: [Key::Pose(pose), Key::Landmark(landmark)],
            range: finite("range", range)?,
            bearing: wrap_angle(finite("bearing", bearing)?),
            noise,
        })
    }

    pub fn keys(&self) -> &[Key] {
        &self.keys
    }

    /// `(pose, landmark)` indices.
    pub fn ends(&self) -> (usize, usize) {
        (self.keys[0].index(), self.keys[1].index())
    }

    pub fn linearize(&self, v: &Values, jacobians: bool) -> Linearization {
        let (p, l) = self.ends();
        let x = &v.poses[p];
        let d = x.inverse_transform_point(&v.landmarks[l]);
        let q = (d.x * d.x + d.y * d.y).max(MIN_RANGE * MIN_RANGE);
        let range = q.sqrt();
        let r = Vector2::new(
            range - self.range,
            wrap_angle(atan2(d.y, d.x) - self.bearing),
        );
        let mut lin = Linearization::new(self.noise.whiten(&r));
        if jacobians {
            let dh_dd = Matrix2::new(d.x / range, d.y / range, -d.y / q, d.x / q);
            let dd_dx = Matrix2x3::new(-1.0, 0.0, d.y, 0.0, -1.0, -d.x);
            let dd_dm = x.rotation().matrix().transpose();
            lin.set_jacobian(0, &self.noise.whiten_jacobian(&(dh_dd * dd_dx)));
            lin.set_jacobian(1, &self.noise.whiten_jacobian(&(dh_dd * dd_dm)));
        }
        lin
    }
}
