//! Dynamic covariance scaling (Agarwal, Tipaldi, Spinello, Stachniss and
//! Burgard, ICRA 2013): switchable constraints with the switch solved in
//! closed form.
//!
//! Switchable constraints (Sünderhauf & Protzel) give a suspect factor a
//! switch variable `s ∈ [0, 1]` that multiplies its residual, and a prior
//! `Φ (1 − s)²` that makes switching off cost something. DCS eliminates the
//! switch: Agarwal et al. derive its optimal value from the factor's own
//! error,
//!
//! ```text
//! s(e) = min(1, 2Φ / (Φ + e²)),
//! ```
//!
//! and scale the residual by it, `r̃ ← s r̃`, so the factor enters the normal
//! equations as `s² JᵀJ` and `s² Jᵀr̃`. That *is* an IRLS weight: `w = s²`.
//!
//! **The kernel whose IRLS weight is s².** For IRLS with `w` to solve DCS's
//! weighted normal equations, and for `J = Σ ρ(e)` to be the cost those
//! equations descend, `ρ` must satisfy `ρ′(e) = e·w(e) = e·s(e)²`:
//!
//! ```text
//! e² ≤ Φ:  s = 1,                 ρ′ = e,                 ρ = ½e²
//! e² > Φ:  s = 2Φ/(Φ + e²),       ρ′ = 4Φ²e/(Φ + e²)²,    ρ = 3Φ/2 − 2Φ²/(Φ + e²)
//! ```
//!
//! The constant `3Φ/2` makes ρ continuous at `e² = Φ` (both sides give
//! `Φ/2`), and ρ′ is continuous there too (both `√Φ`); ρ rises to `3Φ/2`
//! as `e → ∞` (MacTavish & Barfoot, CRV 2015, list the same ρ). Beyond the
//! kink `w = 4·c⁴/(c² + e²)²` with `c² = Φ`: four times Geman–McClure's
//! weight, capped at 1 — DCS is a clipped, redescending Geman–McClure.
//!
//! Note what ρ is *not*: the scaled squared residual `½ s² e²` (g2o's
//! `RobustKernelDCS` returns that as the cost) falls back to 0 at large e,
//! and its derivative is not `e·s²`, so it is not the cost that IRLS with
//! `w = s²` minimizes.
//!
//! The parameter is Φ itself, in σ² (the kink is at `e = √Φ`), as the
//! paper states it; Φ = 1 is its usual value.
//!
//! ```
//! use springs_solver::kernels::{dcs_scaling, Kernel};
//! let dcs = Kernel::dcs(1.0).unwrap();
//! let s = dcs_scaling(1.0, 30.0); // 2/901
//! assert!((dcs.weight(30.0) - s * s).abs() < 1e-18);
//! assert_eq!(dcs.weight(0.5), 1.0); // inside the kink: plain least squares
//! ```

/// The switch value `s(e) = min(1, 2Φ/(Φ + e²))` for `Φ > 0`.
pub fn dcs_scaling(phi: f64, e: f64) -> f64 {
    let e2 = e * e;
    if e2 <= phi {
        1.0
    } else {
        // e² = ∞ gives 0, as the limit does.
        (2.0 * phi / (phi + e2)).min(1.0)
    }
}

/// ρ(e) for DCS with parameter Φ.
pub(super) fn rho(phi: f64, e: f64) -> f64 {
    let e2 = e * e;
    if e2 <= phi {
        0.5 * e2
    } else {
        1.5 * phi - 2.0 * phi * phi / (phi + e2)
    }
}

/// w(e) = s(e)².
pub(super) fn weight(phi: f64, e: f64) -> f64 {
    let s = dcs_scaling(phi, e);
    s * s
}
