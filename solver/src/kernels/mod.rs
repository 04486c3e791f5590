//! Robust kernels: the chapter's table, the escalation ladder's dynamic
//! covariance scaling, truncated least squares, and graduated
//! non-convexity's surrogates.
//!
//! Every kernel takes `e = ‖r̃‖`, the norm of the *whitened* residual, so its
//! parameter is in sigmas (DCS's Φ in σ²). The objective is `J = Σₖ ρ(eₖ)`
//! (for L2, `½ Σ ‖r̃ₖ‖²`), and IRLS weights each factor by `w(e) = ρ′(e)/e`,
//! whose limit at `e → 0` is 1 for every kernel here.
//!
//! | kernel | ρ(e) | w(e) |
//! |---|---|---|
//! | L2 | ½e² | 1 |
//! | Huber(k) | ½e² if \|e\| ≤ k, else k(\|e\| − k/2) | min(1, k/\|e\|) |
//! | Cauchy(c) | (c²/2) log(1 + e²/c²) | 1/(1 + e²/c²) |
//! | Geman–McClure(c) | c²e² / (2(c² + e²)) | c⁴/(c² + e²)² |
//! | DCS(Φ) | ½e² if e² ≤ Φ, else 3Φ/2 − 2Φ²/(Φ + e²) | s², s = min(1, 2Φ/(Φ + e²)) |
//! | TLS(c) | ½ min(e², c²) | 1 if \|e\| ≤ c, else 0 |
//! | GNC-GM(c, μ) | GM with c² → μc² | (μc²/(μc² + e²))² |
//! | GNC-TLS(c, μ) | see [`gnc`](GncFamily) | 1, c√(μ(μ+1))/\|e\| − μ, 0 |
//!
//! [`dcs_scaling`] derives DCS's ρ from its switch; [`GncFamily`] has the
//! surrogates' μ schedules; [`Location`] is w15.4's 1-D location problem.
//!
//! ```
//! use springs_solver::kernels::Kernel;
//! let gm = Kernel::geman_mcclure(1.0).unwrap();
//! assert!((gm.weight(30.0) - 1.0 / (901.0 * 901.0)).abs() < 1e-18);
//! assert_eq!(Kernel::from_name("dcs", 1.0).unwrap().name(), "dcs");
//! ```

mod dcs;
mod gnc;
mod location;
mod scale;

pub use dcs::dcs_scaling;
pub use gnc::{GncFamily, GM_MU_MAX, MU_STEP, TLS_MU_MAX};
pub use location::{GncStage, IrlsConfig, Location, LocationError, DEMO_INLIERS};
pub use scale::{KernelError, Scale};

use crate::geometry::ln_1p;

#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Kernel {
    #[default]
    L2,
    Huber(Scale),
    Cauchy(Scale),
    GemanMcClure(Scale),
    /// Dynamic covariance scaling with parameter Φ (σ²).
    Dcs(Scale),
    /// Truncated least squares with threshold c (σ).
    TruncatedLeastSquares(Scale),
    /// Graduated non-convexity's Geman–McClure surrogate at μ.
    GncGm {
        c: Scale,
        mu: Scale,
    },
    /// Graduated non-convexity's truncated-least-squares surrogate at μ.
    GncTls {
        c: Scale,
        mu: Scale,
    },
}

impl Kernel {
    /// Every kernel [`from_name`](Self::from_name) builds, in the order
    /// figures list them.
    pub const NAMES: [&'static str; 6] = ["l2", "huber", "cauchy", "gm", "dcs", "tls"];

    pub fn huber(k: f64) -> Result<Self, KernelError> {
        Ok(Kernel::Huber(Scale::new(k)?))
    }

    pub fn cauchy(c: f64) -> Result<Self, KernelError> {
        Ok(Kernel::Cauchy(Scale::new(c)?))
    }

    pub fn geman_mcclure(c: f64) -> Result<Self, KernelError> {
        Ok(Kernel::GemanMcClure(Scale::new(c)?))
    }

    /// Dynamic covariance scaling with Φ in σ² (the kink is at `√Φ` σ).
    pub fn dcs(phi: f64) -> Result<Self, KernelError> {
        Ok(Kernel::Dcs(Scale::new(phi)?))
    }

    pub fn truncated_least_squares(c: f64) -> Result<Self, KernelError> {
        Ok(Kernel::TruncatedLeastSquares(Scale::new(c)?))
    }

    /// Stable short name: `l2`, `huber`, `cauchy`, `gm`, `dcs`, `tls`, and
    /// for the surrogates `gnc-gm`, `gnc-tls`.
    pub fn name(&self) -> &'static str {
        match self {
            Kernel::L2 => "l2",
            Kernel::Huber(_) => "huber",
            Kernel::Cauchy(_) => "cauchy",
            Kernel::GemanMcClure(_) => "gm",
            Kernel::Dcs(_) => "dcs",
            Kernel::TruncatedLeastSquares(_) => "tls",
            Kernel::GncGm { .. } => "gnc-gm",
            Kernel::GncTls { .. } => "gnc-tls",
        }
    }

