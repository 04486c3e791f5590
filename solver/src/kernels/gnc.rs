//! Graduated non-convexity's surrogate kernels and their μ schedule (Yang,
//! Antonante, Tzoumas and Carlone, "Graduated Non-Convexity for Robust
//! Spatial Perception", RA-L 2020).
//!
//! GNC replaces a redescending kernel by a family `ρ_μ` that is convex at
//! one end of μ and *is* the kernel at the other, and walks μ from the one
//! end to the other. The paper writes its costs in `r²`; Springs' kernels
//! carry the chapter's ½ (`ρ = ½e²` for L2), so every ρ below is half the
//! paper's and every weight `w = ρ′/e` is exactly the paper's weight.
//!
//! **Geman–McClure** (`μ → ∞`: least squares; `μ = 1`: GM(c)):
//!
//! ```text
//! ρ_μ(e) = μc² e² / (2(μc² + e²))          w_μ(e) = (μc² / (μc² + e²))²
//! μ₀ = 2 e²_max / c²,   μ ← max(1, μ / 1.4),   stop once μ = 1 has been solved
//! ```
//!
//! that is, GM with `c² → μc²`: a wider basin that shrinks onto GM's.
//!
//! **Truncated least squares** (`μ → 0`: convex; `μ → ∞`: TLS(c)):
//!
//! ```text
//!              ⎧ ½e²                                   e² ≤ μ/(μ+1) c²          w = 1
//! ρ_μ(e) =     ⎨ ½(2c|e|√(μ(μ+1)) − μ(c² + e²))        in between               w = c√(μ(μ+1))/|e| − μ
//!              ⎩ ½c²                                   e² ≥ (μ+1)/μ c²          w = 0
//! μ₀ = c² / (2e²_max − c²),   μ ← 1.4 μ,   stop when the weights are binary
//! ```
//!
//! ρ_μ is continuous at both band edges, and so is its weight (1 and 0).
//! `e_max` is the largest residual among the annealed factors at the
//! least-squares solution GNC starts from. When `2e²_max ≤ c²` every
//! residual is already a TLS inlier and there is nothing to anneal.
//!
//! ```
//! use springs_solver::kernels::{GncFamily, Kernel, Scale};
//! let c = Scale::new(1.0).unwrap();
//! let gm = GncFamily::GemanMcClure;
//! let mu0 = gm.initial_mu(c, 30.0 * 30.0).unwrap(); // 1800
//! let wide = gm.surrogate(c, mu0).unwrap();
//! // At μ₀ the worst residual keeps (2/3)² of its pull; a 1σ one, all of it.
//! assert!((wide.weight(30.0) - 4.0 / 9.0).abs() < 1e-12);
//! assert!(wide.weight(1.0) > 0.998);
//! // At μ = 1 the surrogate is Geman–McClure itself.
//! let last = gm.surrogate(c, 1.0).unwrap();
//! assert!((last.weight(30.0) - Kernel::GemanMcClure(c).weight(30.0)).abs() < 1e-18);
//! ```

use super::{Kernel, KernelError, Scale};

/// The paper's annealing factor.
pub const MU_STEP: f64 = 1.4;

/// Where TLS's μ stops growing: beyond it the surrogate equals TLS to
/// within rounding (the band around c is narrower than `c·1e-12`).
pub const TLS_MU_MAX: f64 = 1e12;

/// GM's μ₀ is capped here (a residual of 10⁸σ already gives 2·10¹⁶).
pub const GM_MU_MAX: f64 = 1e16;

/// Which redescending kernel GNC anneals towards.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GncFamily {
    GemanMcClure,
    TruncatedLeastSquares,
}

impl GncFamily {
    pub const ALL: [GncFamily; 2] = [GncFamily::GemanMcClure, GncFamily::TruncatedLeastSquares];

