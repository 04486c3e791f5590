//! Robust kernels: the chapter's table, exactly.
//!
//! Every kernel takes `e = ‖r̃‖`, the norm of the *whitened* residual, so its
//! parameter is in sigmas. The objective is `J = Σₖ ρ(eₖ)` (for L2,
//! `½ Σ ‖r̃ₖ‖²`), and IRLS weights each factor by `w(e) = ρ′(e)/e`, whose
//! limit at `e → 0` is 1 for all four.
//!
//! | kernel | ρ(e) | w(e) |
//! |---|---|---|
//! | L2 | ½e² | 1 |
//! | Huber(k) | ½e² if \|e\| ≤ k, else k(\|e\| − k/2) | min(1, k/\|e\|) |
//! | Cauchy(c) | (c²/2) log(1 + e²/c²) | 1/(1 + e²/c²) |
//! | Geman–McClure(c) | c²e² / (2(c² + e²)) | c⁴/(c² + e²)² |
//!
//! ```
//! use springs_solver::kernels::Kernel;
//! let gm = Kernel::geman_mcclure(1.0).unwrap();
//! assert!((gm.weight(30.0) - 1.0 / (901.0 * 901.0)).abs() < 1e-18);
//! ```

use std::fmt;

use crate::geometry::ln_1p;

/// A kernel's scale (Huber's k, Cauchy's and Geman–McClure's c), in sigmas:
/// finite and strictly positive by construction.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Scale(f64);

impl Scale {
    pub fn new(value: f64) -> Result<Self, KernelError> {
        if value.is_finite() && value > 0.0 && (value * value).is_normal() {
            Ok(Scale(value))
        } else {
            Err(KernelError::BadScale { value })
        }
    }

    pub fn get(self) -> f64 {
        self.0
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum KernelError {
    BadScale { value: f64 },
    UnknownKernel { name: String },
}

impl fmt::Display for KernelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KernelError::BadScale { value } => write!(
                f,
                "kernel parameter {value} is not usable: it must be a finite number > 0 (in sigmas)"
            ),
            KernelError::UnknownKernel { name } => write!(
                f,
                "unknown kernel '{name}': expected l2, huber:K, cauchy:C or gm:C"
            ),
        }
    }
}

impl std::error::Error for KernelError {}

#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Kernel {
    #[default]
    L2,
    Huber(Scale),
    Cauchy(Scale),
    GemanMcClure(Scale),
}

impl Kernel {
    pub fn huber(k: f64) -> Result<Self, KernelError> {
        Ok(Kernel::Huber(Scale::new(k)?))
    }

    pub fn cauchy(c: f64) -> Result<Self, KernelError> {
        Ok(Kernel::Cauchy(Scale::new(c)?))
    }

    pub fn geman_mcclure(c: f64) -> Result<Self, KernelError> {
        Ok(Kernel::GemanMcClure(Scale::new(c)?))
    }

    /// Stable short name: `l2`, `huber`, `cauchy`, `gm`.
    pub fn name(&self) -> &'static str {
        match self {
            Kernel::L2 => "l2",
            Kernel::Huber(_) => "huber",
            Kernel::Cauchy(_) => "cauchy",
            Kernel::GemanMcClure(_) => "gm",
        }
    }

    /// The parameter, if the kernel has one.
    pub fn scale(&self) -> Option<f64> {
        match self {
            Kernel::L2 => None,
            Kernel::Huber(s) | Kernel::Cauchy(s) | Kernel::GemanMcClure(s) => Some(s.get()),
        }
    }

    /// Builds a kernel from its short name and parameter.
    pub fn from_name(name: &str, param: f64) -> Result<Self, KernelError> {
        match name {
            "l2" => Ok(Kernel::L2),
            "huber" => Kernel::huber(param),
            "cauchy" => Kernel::cauchy(param),
            "gm" | "geman-mcclure" => Kernel::geman_mcclure(param),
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
            Kernel::GemanMcClure(Scale(c)) => {
                let c2 = c * c;
                let e2 = e * e;
                if e2.is_infinite() {
                    return 0.5 * c2;
                }
                0.5 * c2 * e2 / (c2 + e2)
            }
        }
    }

    /// The influence ρ′(e): how hard a residual of size e pulls.
    pub fn influence(&self, e: f64) -> f64 {
        e * self.weight(e)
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
        }
    }

    /// Convex kernels have one minimum; redescending ones do not.
    pub fn is_convex(&self) -> bool {
        matches!(self, Kernel::L2 | Kernel::Huber(_))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all() -> [Kernel; 7] {
        [
            Kernel::L2,
            Kernel::huber(1.0).unwrap(),
            Kernel::huber(2.5).unwrap(),
            Kernel::cauchy(1.0).unwrap(),
            Kernel::cauchy(0.3).unwrap(),
            Kernel::geman_mcclure(1.0).unwrap(),
            Kernel::geman_mcclure(4.0).unwrap(),
        ]
    }

    #[test]
    fn weight_is_influence_over_e() {
        for k in all() {
            for e in [1e-6, 0.1, 0.5, 1.0, 1.7, 3.0, 30.0, 400.0] {
                let w = k.weight(e);
                assert!(
                    (w - k.influence(e) / e).abs() <= 1e-15 * w.max(1e-300),
                    "{k:?} {e}"
                );
            }
            assert_eq!(k.weight(0.0), 1.0, "{k:?}: the limit at 0 is 1");
            assert_eq!(k.rho(0.0), 0.0);
        }
    }

    #[test]
    fn influence_is_the_derivative_of_rho() {
        for k in all() {
            for e in [0.05f64, 0.3, 0.9, 1.4, 2.0, 3.3, 10.0, 35.0] {
                let h = 1e-6 * e.max(1.0);
                let numeric = (k.rho(e + h) - k.rho(e - h)) / (2.0 * h);
                let analytic = k.influence(e);
                assert!(
                    (numeric - analytic).abs() <= 1e-6 * (1.0 + analytic.abs()),
                    "{k:?} at {e}: {numeric} vs {analytic}"
                );
            }
        }
    }

    #[test]
    fn exercise_3_weights_at_thirty_sigma() {
        // Huber(1): k/e; Cauchy(1): 1/(1 + 900); Geman–McClure(1): 1/901².
        assert_eq!(Kernel::huber(1.0).unwrap().weight(30.0), 1.0 / 30.0);
        assert_eq!(Kernel::cauchy(1.0).unwrap().weight(30.0), 1.0 / 901.0);
        assert_eq!(
            Kernel::geman_mcclure(1.0).unwrap().weight(30.0),
            1.0 / (901.0 * 901.0)
        );
        assert_eq!(Kernel::L2.weight(30.0), 1.0);
        // Huber's influence saturates at k; the redescending ones go back to 0.
        assert_eq!(Kernel::huber(1.0).unwrap().influence(30.0), 1.0);
        assert!(Kernel::geman_mcclure(1.0).unwrap().influence(1e3) < 1e-8);
    }

    #[test]
    fn bad_scales_are_refused() {
        for v in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-200] {
            assert!(Kernel::huber(v).is_err(), "{v}");
        }
        assert!(Kernel::from_name("tukey", 1.0).is_err());
        assert_eq!(Kernel::from_name("gm", 2.0).unwrap().scale(), Some(2.0));
    }

    #[test]
    fn rho_stays_finite_for_huge_residuals() {
        for k in all() {
            assert!(!k.rho(1e200).is_nan());
            assert!(k.weight(1e200).is_finite());
        }
    }
}
