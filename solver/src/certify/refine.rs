//! Refinement to a critical point of the chordal objective on SE(2)ⁿ:
//! Newton's method with Levenberg–Marquardt damping on the residuals
//! `√(2κ) (Rⱼe₁ − RᵢR̃e₁)` (the Frobenius norm of a difference of 2-D
//! rotations is √2 times that of its first column) and
//! `√τ (tⱼ + Rⱼb − tᵢ − Rᵢt̃)` (b ≠ 0 for a pair of sightings), over `tᵢ ← tᵢ + δt`, `θᵢ ← θᵢ + δθ`. The
//! Hessian is Gauss–Newton's JᵀJ plus `Σ r ∂²r`, which in this chart
//! touches only the θθ diagonal (each residual is linear in t and a
//! rotation in θ): exact Newton at no extra cost, quadratic convergence
//! (city10000: 4 iterations where Gauss–Newton takes 17, its rate 0.25).
//!
//! F is invariant under a global rigid motion, so JᵀJ has a 3-dimensional
//! null space; a penalty on pose 0's step fixes the gauge (the quadratic
//! model is invariant along the gauge, so its minimizer is the anchored one).

use nalgebra::Vector2;

use super::system::SparseSystem;
use super::{CertifyError, ChordalProblem, Edge};
use crate::geometry::{LieGroup, Se2, So2};

/// Where the refinement stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct Refinement {
    pub poses: Vec<Se2>,
    pub cost: f64,
    pub iterations: usize,
    /// `‖∇F‖∞` at the last linearization (before the last step).
    pub gradient: f64,
}

/// One edge's 4 residuals and their 4×6 Jacobian over (tᵢ, θᵢ, tⱼ, θⱼ).
#[inline(always)]
fn linearize(e: &Edge, xi: &Se2, xj: &Se2) -> ([f64; 4], [[f64; 6]; 4]) {
    let (ci, si) = (xi.rotation().cos(), xi.rotation().sin());
    let (cj, sj) = (xj.rotation().cos(), xj.rotation().sin());
    let [c, s] = e.rotation;
    let (cp, sp) = (ci * c - si * s, si * c + ci * s);
    let (a, b) = (e.translation.x, e.translation.y);
    let (wr, wt) = ((2.0 * e.kappa).sqrt(), e.tau.sqrt());
    let (rx, ry) = (ci * a - si * b, si * a + ci * b);
    // Rⱼ b, the lever of a pair of sightings (zero for a pose edge).
    let (qx, qy) = lever(e, cj, sj);
    let r = [
        wr * (cj - cp),
        wr * (sj - sp),
        wt * (xj.x() + qx - xi.x() - rx),
        wt * (xj.y() + qy - xi.y() - ry),
    ];
    let j = [
        [0.0, 0.0, wr * sp, 0.0, 0.0, -wr * sj],
        [0.0, 0.0, -wr * cp, 0.0, 0.0, wr * cj],
        [-wt, 0.0, wt * ry, wt, 0.0, -wt * qy],
        [0.0, -wt, -wt * rx, 0.0, wt, wt * qx],
    ];
    (r, j)
}

/// `Rⱼ b` for pose j's rotation (cos, sin).
#[inline(always)]
fn lever(e: &Edge, cj: f64, sj: f64) -> (f64, f64) {
    let (p, q) = (e.offset.x, e.offset.y);
    (cj * p - sj * q, sj * p + cj * q)
}

