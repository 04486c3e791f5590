//! Per-edge weights (κ, τ) of the chordal objective from a between factor's
//! information matrix Ω (our order: x, y, θ).
//!
//! **SE-Sync's** ([`Weighting::SeSync`]), as its g2o reader converts a 2-D
//! edge: `κ = Ω_θθ` and `τ = 2 / tr(Ω_tt⁻¹)`, where `Ω_tt` is the 2×2
//! translation block of Ω (its inverse, not the marginal covariance).
//!
//! **The lower bound** ([`Weighting::Bound`]): weights under which every
//! edge's chordal term is at most its geodesic term `½ rᵀ Ω r`, so the
//! chordal optimum (and the certificate's dual bound below it) bounds our
//! own cost's global minimum from below. Write one edge's error as
//! `E = z⁻¹ xᵢ⁻¹ xⱼ = (R_E, t_E)` with angle θ ∈ (−π, π]; then
//! `r = Log(E) = (u, θ)` with `t_E = V(θ) u`, and
//!
//! ```text
//! ‖Rⱼ − Rᵢ R̃‖²_F = ‖R_E − I‖²_F = 8 sin²(θ/2) ≤ 2 θ²
//! ‖tⱼ − tᵢ − Rᵢ t̃‖² = ‖t_E‖² = ‖V(θ) u‖² = sinc²(θ/2) ‖u‖² ≤ ‖u‖²
//! ```
//!
//! (`VᵀV = (2 − 2 cos θ)/θ² I`; the frame change is a rotation, so norms
//! keep). Hence `κ‖Rⱼ − RᵢR̃‖² + τ‖tⱼ − tᵢ − Rᵢt̃‖² ≤ ½ (u, θ)ᵀ D (u, θ)`
//! with `D = diag(2τ, 2τ, 4κ)`, and the chordal term is below the geodesic
//! one whenever `D ⪯ Ω`. We take `D = α D₀`, `D₀ = diag(λ_min(Ω_tt),
//! λ_min(Ω_tt), Ω_θθ)`, `α = min(1, λ_min(D₀^{-½} Ω D₀^{-½}))`: for a
//! block-diagonal Ω with isotropic translations (M3500, city10000) α = 1,
//! `τ = ω_t / 2`, `κ = Ω_θθ / 4`, and chordal and geodesic terms agree to
//! second order in the error.

use nalgebra::{Matrix2, Matrix3};

/// Which weights turn the file's information into (κ, τ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weighting {
    /// SE-Sync's conversion: its objective values are comparable.
    SeSync,
    /// Chordal ≤ geodesic on every edge: the certificate bounds our cost.
    Bound,
}

impl Weighting {
    pub fn name(self) -> &'static str {
        match self {
            Weighting::SeSync => "sesync",
            Weighting::Bound => "bound",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "sesync" => Some(Weighting::SeSync),
            "bound" => Some(Weighting::Bound),
            _ => None,
        }
    }

    /// `(κ, τ)` for an edge with information `info`; `None` when Ω is not
    /// positive definite (a validated noise model always is).
    pub fn weights(self, info: &Matrix3<f64>) -> Option<(f64, f64)> {
        let tt = Matrix2::new(info[(0, 0)], info[(0, 1)], info[(1, 0)], info[(1, 1)]);
        let w = match self {
            Weighting::SeSync => {
                let cov = tt.try_inverse()?;
                (info[(2, 2)], 2.0 / cov.trace())
            }
            Weighting::Bound => {
                let wt = tt.symmetric_eigenvalues().min();
                let wr = info[(2, 2)];
                if !(wt > 0.0 && wr > 0.0) {
                    return None;
                }
                let d = [wt.sqrt().recip(), wt.sqrt().recip(), wr.sqrt().recip()];
                let scaled = Matrix3::from_fn(|r, c| d[r] * info[(r, c)] * d[c]);
                let alpha = scaled.symmetric_eigenvalues().min().min(1.0);
                if alpha <= 0.0 {
                    return None;
                }
                (alpha * wr / 4.0, alpha * wt / 2.0)
            }
        };
        (w.0 > 0.0 && w.1 > 0.0 && w.0.is_finite() && w.1.is_finite()).then_some(w)
    }
}
