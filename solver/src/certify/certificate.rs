//! The Lagrange multipliers, the certificate matrix `S = M − diag(0, Λ)`
//! and its test `S + ηD ≻ 0` by sparse Cholesky; when it fails, S's most
//! negative eigenpair, the way out of the local minimum.

use nalgebra::Matrix2;

use super::lanczos::largest_eigenpair;
use super::system::SparseSystem;
use super::{CertifyError, ChordalProblem};
use crate::geometry::Se2;

/// η relative to the largest diagonal entry of M. Certification proves
/// `λ_min(S) > −η` on the rotations, which costs `2nη` of the dual bound;
/// it must stay well above the pivot tolerance (1e-13 of the diagonal) and
/// the multipliers' error at the refined critical point.
pub const ETA_RELATIVE: f64 = 1e-9;

/// `Λᵢ = sym(Rᵢᵀ (XM)_{Rᵢ})`, from `(XM) = ½ ∂F/∂X` summed edge by edge:
/// `∂F/∂Rⱼ += 2κ E + 2τ e bᵀ`, `∂F/∂Rᵢ −= 2κ E R̃ᵀ + 2τ e t̃ᵀ` with
/// `E = Rⱼ − RᵢR̃`, `e = tⱼ + Rⱼb − tᵢ − Rᵢt̃`. Also returns `max ‖(XM)_{tᵢ}‖`,
/// zero at a critical point.
pub fn multipliers(problem: &ChordalProblem, poses: &[Se2]) -> (Vec<Matrix2<f64>>, f64) {
    let n = problem.poses;
    let mut grad_r = vec![Matrix2::zeros(); n];
    let mut grad_t = vec![nalgebra::Vector2::zeros(); n];
    for e in &problem.edges {
        let (xi, xj) = (&poses[e.i], &poses[e.j]);
        let (ri, rj) = (xi.rotation().matrix(), xj.rotation().matrix());
        let rt = e.rotation_matrix();
        let big_e = rj - ri * rt;
        let small_e = xj.translation() + rj * e.offset - xi.translation() - ri * e.translation;
        grad_r[e.j] += e.kappa * big_e + e.tau * small_e * e.offset.transpose();
        grad_r[e.i] -=
            e.kappa * big_e * rt.transpose() + e.tau * small_e * e.translation.transpose();
        grad_t[e.j] += e.tau * small_e;
        grad_t[e.i] -= e.tau * small_e;
    }
    let lambda = poses
        .iter()
        .zip(&grad_r)
        .map(|(x, g)| {
            let m = x.rotation().matrix().transpose() * g;
            0.5 * (m + m.transpose())
        })
        .collect();
    let t = grad_t.iter().map(|g| g.norm()).fold(0.0, f64::max);
    (lambda, t)
}

/// Writes `S = M − diag(0, Λ)` into `system`. Scalar `3p` is pose p's
/// translation column of X, `3p + 1`, `3p + 2` its rotation's columns.
pub(crate) fn assemble(
    problem: &ChordalProblem,
    lambda: &[Matrix2<f64>],
    system: &mut SparseSystem,
) {
    system.clear();
    for (k, e) in problem.edges.iter().enumerate() {
        let rt = e.rotation_matrix();
        let mut h = [[0.0; 6]; 6];
        // κ A Aᵀ with X A = Rⱼ − Rᵢ R̃: rows of A at Rᵢ's columns −R̃, at Rⱼ's I.
        for p in 0..2 {
            h[1 + p][1 + p] += e.kappa;
            h[4 + p][4 + p] += e.kappa;
            for q in 0..2 {
                h[1 + p][4 + q] -= e.kappa * rt[(p, q)];
                h[4 + q][1 + p] -= e.kappa * rt[(p, q)];
            }
        }
        // τ a aᵀ with X a = tⱼ + Rⱼ b − tᵢ − Rᵢ t̃.
        let a = [
            -1.0,
            -e.translation.x,
            -e.translation.y,
            1.0,
            e.offset.x,
            e.offset.y,
        ];
        for r in 0..6 {
            for c in 0..6 {
                h[r][c] += e.tau * a[r] * a[c];
            }
        }
        system.add_pair(k, &h);
    }
    for (p, l) in lambda.iter().enumerate() {
        for r in 0..2 {
            for c in r..2 {
                system.add(3 * p + 1 + r, 3 * p + 1 + c, -l[(r, c)]);
            }
        }
    }
}

/// Adds `σ` on every rotation scalar and `anchor` on pose 0's translation
/// (removing the translation gauge, S's only null direction there).
fn shift(system: &mut SparseSystem, n: usize, sigma: f64, anchor: f64) {
    for p in 0..n {
        system.add_diagonal(3 * p + 1, sigma);
        system.add_diagonal(3 * p + 2, sigma);
    }
    system.add_diagonal(0, anchor);
}

/// The verdict on S: `Ok(())` when `S + ηD` factors, else S's most
/// negative eigenvalue and its eigenvector.
pub(crate) enum Outcome {
    Certified,
    Refused {
        eigenvalue: f64,
        direction: Vec<f64>,
    },
}

/// Tests `S + ηD ≻ 0` (S already in `system`) and, on failure, finds the
/// smallest σ of the sequence η·4ᵏ with `S + σD ≻ 0` and runs Lanczos on
/// `(S + σD)⁻¹` restricted to the rotations.
pub(crate) fn test(system: &mut SparseSystem, n: usize, eta: f64) -> Result<Outcome, CertifyError> {
    let anchor = system.max_diagonal().max(1.0);
    let scale = anchor;
    let saved = system.values.clone();
    shift(system, n, eta, anchor);
    if system.factorize().is_ok() {
        return Ok(Outcome::Certified);
    }
    let mut sigma = eta;
    loop {
        sigma *= 4.0;
        if sigma > 1e3 * scale {
            return Err(CertifyError::NonFinite {
                what: "the certificate's spectrum",
            });
        }
        system.values.copy_from_slice(&saved);
        shift(system, n, sigma, anchor);
        if system.factorize().is_ok() {
            break;
        }
    }
    let dim = system.dim();
    let mut rhs = vec![0.0; dim];
    let (mu, v) = largest_eigenpair(2 * n, 60, 8, |x, out| {
        rhs.iter_mut().for_each(|r| *r = 0.0);
        for p in 0..n {
            rhs[3 * p + 1] = x[2 * p];
            rhs[3 * p + 2] = x[2 * p + 1];
        }
        system.solve_in_place(&mut rhs);
        for p in 0..n {
            out[2 * p] = rhs[3 * p + 1];
            out[2 * p + 1] = rhs[3 * p + 2];
        }
    });
    // The full direction: the rotations' eigenvector with the translations
    // that minimise over it (the Schur complement's back-substitution).
    let mut direction = vec![0.0; dim];
    for p in 0..n {
        direction[3 * p + 1] = v[2 * p];
        direction[3 * p + 2] = v[2 * p + 1];
    }
    system.solve_in_place(&mut direction);
    direction.iter_mut().for_each(|d| *d /= mu);
    system.values.copy_from_slice(&saved);
    Ok(Outcome::Refused {
        eigenvalue: 1.0 / mu - sigma,
        direction,
    })
}
