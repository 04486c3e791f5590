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
//!
//! **Sightings.** A point observation `e = Rᵢᵀ(ℓ − tᵢ) − z` has
//! `‖ℓ − tᵢ − Rᵢz‖ = ‖e‖`: SE-Sync's τ = 2 / tr(Ω⁻¹), the bound's
//! τ = λ_min(Ω) / 2. A range–bearing sighting (range r, bearing b) is the
//! point `z = r (cos b, sin b)`; with the errors `u = r̂ − r` and `β` of
//! range and bearing,
//!
//! ```text
//! ‖e‖² = u² + 2 r r̂ (1 − cos β) ≤ (1 + ε) u² + (1 + 1/ε) r² β²   (every ε > 0)
//! ```
//!
//! (`2ru(1 − cos β) ≤ εu² + r²(1 − cos β)²/ε`, `(1 − cos β)² ≤ 2(1 − cos β)`,
//! `1 − cos β ≤ β²/2`). With `Ω ⪰ α diag(1/σ_r², 1/σ_b²)` (α as above) and
//! the best ε = r²σ_b²/σ_r², τ = α / (2 (σ_r² + r² σ_b²)) keeps the chordal
//! term below `½ (u, β) Ω (u, β)ᵀ`. SE-Sync's weight for it is that of the
//! point's first-order covariance: `τ = 2 / (Σ_rr + r² Σ_bb)`, Σ = Ω⁻¹.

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

    /// τ for a point observed in a pose's frame with information `info`.
    pub fn point_weight(self, info: &Matrix2<f64>) -> Option<f64> {
        let tau = match self {
            Weighting::SeSync => 2.0 / info.try_inverse()?.trace(),
            Weighting::Bound => info.symmetric_eigenvalues().min() / 2.0,
        };
        (tau > 0.0 && tau.is_finite()).then_some(tau)
    }

    /// τ for a range–bearing sighting at range `range` with information
    /// `info` over (range, bearing) (module docs).
    pub fn range_bearing_weight(self, range: f64, info: &Matrix2<f64>) -> Option<f64> {
        let r2 = range * range;
        let tau = match self {
            Weighting::SeSync => {
                let cov = info.try_inverse()?;
                2.0 / (cov[(0, 0)] + r2 * cov[(1, 1)])
            }
            Weighting::Bound => {
                let (wr, wb) = (info[(0, 0)], info[(1, 1)]);
                if !(wr > 0.0 && wb > 0.0) {
                    return None;
                }
                let d = [wr.sqrt().recip(), wb.sqrt().recip()];
                let scaled = Matrix2::from_fn(|r, c| d[r] * info[(r, c)] * d[c]);
                let alpha = scaled.symmetric_eigenvalues().min().min(1.0);
                alpha / (2.0 * (1.0 / wr + r2 / wb))
            }
        };
        (tau > 0.0 && tau.is_finite()).then_some(tau)
    }
}