    /// The back-end name: `gnc-gm`, `gnc-tls`.
    pub fn name(self) -> &'static str {
        match self {
            GncFamily::GemanMcClure => "gnc-gm",
            GncFamily::TruncatedLeastSquares => "gnc-tls",
        }
    }

    pub fn from_name(name: &str) -> Option<GncFamily> {
        GncFamily::ALL.into_iter().find(|f| f.name() == name)
    }

    /// The kernel GNC ends on: GM(c) or TLS(c).
    pub fn target(self, c: Scale) -> Kernel {
        match self {
            GncFamily::GemanMcClure => Kernel::GemanMcClure(c),
            GncFamily::TruncatedLeastSquares => Kernel::TruncatedLeastSquares(c),
        }
    }

    /// The family a factor's kernel asks to be annealed in, and its c: GM
    /// and TLS, or one of their surrogates. `None` for every other kernel
    /// (those factors are left as they are).
    pub fn of(kernel: &Kernel) -> Option<(GncFamily, Scale)> {
        match *kernel {
            Kernel::GemanMcClure(c) | Kernel::GncGm { c, .. } => Some((GncFamily::GemanMcClure, c)),
            Kernel::TruncatedLeastSquares(c) | Kernel::GncTls { c, .. } => {
                Some((GncFamily::TruncatedLeastSquares, c))
            }
            _ => None,
        }
    }

    /// The surrogate `ρ_μ` as a kernel; `μ` must be a valid [`Scale`].
    pub fn surrogate(self, c: Scale, mu: f64) -> Result<Kernel, KernelError> {
        let mu = Scale::new(mu)?;
        Ok(match self {
            GncFamily::GemanMcClure => Kernel::GncGm { c, mu },
            GncFamily::TruncatedLeastSquares => Kernel::GncTls { c, mu },
        })
    }

    /// μ₀ from the largest squared residual `e²_max` at the least-squares
    /// start. `None` when there is nothing to anneal: a non-finite
    /// `e²_max`, or (TLS) every residual already within `c/√2`. GM's μ₀
    /// is at least 1 (a problem already inside GM's convex region starts
    /// on GM itself).
    pub fn initial_mu(self, c: Scale, e2_max: f64) -> Option<f64> {
        if !e2_max.is_finite() || e2_max < 0.0 {
            return None;
        }
        let c2 = c.0 * c.0;
        match self {
            GncFamily::GemanMcClure => Some((2.0 * e2_max / c2).clamp(1.0, GM_MU_MAX)),
            GncFamily::TruncatedLeastSquares => {
                let d = 2.0 * e2_max - c2;
                (d > 0.0).then(|| (c2 / d).clamp(1e-150, TLS_MU_MAX))
            }
        }
    }

    /// One annealing step: GM `μ ← max(1, μ/step)`, TLS `μ ← min(μ·step,
    /// TLS_MU_MAX)`. A `step` that is not a finite number > 1 counts as
    /// [`MU_STEP`].
    pub fn next_mu(self, mu: f64, step: f64) -> f64 {
        let step = if step.is_finite() && step > 1.0 {
            step
        } else {
            MU_STEP
        };
        match self {
            GncFamily::GemanMcClure => (mu / step).max(1.0),
            GncFamily::TruncatedLeastSquares => (mu * step).min(TLS_MU_MAX),
        }
    }

    /// True when μ has reached the end of the schedule: the surrogate is
    /// the target kernel.
    pub fn is_final(self, mu: f64) -> bool {
        match self {
            GncFamily::GemanMcClure => mu <= 1.0,
            GncFamily::TruncatedLeastSquares => mu >= TLS_MU_MAX,
        }
    }
}

/// GM surrogate: GM with `c² → μc²`, written so that `μc² = ∞` is L2 and
/// `e = ∞` gives the plateau `½μc²`.
pub(super) fn gm_rho(c: f64, mu: f64, e: f64) -> f64 {
    let m = c * c * mu; // μc²
    if !m.is_finite() {
        return 0.5 * e * e;
    }
    let q = e * e / m;
    if q <= 1.0 {
        0.5 * e * e / (1.0 + q)
    } else {
        0.5 * m / (1.0 + 1.0 / q)
    }
}

pub(super) fn gm_weight(c: f64, mu: f64, e: f64) -> f64 {
    let m = c * c * mu;
    if !m.is_finite() {
        return 1.0;
    }
    let q = e * e / m;
    let d = 1.0 + q;
    1.0 / (d * d)
}

/// TLS surrogate, the three bands of the module docs.
pub(super) fn tls_rho(c: f64, mu: f64, e: f64) -> f64 {
    let (c2, e2) = (c * c, e * e);
    if e2 <= mu / (mu + 1.0) * c2 {
        0.5 * e2
    } else if e2 >= (mu + 1.0) / mu * c2 {
        0.5 * c2
    } else {
        0.5 * (2.0 * c * e * (mu * (mu + 1.0)).sqrt() - mu * (c2 + e2))
    }
}

pub(super) fn tls_weight(c: f64, mu: f64, e: f64) -> f64 {
    let (c2, e2) = (c * c, e * e);
    if e2 <= mu / (mu + 1.0) * c2 {
        1.0
    } else if e2 >= (mu + 1.0) / mu * c2 {
        0.0
    } else {
        (c * (mu * (mu + 1.0)).sqrt() / e - mu).clamp(0.0, 1.0)
    }
}
