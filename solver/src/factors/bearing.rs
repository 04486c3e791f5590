//! Bearing-only sighting (the chapter's exercise 6):
//! `r = wrap(atan2(ᵇmᵧ, ᵇmₓ) − z)`, one scalar.

use nalgebra::{Matrix1x2, RowVector3, Vector1};

use super::{finite, FactorError, Linearization};
use crate::geometry::{atan2, wrap_angle};
use crate::noise::Noise;
use crate::variables::{Key, Values};

#[derive(Clone, Debug, PartialEq)]
pub struct Bearing {
    keys: [Key; 2],
    pub bearing: f64,
    pub noise: Noise<1>,
}

impl Bearing {
    pub fn new(
        pose: usize,
        landmark: usize,
        bearing: f64,
        noise: Noise<1>,
    ) -> Result<Self, FactorError> {
        Ok(Bearing {
            keys: [Key::Pose(pose), Key::Landmark(landmark)],
            bearing: wrap_angle(finite("bearing", bearing)?),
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
        let q = (d.x * d.x + d.y * d.y).max(1e-18);
        let r = Vector1::new(wrap_angle(atan2(d.y, d.x) - self.bearing));
        let mut lin = Linearization::new(self.noise.whiten(&r));
        if jacobians {
            // ∂bearing/∂ᵇm = (−ᵇmᵧ, ᵇmₓ)/q, chained through ∂ᵇm/∂τ and ∂ᵇm/∂m.
            let g = Matrix1x2::new(-d.y / q, d.x / q);
            let dd_dx = nalgebra::Matrix2x3::new(-1.0, 0.0, d.y, 0.0, -1.0, -d.x);
            let jx: RowVector3<f64> = g * dd_dx;
            let jm = g * x.rotation().matrix().transpose();
            lin.set_jacobian(0, &self.noise.whiten_jacobian(&jx));
            lin.set_jacobian(1, &self.noise.whiten_jacobian(&jm));
        }
        lin
    }
}
