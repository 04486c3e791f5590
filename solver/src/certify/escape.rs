//! The step out of a local minimum the certificate refused: one rung of
//! SE-Sync's Riemannian staircase. The eigenvector v of S's negative
//! eigenvalue becomes a third row, `X₊ = [X̂; α vᵀ]` (rotations projected
//! back to St(3,2), 3×2 with orthonormal columns), a direction in which F
//! falls at second order; Levenberg–Marquardt refines F over
//! `(tᵢ ∈ ℝ³, Yᵢ ∈ St(3,2))`, `Yᵢ ← Exp(ω)Yᵢ`, and the result is rounded
//! to SE(2): the top two left singular vectors U of `[Y₁ … Yₙ]` give
//! `Uᵀ Yᵢ`, `Uᵀ tᵢ`, a reflection when most blocks have negative
//! determinant, then each block's nearest rotation. A last refinement in
//! SE(2) ends at a critical point, which a new certificate can judge.

use nalgebra::{Matrix2, Matrix3, Matrix3x2, Rotation3, SymmetricEigen, Vector3};

use super::refine::refine;
use super::system::SparseSystem;
use super::{Certificate, CertifyError, ChordalProblem, REFINE_ITERATIONS};
use crate::geometry::{atan2, Se2};

/// Where the escape went.
#[derive(Clone, Debug, PartialEq)]
pub struct Escape {
    /// α of the lift (the largest of 1, ½, ¼, … that lowered F).
    pub step: f64,
    /// F after refining in rank 3.
    pub lifted_cost: f64,
    /// The rounded and refined SE(2) estimate, and F there.
    pub poses: Vec<Se2>,
    pub cost: f64,
}

struct Lifted {
    t: Vec<Vector3<f64>>,
    y: Vec<Matrix3x2<f64>>,
}

fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

fn stiefel(m: &Matrix3x2<f64>) -> Matrix3x2<f64> {
    // Y (YᵀY)^{-½}, the nearest matrix with orthonormal columns.
    let g = m.transpose() * m;
    let eig = SymmetricEigen::new(g);
    let inv_sqrt = eig.eigenvectors
        * Matrix2::from_diagonal(&eig.eigenvalues.map(|l| 1.0 / l.max(1e-300).sqrt()))
        * eig.eigenvectors.transpose();
    m * inv_sqrt
}

fn lifted_cost(problem: &ChordalProblem, x: &Lifted) -> f64 {
    problem
        .edges
        .iter()
        .map(|e| {
            let (yi, yj) = (&x.y[e.i], &x.y[e.j]);
            let rot = (yj - yi * e.rotation_matrix()).norm_squared();
            let tr = (x.t[e.j] + yj * e.offset - x.t[e.i] - yi * e.translation).norm_squared();
            e.kappa * rot + e.tau * tr
        })
        .sum::<f64>()
        + problem.constant
}

/// Takes the escape step from a refused certificate (`None` when it was
/// certified, or when no step along the direction lowers F).
pub fn escape(
    problem: &ChordalProblem,
    certificate: &Certificate,
) -> Result<Option<Escape>, CertifyError> {
    let Some((_, direction)) = &certificate.escape else {
        return Ok(None);
    };
    let n = problem.poses;
    let scale = (0..n)
        .map(|p| (direction[3 * p + 1].powi(2) + direction[3 * p + 2].powi(2)).sqrt())
        .fold(0.0, f64::max);
    if scale.is_nan() || scale <= 0.0 {
        return Ok(None);
    }
    let base = certificate.objective;
    let lift = |alpha: f64| -> Lifted {
        let a = alpha / scale;
        let mut t = Vec::with_capacity(n);
        let mut y = Vec::with_capacity(n);
        for (p, x) in certificate.poses.iter().enumerate() {
            t.push(Vector3::new(x.x(), x.y(), a * direction[3 * p]));
            let r = x.rotation().matrix();
            let m = Matrix3x2::new(
                r[(0, 0)],
                r[(0, 1)],
                r[(1, 0)],
                r[(1, 1)],
                a * direction[3 * p + 1],
                a * direction[3 * p + 2],
            );
            y.push(stiefel(&m));
        }
        Lifted { t, y }
    };
    let mut alpha = 1.0;
    let mut start = None;
    while alpha > 1e-6 {
        let x = lift(alpha);
        if lifted_cost(problem, &x) < base {
            start = Some(x);
            break;
        }
        alpha /= 2.0;
    }
    let Some(x) = start else { return Ok(None) };
    let (x, lifted) = refine_lifted(problem, x, 200)?;
    let rounded = round(&x);
    let refined = refine(problem, &rounded, REFINE_ITERATIONS)?;
    Ok(Some(Escape {
        step: alpha,
        lifted_cost: lifted,
        poses: refined.poses,
        cost: refined.cost,
    }))
}