/// Assembles the Hessian into `system` and Jᵀr into `g`; returns F.
#[allow(clippy::needless_range_loop)] // index loops over 4×6 and 6×6 arrays
fn assemble(
    problem: &ChordalProblem,
    poses: &[Se2],
    system: &mut SparseSystem,
    g: &mut [f64],
) -> f64 {
    system.clear();
    g.iter_mut().for_each(|v| *v = 0.0);
    let mut cost = 0.0;
    for (k, e) in problem.edges.iter().enumerate() {
        let (r, j) = linearize(e, &poses[e.i], &poses[e.j]);
        let mut h = [[0.0; 6]; 6];
        for a in 0..6 {
            for b in a..6 {
                let v =
                    j[0][a] * j[0][b] + j[1][a] * j[1][b] + j[2][a] * j[2][b] + j[3][a] * j[3][b];
                h[a][b] = v;
                h[b][a] = v;
            }
        }
        // Σ r ∂²r: ∂²(Rφ e₁)/∂θᵢ² = −Rφ e₁, ∂²(Rᵢ t̃)/∂θᵢ² = −Rᵢ t̃.
        let [wr, wt] = [(2.0 * e.kappa).sqrt(), e.tau.sqrt()];
        let [ci, si] = [poses[e.i].rotation().cos(), poses[e.i].rotation().sin()];
        let [cj, sj] = [poses[e.j].rotation().cos(), poses[e.j].rotation().sin()];
        let [c, s] = e.rotation;
        let (cp, sp) = (ci * c - si * s, si * c + ci * s);
        let (a, b) = (e.translation.x, e.translation.y);
        let (rx, ry) = (ci * a - si * b, si * a + ci * b);
        // ∂²(Rⱼ b)/∂θⱼ² = −Rⱼ b.
        let (qx, qy) = lever(e, cj, sj);
        h[2][2] += wr * (r[0] * cp + r[1] * sp) + wt * (r[2] * rx + r[3] * ry);
        h[5][5] -= wr * (r[0] * cj + r[1] * sj) + wt * (r[2] * qx + r[3] * qy);
        system.add_pair(k, &h);
        for a in 0..6 {
            let v = j[0][a] * r[0] + j[1][a] * r[1] + j[2][a] * r[2] + j[3][a] * r[3];
            let at = if a < 3 { 3 * e.i + a } else { 3 * e.j + a - 3 };
            g[at] += v;
        }
        cost += r.iter().map(|x| x * x).sum::<f64>();
    }
    cost + problem.constant
}

fn retract(poses: &[Se2], delta: &[f64], out: &mut Vec<Se2>) {
    out.clear();
    out.extend(poses.iter().enumerate().map(|(p, x)| {
        let d = &delta[3 * p..3 * p + 3];
        Se2::from_parts(
            x.translation() + Vector2::new(d[0], d[1]),
            x.rotation().compose(&So2::from_angle(d[2])),
        )
    }));
}

/// `‖∇F‖∞` relative to the largest diagonal entry of the Hessian below
/// which a refinement converged in F stops (well under the certificate's
/// η, [`ETA_RELATIVE`](super::ETA_RELATIVE)).
const POLISH_GRADIENT: f64 = 1e-12;

/// Levenberg–Marquardt on F from `initial` until the predicted decrease
/// is below `1e-15 F` (or `max_iterations`).
pub fn refine(
    problem: &ChordalProblem,
    initial: &[Se2],
    max_iterations: usize,
) -> Result<Refinement, CertifyError> {
    let mut system = SparseSystem::new(problem.poses, problem.pairs())?;
    refine_with(problem, initial, max_iterations, &mut system)
}

