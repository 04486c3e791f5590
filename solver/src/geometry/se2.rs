//! SE(2), rigid motions of the plane: a rotation `R(θ)` and a translation `t`.
//!
//! The tangent vector is `τ = (ρₓ, ρᵧ, θ)` — translation first. With
//! `a(θ) = sin θ / θ` and `b(θ) = (1 − cos θ)/θ`,
//!
//! ```text
//! Exp(τ) = ( V(θ) ρ , θ ),   V(θ) = [a −b; b a]
//! ```
//!
//! and `Log` inverts it. Every coefficient is a ratio that is 0/0 at θ = 0,
//! so each has a Taylor branch taken when `|θ| < SMALL_ANGLE` (note the
//! absolute value: negative angles are small too), and `1 − cos θ` is always
//! computed as `2 sin²(θ/2)` to avoid cancellation.
//!
//! ```
//! use springs_solver::geometry::{LieGroup, Se2};
//! let x = Se2::new(1.0, 2.0, 0.5);
//! let tau = x.log();
//! assert!((Se2::exp(&tau).local(&x)).norm() < 1e-15);
//! ```

use nalgebra::{Matrix3, Vector2, Vector3};

use super::lie::LieGroup;
use super::scalar::sin_cos;
use super::so2::So2;

/// Below this |θ| the series are exact to the last bit (the first omitted
/// term is below 1e-16 relative) and the closed forms start to cancel.
pub const SMALL_ANGLE: f64 = 1e-2;

/// A planar pose: `x · p = R(θ) p + t`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        from = "crate::serialize::PoseData",
        into = "crate::serialize::PoseData"
    )
)]
pub struct Se2 {
    t: Vector2<f64>,
    r: So2,
}

/// The four SE(2) coefficient functions of θ, with their series.
struct Coefficients {
    /// sin θ / θ
    a: f64,
    /// (1 − cos θ) / θ
    b: f64,
    /// (θ − sin θ) / θ²
    c: f64,
    /// (1 − cos θ) / θ²
    d: f64,
}

impl Coefficients {
    fn of(theta: f64) -> Self {
        let t2 = theta * theta;
        if theta.abs() < SMALL_ANGLE {
            Coefficients {
                a: 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0)),
                b: theta / 2.0 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0))),
                c: series_c(theta, t2),
                d: series_d(t2),
            }
        } else {
            let (s, _) = sin_cos(theta);
            let (sh, _) = sin_cos(0.5 * theta);
            let one_minus_cos = 2.0 * sh * sh;
            Coefficients {
                a: s / theta,
                b: one_minus_cos / theta,
                c: (theta - s) / t2,
                d: one_minus_cos / t2,
            }
        }
    }
}

/// What `J_r⁻¹(τ)` needs of θ: `p = (θ/2) cot(θ/2)`, and [`Coefficients`]'
/// `c` and `d` — from one evaluation of the half-angle sine and cosine (and
/// `sin θ`), with the same formulas, branch and threshold as
/// [`half_cot`] and [`Coefficients::of`], so bit for bit the same numbers.
struct JrInvCoefficients {
    p: f64,
    c: f64,
    d: f64,
}

impl JrInvCoefficients {
    fn of(theta: f64) -> Self {
        if theta.abs() < SMALL_ANGLE {
            let t2 = theta * theta;
            JrInvCoefficients {
                p: series_half_cot(t2),
                c: series_c(theta, t2),
                d: series_d(t2),
            }
        } else {
            let t2 = theta * theta;
            let (sh, ch) = sin_cos(0.5 * theta);
            let (s, _) = sin_cos(theta);
            JrInvCoefficients {
                p: half_cot_closed(theta, sh, ch),
                c: (theta - s) / t2,
                d: 2.0 * sh * sh / t2,
            }
        }
    }
}

/// `J_r = [W w; 0 1]  ⇒  J_r⁻¹ = [W⁻¹ −W⁻¹w; 0 1]`, and `W⁻¹` has the
/// closed form `[p −q; q p]` with `p = (θ/2)cot(θ/2)`, `q = θ/2`.
fn jr_inv(tau: &Vector3<f64>, k: &JrInvCoefficients) -> Matrix3<f64> {
    let (r1, r2) = (tau.x, tau.y);
    let (w1, w2) = (r1 * k.c - r2 * k.d, r1 * k.d + r2 * k.c);
    let (p, q) = (k.p, 0.5 * tau.z);
    Matrix3::new(
        p,
        -q,
        -(p * w1 - q * w2),
        q,
        p,
        -(q * w1 + p * w2),
        0.0,
        0.0,
        1.0,
    )
}

/// `(θ/2) cot(θ/2)`, the diagonal of `V(θ)⁻¹`.
fn half_cot(theta: f64) -> f64 {
    if theta.abs() < SMALL_ANGLE {
        series_half_cot(theta * theta)
    } else {
        let (sh, ch) = sin_cos(0.5 * theta);
        half_cot_closed(theta, sh, ch)
    }
}