/// Rank-3 residuals `√κ (Yⱼ − YᵢR̃)` (6) and `√τ (tⱼ + Yⱼb − tᵢ − Yᵢt̃)` (3), and
/// their 9×12 Jacobian over (tᵢ, ωᵢ, tⱼ, ωⱼ).
fn linearize(e: &super::Edge, x: &Lifted) -> ([f64; 9], [[f64; 12]; 9]) {
    let (yi, yj) = (&x.y[e.i], &x.y[e.j]);
    let (wr, wt) = (e.kappa.sqrt(), e.tau.sqrt());
    let a = yi * e.rotation_matrix();
    let mut r = [0.0; 9];
    let mut j = [[0.0; 12]; 9];
    for c in 0..2 {
        let (ac, bc) = (a.column(c).into_owned(), yj.column(c).into_owned());
        let (sa, sb) = (skew(&ac), skew(&bc));
        for row in 0..3 {
            r[3 * c + row] = wr * (bc[row] - ac[row]);
            for k in 0..3 {
                j[3 * c + row][3 + k] = wr * sa[(row, k)];
                j[3 * c + row][9 + k] = -wr * sb[(row, k)];
            }
        }
    }
    let yt = yi * e.translation;
    let yb = yj * e.offset;
    let et = x.t[e.j] + yb - x.t[e.i] - yt;
    let (st, sb) = (skew(&yt), skew(&yb));
    for row in 0..3 {
        r[6 + row] = wt * et[row];
        j[6 + row][row] = -wt;
        j[6 + row][6 + row] = wt;
        for k in 0..3 {
            j[6 + row][3 + k] = wt * st[(row, k)];
            j[6 + row][9 + k] = -wt * sb[(row, k)];
        }
    }
    (r, j)
}

fn refine_lifted(
    problem: &ChordalProblem,
    mut x: Lifted,
    max_iterations: usize,
) -> Result<(Lifted, f64), CertifyError> {
    let n = problem.poses;
    let pairs = problem
        .edges
        .iter()
        .flat_map(|e| {
            [
                [2 * e.i, 2 * e.j],
                [2 * e.i, 2 * e.i + 1],
                [2 * e.j, 2 * e.i + 1],
                [2 * e.i + 1, 2 * e.j + 1],
            ]
        })
        .collect::<Vec<_>>();
    let mut system = SparseSystem::new(2 * n, pairs.into_iter())?;
    let dim = system.dim();
    let mut g = vec![0.0; dim];
    let mut cost = lifted_cost(problem, &x);
    let mut lambda = 1e-6;
    'outer: for _ in 0..max_iterations {
        system.clear();
        g.iter_mut().for_each(|v| *v = 0.0);
        for e in &problem.edges {
            let (r, j) = linearize(e, &x);
            let at = |l: usize| match l / 3 {
                0 => 6 * e.i + l,
                1 => 6 * e.i + l,
                2 => 6 * e.j + l - 6,
                _ => 6 * e.j + l - 6,
            };
            for a in 0..12 {
                let ga: f64 = (0..9).map(|k| j[k][a] * r[k]).sum();
                g[at(a)] += ga;
                for b in a..12 {
                    let h: f64 = (0..9).map(|k| j[k][a] * j[k][b]).sum();
                    if h != 0.0 {
                        system.add(at(a), at(b), h);
                    }
                }
            }
        }
        let diag: Vec<f64> = (0..dim).map(|s| system.diagonal(s)).collect();
        let anchor = system.max_diagonal().max(1.0);
        loop {
            let extra = |s: usize, d: f64| lambda * d + if s < 6 { anchor } else { 0.0 };
            for (s, &d) in diag.iter().enumerate() {
                system.add_diagonal(s, extra(s, d));
            }
            let ok = system.factorize().is_ok();
            for (s, &d) in diag.iter().enumerate() {
                system.add_diagonal(s, -extra(s, d));
            }
            if ok {
                let mut delta: Vec<f64> = g.iter().map(|v| -v).collect();
                system.solve_in_place(&mut delta);
                let trial = Lifted {
                    t: (0..n)
                        .map(|p| {
                            x.t[p] + Vector3::new(delta[6 * p], delta[6 * p + 1], delta[6 * p + 2])
                        })
                        .collect(),
                    y: (0..n)
                        .map(|p| {
                            let w =
                                Vector3::new(delta[6 * p + 3], delta[6 * p + 4], delta[6 * p + 5]);
                            Rotation3::new(w).matrix() * x.y[p]
                        })
                        .collect(),
                };
                let new_cost = lifted_cost(problem, &trial);
                if new_cost < cost {
                    let relative = (cost - new_cost) / cost;
                    x = trial;
                    cost = new_cost;
                    lambda = (lambda / 10.0).max(1e-12);
                    if relative < 1e-12 {
                        break 'outer;
                    }
                    continue 'outer;
                }
            }
            lambda *= 10.0;
            if lambda > 1e8 {
                break 'outer;
            }
        }
    }
    Ok((x, cost))
}

/// SE-Sync's rounding of a rank-3 estimate to SE(2).
fn round(x: &Lifted) -> Vec<Se2> {
    let mut gram = Matrix3::zeros();
    for y in &x.y {
        gram += y * y.transpose();
    }
    let eig = SymmetricEigen::new(gram);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let u0 = eig.eigenvectors.column(order[0]).into_owned();
    let mut u1 = eig.eigenvectors.column(order[1]).into_owned();
    let project = |u0: &Vector3<f64>, u1: &Vector3<f64>, y: &Matrix3x2<f64>| {
        Matrix2::new(
            u0.dot(&y.column(0)),
            u0.dot(&y.column(1)),
            u1.dot(&y.column(0)),
            u1.dot(&y.column(1)),
        )
    };
    let positive =
        x.y.iter()
            .filter(|y| project(&u0, &u1, y).determinant() > 0.0)
            .count();
    if 2 * positive < x.y.len() {
        u1 = -u1;
    }
    x.y.iter()
        .zip(&x.t)
        .map(|(y, t)| {
            let r = project(&u0, &u1, y);
            let theta = atan2(r[(1, 0)] - r[(0, 1)], r[(0, 0)] + r[(1, 1)]);
            Se2::new(u0.dot(t), u1.dot(t), theta)
        })
        .collect()
}
