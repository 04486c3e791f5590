//! k-sigma ellipses from a 2×2 position covariance.
//!
//! For Σ = [[a, b], [b, c]] the eigenvalues are
//!
//! ```text
//! λ₁,₂ = (a + c)/2 ± √(((a − c)/2)² + b²),   φ = ½·atan2(2b, a − c)
//! ```
//!
//! and the k-sigma ellipse `{p : (p − μ)ᵀ Σ⁻¹ (p − μ) = k²}` has semi-axes
//! k√λ₁ along φ and k√λ₂ across it. A 2-D Gaussian puts
//! 1 − exp(−k²/2) of its mass inside: 39% at k = 1, 86% at k = 2, 99% at k = 3.
//!
//! ```
//! use springs_widgets::canvas::Covariance2;
//! let s = Covariance2::new([[4.0, 0.0], [0.0, 1.0]]).unwrap();
//! let (major, minor, angle) = s.axes(1.0);
//! assert_eq!((major, minor, angle), (2.0, 1.0, 0.0));
//! assert!(Covariance2::new([[1.0, 2.0], [2.0, 1.0]]).is_none()); // not PSD
//! ```

use tiny_skia::{Path, PathBuilder, Transform};

use super::ViewTransform;

/// A symmetric positive semi-definite 2×2 covariance in m².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Covariance2 {
    xx: f64,
    xy: f64,
    yy: f64,
}

impl Covariance2 {
    /// `None` unless the matrix is finite, symmetric (to 1e-9 relative) and
    /// positive semi-definite (to rounding).
    pub fn new(m: [[f64; 2]; 2]) -> Option<Self> {
        let [[xx, xy], [yx, yy]] = m;
        if ![xx, xy, yx, yy].iter().all(|v| v.is_finite()) {
            return None;
        }
        let scale = xx.abs().max(yy.abs()).max(xy.abs()).max(f64::MIN_POSITIVE);
        if (xy - yx).abs() > 1e-9 * scale {
            return None;
        }
        let xy = 0.5 * (xy + yx);
        let tol = 1e-12 * scale;
        if xx < -tol || yy < -tol || xx * yy - xy * xy < -tol * scale {
            return None;
        }
        Some(Covariance2 { xx, xy, yy })
    }

    pub fn matrix(&self) -> [[f64; 2]; 2] {
        [[self.xx, self.xy], [self.xy, self.yy]]
    }

    /// Semi-axes (major, minor) of the k-sigma ellipse in metres, and the
    /// major axis' angle from +x (radians, counter-clockwise).
    pub fn axes(&self, k: f64) -> (f64, f64, f64) {
        let mean = 0.5 * (self.xx + self.yy);
        let half = 0.5 * (self.xx - self.yy);
        let root = libm::sqrt(half * half + self.xy * self.xy);
        let (l1, l2) = ((mean + root).max(0.0), (mean - root).max(0.0));
        let angle = if root > 0.0 {
            0.5 * libm::atan2(2.0 * self.xy, self.xx - self.yy)
        } else {
            0.0
        };
        let k = if k.is_finite() { k.abs() } else { 0.0 };
        (k * libm::sqrt(l1), k * libm::sqrt(l2), angle)
    }
}

/// A pose's position covariance from its body frame to the world frame:
/// `R(θ) Σ R(θ)ᵀ`. Under the right perturbation `x ⊞ τ = x·exp(τ)` a pose
/// marginal's translation block is expressed along the robot's own axes; the
/// ellipse must be drawn along the world's.
///
/// ```
/// use springs_widgets::canvas::body_to_world;
/// // 1 m² along the robot's x, heading north: 1 m² along the world's y.
/// let w = body_to_world([[1.0, 0.0], [0.0, 0.0]], std::f64::consts::FRAC_PI_2);
/// assert!(w[0][0].abs() < 1e-15 && (w[1][1] - 1.0).abs() < 1e-15);
/// ```
pub fn body_to_world(body: [[f64; 2]; 2], heading: f64) -> [[f64; 2]; 2] {
    let (c, s) = (libm::cos(heading), libm::sin(heading));
    let r = [[c, -s], [s, c]];
    let mut rs = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            rs[i][j] = r[i][0] * body[0][j] + r[i][1] * body[1][j];
        }
    }
    let mut out = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            out[i][j] = rs[i][0] * r[j][0] + rs[i][1] * r[j][1];
        }
    }
    out
}

/// The k-sigma ellipse of `cov` around world point `center`, as a path in
/// CSS pixels under `view`. Its axes are at least `min_px` CSS pixels so a
/// nearly certain variable still shows a dot-sized ring. `None` if the
/// ellipse would not be finite.
pub fn ellipse_path(
    view: &ViewTransform,
    center: [f64; 2],
    cov: &Covariance2,
    k: f64,
    min_px: f32,
) -> Option<Path> {
    let (major, minor, angle) = cov.axes(k);
    let s = view.scale();
    let floor = f64::from(min_px.max(0.0));
    let (a, b) = ((major * s).max(floor), (minor * s).max(floor));
    let (c, sn) = (libm::cos(angle), libm::sin(angle));
    let (cx, cy) = view.to_css(center);
    // Unit circle u ↦ centre + diag(1, −1)·R(φ)·diag(a, b)·u, in CSS pixels:
    // the y flip is why the rotation's lower row changes sign.
    let ts = Transform::from_row(
        (a * c) as f32,
        (-a * sn) as f32,
        (-b * sn) as f32,
        (-b * c) as f32,
        cx,
        cy,
    );
    let unit = PathBuilder::from_circle(0.0, 0.0, 1.0)?;
    let path = unit.transform(ts)?;
    let bounds = path.bounds();
    (bounds.width().is_finite() && bounds.height().is_finite()).then_some(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::{Area, Bounds};

    #[test]
    fn axes_of_a_rotated_covariance() {
        // Σ = R(45°) diag(4, 1) R(45°)ᵀ = [[2.5, 1.5], [1.5, 2.5]].
        let s = Covariance2::new([[2.5, 1.5], [1.5, 2.5]]).unwrap();
        let (a, b, phi) = s.axes(2.0);
        assert!((a - 4.0).abs() < 1e-12 && (b - 2.0).abs() < 1e-12);
        assert!((phi - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }

    #[test]
    fn bad_covariances_are_refused() {
        assert!(Covariance2::new([[f64::NAN, 0.0], [0.0, 1.0]]).is_none());
        assert!(Covariance2::new([[1.0, 0.5], [0.4, 1.0]]).is_none());
        assert!(Covariance2::new([[-1.0, 0.0], [0.0, 1.0]]).is_none());
        assert!(Covariance2::new([[0.0, 0.0], [0.0, 0.0]]).is_some());
    }

    #[test]
    fn ellipse_path_spans_its_axes_on_screen() {
        let world = Bounds::new([-10.0, -10.0], [10.0, 10.0]).unwrap();
        let view = ViewTransform::fit(world, Area::new(0.0, 0.0, 200.0, 200.0), 0.0);
        let cov = Covariance2::new([[4.0, 0.0], [0.0, 1.0]]).unwrap();
        let p = ellipse_path(&view, [0.0, 0.0], &cov, 1.0, 0.0).unwrap();
        let b = p.bounds();
        // 2 m × 1 m semi-axes at 10 px/m: 40 × 20 px.
        assert!((b.width() - 40.0).abs() < 1e-3, "{}", b.width());
        assert!((b.height() - 20.0).abs() < 1e-3, "{}", b.height());
    }
}