/// `(θ/2) cot(θ/2)` from the half-angle sine and cosine.
fn half_cot_closed(theta: f64, sh: f64, ch: f64) -> f64 {
    0.5 * theta * ch / sh
}

/// The series of `(θ/2) cot(θ/2)`, `(θ − sin θ)/θ²` and `(1 − cos θ)/θ²`
/// below [`SMALL_ANGLE`] (`t2 = θ²`), each written once.
fn series_half_cot(t2: f64) -> f64 {
    1.0 - t2 / 12.0 * (1.0 + t2 / 60.0 * (1.0 + t2 / 42.0))
}

fn series_c(theta: f64, t2: f64) -> f64 {
    theta / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)))
}

fn series_d(t2: f64) -> f64 {
    0.5 * (1.0 - t2 / 12.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0)))
}

impl Se2 {
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Se2 {
            t: Vector2::new(x, y),
            r: So2::from_angle(theta),
        }
    }

    pub fn from_parts(t: Vector2<f64>, r: So2) -> Self {
        Se2 { t, r }
    }

    pub fn x(&self) -> f64 {
        self.t.x
    }

    pub fn y(&self) -> f64 {
        self.t.y
    }

    /// Heading in (−π, π].
    pub fn theta(&self) -> f64 {
        self.r.angle()
    }

    pub fn translation(&self) -> Vector2<f64> {
        self.t
    }

    pub fn rotation(&self) -> So2 {
        self.r
    }

    /// `x · p = R p + t`: a body-frame point in the world frame.
    pub fn transform_point(&self, p: &Vector2<f64>) -> Vector2<f64> {
        self.r.rotate(p) + self.t
    }

    /// `x⁻¹ · p = Rᵀ (p − t)`: a world point in the body frame.
    pub fn inverse_transform_point(&self, p: &Vector2<f64>) -> Vector2<f64> {
        self.r.unrotate(&(p - self.t))
    }

    /// `Log(x)` and `J_r⁻¹(Log(x))` together, as a between factor or a prior
    /// needs them at every linearization: bit for bit
    /// `(x.log(), Se2::right_jacobian_inv(&x.log()))`, with one atan2 and
    /// one set of half-angle sines instead of one for each.
    pub fn log_and_right_jacobian_inv(&self) -> (Vector3<f64>, Matrix3<f64>) {
        let theta = self.theta();
        let k = JrInvCoefficients::of(theta);
        let (a, b) = (k.p, 0.5 * theta);
        let tau = Vector3::new(
            a * self.t.x + b * self.t.y,
            -b * self.t.x + a * self.t.y,
            theta,
        );
        (tau, jr_inv(&tau, &k))
    }

    /// `(x, y, θ)` as a vector, θ in (−π, π].
    pub fn to_vector(&self) -> Vector3<f64> {
        Vector3::new(self.t.x, self.t.y, self.theta())
    }
}

impl LieGroup<3> for Se2 {
    fn identity() -> Self {
        Se2 {
            t: Vector2::zeros(),
            r: So2::identity(),
        }
    }

    fn compose(&self, o: &Self) -> Self {
        Se2 {
            t: self.r.rotate(&o.t) + self.t,
            r: self.r.compose(&o.r),
        }
    }

    fn inverse(&self) -> Self {
        let r = self.r.inverse();
        Se2 {
            t: -r.rotate(&self.t),
            r,
        }
    }

    fn exp(tau: &Vector3<f64>) -> Self {
        let k = Coefficients::of(tau.z);
        let t = Vector2::new(k.a * tau.x - k.b * tau.y, k.b * tau.x + k.a * tau.y);
        Se2 {
            t,
            r: So2::from_angle(tau.z),
        }
    }

    fn log(&self) -> Vector3<f64> {
        let theta = self.theta();
        let a = half_cot(theta);
        let b = 0.5 * theta;
        Vector3::new(
            a * self.t.x + b * self.t.y,
            -b * self.t.x + a * self.t.y,
            theta,
        )
    }

    fn adjoint(&self) -> Matrix3<f64> {
        let (c, s) = (self.r.cos(), self.r.sin());
        Matrix3::new(c, -s, self.t.y, s, c, -self.t.x, 0.0, 0.0, 1.0)
    }

    fn right_jacobian(tau: &Vector3<f64>) -> Matrix3<f64> {
        let k = Coefficients::of(tau.z);
        let (r1, r2) = (tau.x, tau.y);
        Matrix3::new(
            k.a,
            k.b,
            r1 * k.c - r2 * k.d,
            -k.b,
            k.a,
            r1 * k.d + r2 * k.c,
            0.0,
            0.0,
            1.0,
        )
    }

    fn right_jacobian_inv(tau: &Vector3<f64>) -> Matrix3<f64> {
        jr_inv(tau, &JrInvCoefficients::of(tau.z))
    }
}