    /// The parameter, if the kernel has one: k, c, Φ, or a surrogate's c.
    pub fn scale(&self) -> Option<f64> {
        match self {
            Kernel::L2 => None,
            Kernel::Huber(s)
            | Kernel::Cauchy(s)
            | Kernel::GemanMcClure(s)
            | Kernel::Dcs(s)
            | Kernel::TruncatedLeastSquares(s)
            | Kernel::GncGm { c: s, .. }
            | Kernel::GncTls { c: s, .. } => Some(s.get()),
        }
    }

    /// A surrogate's μ.
    pub fn mu(&self) -> Option<f64> {
        match self {
            Kernel::GncGm { mu, .. } | Kernel::GncTls { mu, .. } => Some(mu.get()),
            _ => None,
        }
    }

    /// Builds a kernel from its short name and parameter. The GNC names are
    /// refused with [`KernelError::NotAKernel`]: graduated non-convexity
    /// is an optimizer (see `optimizer::BackEnd`), and a surrogate needs μ.
    pub fn from_name(name: &str, param: f64) -> Result<Self, KernelError> {
        match name {
            "l2" => Ok(Kernel::L2),
            "huber" => Kernel::huber(param),
            "cauchy" => Kernel::cauchy(param),
            "gm" | "geman-mcclure" => Kernel::geman_mcclure(param),
            "dcs" => Kernel::dcs(param),
            "tls" | "truncated" => Kernel::truncated_least_squares(param),
            "gnc-gm" | "gnc-tls" => Err(KernelError::NotAKernel {
                name: name.to_string(),
            }),
            other => Err(KernelError::UnknownKernel {
                name: other.to_string(),
            }),
        }
    }

    /// ρ(e).
    pub fn rho(&self, e: f64) -> f64 {
        let e = e.abs();
        match *self {
            Kernel::L2 => 0.5 * e * e,
            Kernel::Huber(Scale(k)) => {
                if e <= k {
                    0.5 * e * e
                } else {
                    k * (e - 0.5 * k)
                }
            }
            Kernel::Cauchy(Scale(c)) => {
                let c2 = c * c;
                0.5 * c2 * ln_1p(e * e / c2)
            }
            Kernel::GemanMcClure(Scale(c)) => gnc::gm_rho(c, 1.0, e),
            Kernel::Dcs(Scale(phi)) => dcs::rho(phi, e),
            Kernel::TruncatedLeastSquares(Scale(c)) => 0.5 * (e * e).min(c * c),
            Kernel::GncGm {
                c: Scale(c),
                mu: Scale(mu),
            } => gnc::gm_rho(c, mu, e),
            Kernel::GncTls {
                c: Scale(c),
                mu: Scale(mu),
            } => gnc::tls_rho(c, mu, e),
        }
    }

    /// The influence ρ′(e): how hard a residual of size e pulls.
    pub fn influence(&self, e: f64) -> f64 {
        let w = self.weight(e);
        if w == 0.0 {
            0.0
        } else {
            e * w
        }
    }

    /// The IRLS weight w(e) = ρ′(e)/e, with its limit w(0) = 1.
    pub fn weight(&self, e: f64) -> f64 {
        let e = e.abs();
        match *self {
            Kernel::L2 => 1.0,
            Kernel::Huber(Scale(k)) => {
                if e <= k {
                    1.0
                } else {
                    k / e
                }
            }
            Kernel::Cauchy(Scale(c)) => 1.0 / (1.0 + (e / c) * (e / c)),
            Kernel::GemanMcClure(Scale(c)) => {
                let q = 1.0 + (e / c) * (e / c);
                1.0 / (q * q)
            }
            Kernel::Dcs(Scale(phi)) => dcs::weight(phi, e),
            Kernel::TruncatedLeastSquares(Scale(c)) => {
                if e <= c {
                    1.0
                } else {
                    0.0
                }
            }
            Kernel::GncGm {
                c: Scale(c),
                mu: Scale(mu),
            } => gnc::gm_weight(c, mu, e),
            Kernel::GncTls {
                c: Scale(c),
                mu: Scale(mu),
            } => gnc::tls_weight(c, mu, e),
        }
    }

    /// Convex kernels have one minimum; redescending ones do not.
    pub fn is_convex(&self) -> bool {
        matches!(self, Kernel::L2 | Kernel::Huber(_))
    }

    /// True when the influence goes back to zero for a far outlier.
    pub fn is_redescending(&self) -> bool {
        !matches!(self, Kernel::L2 | Kernel::Huber(_))
    }
}

#[cfg(test)]
mod tests;
