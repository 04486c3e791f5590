//! A kernel's validated parameter, and why a kernel could not be built.

use std::fmt;

/// A kernel's parameter — Huber's k, the others' c in σ, DCS's Φ in σ², a
/// GNC surrogate's μ — finite and strictly positive by construction, with a
/// square that is a normal number (so `c²`, `Φ²` neither overflow nor
/// vanish).
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "f64", into = "f64"))]
pub struct Scale(pub(super) f64);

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
    /// The parameter is not a finite number > 0 (or its square overflows).
    BadScale { value: f64 },
    /// No kernel has this name.
    UnknownKernel { name: String },
    /// The name is a back end that needs an optimizer, not a kernel
    /// (`gnc-gm`, `gnc-tls`: graduated non-convexity).
    NotAKernel { name: String },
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
                "unknown kernel '{name}': expected l2, huber:K, cauchy:C, gm:C, dcs:PHI or tls:C"
            ),
            KernelError::NotAKernel { name } => write!(
                f,
                "'{name}' is graduated non-convexity, an optimizer over a kernel rather than a \
                 kernel: solve with optimizer::BackEnd::from_name (or graduated_non_convexity)"
            ),
        }
    }
}

impl std::error::Error for KernelError {}
