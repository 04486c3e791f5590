//! SO(2), rotations of the plane, stored as a unit complex number.

use nalgebra::{Matrix1, Matrix2, Vector1, Vector2};

use super::lie::LieGroup;
use super::scalar::{atan2, sin_cos};

/// A planar rotation `R(θ)`, kept as `(cos θ, sin θ)` so composition needs
/// no trigonometry.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        from = "crate::serialize::AngleData",
        into = "crate::serialize::AngleData"
    )
)]
pub struct So2 {
    c: f64,
    s: f64,
}

impl So2 {
    pub fn from_angle(theta: f64) -> Self {
        let (s, c) = sin_cos(theta);
        So2 { c, s }
    }

    /// The angle, in (−π, π].
    pub fn angle(&self) -> f64 {
        let a = atan2(self.s, self.c);
        if a == -std::f64::consts::PI {
            std::f64::consts::PI
        } else {
            a
        }
    }

    pub fn cos(&self) -> f64 {
        self.c
    }

    pub fn sin(&self) -> f64 {
        self.s
    }

    pub fn matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.c, -self.s, self.s, self.c)
    }

    /// `R p`.
    pub fn rotate(&self, p: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(self.c * p.x - self.s * p.y, self.s * p.x + self.c * p.y)
    }

    /// `Rᵀ p`.
    pub fn unrotate(&self, p: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(self.c * p.x + self.s * p.y, -self.s * p.x + self.c * p.y)
    }

    fn normalized(c: f64, s: f64) -> Self {
        // Composition drifts off the unit circle by an ulp per product;
        // renormalising keeps long odometry chains exact rotations.
        let n = (c * c + s * s).sqrt();
        So2 { c: c / n, s: s / n }
    }
}

impl LieGroup<1> for So2 {
    fn identity() -> Self {
        So2 { c: 1.0, s: 0.0 }
    }

    fn compose(&self, o: &Self) -> Self {
        So2::normalized(self.c * o.c - self.s * o.s, self.s * o.c + self.c * o.s)
    }

    fn inverse(&self) -> Self {
        So2 {
            c: self.c,
            s: -self.s,
        }
    }

    fn exp(tau: &Vector1<f64>) -> Self {
        So2::from_angle(tau[0])
    }

    fn log(&self) -> Vector1<f64> {
        Vector1::new(self.angle())
    }

    fn adjoint(&self) -> Matrix1<f64> {
        Matrix1::identity()
    }

    fn right_jacobian(_: &Vector1<f64>) -> Matrix1<f64> {
        Matrix1::identity()
    }

    fn right_jacobian_inv(_: &Vector1<f64>) -> Matrix1<f64> {
        Matrix1::identity()
    }
}