/// [`refine`] in a system with the problem's pattern (the certificate
/// reuses it: one ordering and one symbolic analysis for both).
pub(crate) fn refine_with(
    problem: &ChordalProblem,
    initial: &[Se2],
    max_iterations: usize,
    system: &mut SparseSystem,
) -> Result<Refinement, CertifyError> {
    let n = problem.poses;
    let dim = system.dim();
    let mut hd = vec![0.0; dim];
    let mut diag = vec![0.0; dim];
    let (mut g, mut delta) = (vec![0.0; dim], vec![0.0; dim]);
    let mut poses = initial.to_vec();
    let mut trial = Vec::with_capacity(n);
    let mut lambda = 1e-9;
    let mut polished = 0;
    let mut iterations = 0;
    let mut gradient = f64::INFINITY;
    let mut cost = problem.cost(&poses);
    if !cost.is_finite() {
        return Err(CertifyError::NonFinite {
            what: "the chordal cost at the estimate",
        });
    }
    'outer: while iterations < max_iterations {
        iterations += 1;
        cost = assemble(problem, &poses, system, &mut g);
        gradient = g.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        diag.iter_mut()
            .enumerate()
            .for_each(|(s, d)| *d = system.diagonal(s));
        let anchor = system.max_diagonal().max(1.0);
        // A polishing step has brought the gradient under its bar: the
        // next factorization would only confirm convergence.
        if polished > 0 && gradient <= POLISH_GRADIENT * anchor {
            break 'outer;
        }
        loop {
            // Damp by λ·diag (and anchor pose 0), solve, undo the damping.
            for (s, &d) in diag.iter().enumerate() {
                let extra = lambda * d.abs().max(1e-9 * anchor) + if s < 3 { anchor } else { 0.0 };
                system.add_diagonal(s, extra);
            }
            let factored = system.factorize();
            for (s, &d) in diag.iter().enumerate() {
                let extra = lambda * d.abs().max(1e-9 * anchor) + if s < 3 { anchor } else { 0.0 };
                system.add_diagonal(s, -extra);
            }
            if factored.is_ok() {
                delta.iter_mut().zip(&g).for_each(|(d, gi)| *d = -gi);
                system.solve_in_place(&mut delta);
                // The model's decrease, −2gᵀδ − δᵀHδ.
                system.multiply(&delta, &mut hd);
                let predicted: f64 = delta
                    .iter()
                    .zip(&g)
                    .zip(&hd)
                    .map(|((d, gi), h)| -2.0 * gi * d - d * h)
                    .sum();
                // F has converged to its last bits; the gradient, which the
                // multipliers are made of, may not have: polish with a few
                // Newton steps that leave F within rounding.
                let converged = predicted.is_nan() || predicted <= 1e-15 * cost;
                let polish = converged && gradient > POLISH_GRADIENT * anchor && polished < 3;
                if converged && !polish {
                    break 'outer;
                }
                retract(&poses, &delta, &mut trial);
                let new_cost = problem.cost(&trial);
                let slack = if polish { 1e-13 * cost } else { 0.0 };
                polished += usize::from(polish);
                if new_cost < cost + slack {
                    std::mem::swap(&mut poses, &mut trial);
                    cost = new_cost;
                    lambda = (lambda / 10.0).max(1e-15);
                    continue 'outer;
                }
            }
            lambda *= 10.0;
            if lambda > 1e8 {
                break 'outer;
            }
        }
    }
    if !cost.is_finite() {
        return Err(CertifyError::NonFinite {
            what: "the chordal cost after refinement",
        });
    }
    Ok(Refinement {
        poses,
        cost,
        iterations,
        gradient,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_jacobian_matches_finite_differences_with_and_without_a_lever() {
        let xi = Se2::new(0.3, -0.7, 0.9);
        let xj = Se2::new(1.4, 0.2, -2.1);
        for offset in [Vector2::zeros(), Vector2::new(0.8, -1.3)] {
            let e = Edge {
                i: 0,
                j: 1,
                rotation: [0.6_f64.cos(), 0.6_f64.sin()],
                translation: Vector2::new(1.1, 0.4),
                offset,
                kappa: 3.0,
                tau: 7.0,
            };
            let (_, j) = linearize(&e, &xi, &xj);
            let h = 1e-6;
            for c in 0..6 {
                let mut d = [0.0; 6];
                d[c] = h;
                let mut plus = Vec::new();
                let mut minus = Vec::new();
                retract(&[xi, xj], &d, &mut plus);
                retract(&[xi, xj], &d.map(|v| -v), &mut minus);
                let (rp, _) = linearize(&e, &plus[0], &plus[1]);
                let (rm, _) = linearize(&e, &minus[0], &minus[1]);
                for r in 0..4 {
                    let fd = (rp[r] - rm[r]) / (2.0 * h);
                    assert!(
                        (fd - j[r][c]).abs() <= 1e-7 * (1.0 + fd.abs()),
                        "offset {offset:?}: ∂r{r}/∂x{c} analytic {} vs {fd}",
                        j[r][c]
                    );
                }
            }
        }
    }
}
