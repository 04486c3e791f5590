//! The largest eigenpair of a symmetric positive definite operator by
//! Lanczos with full reorthogonalization and restarts from the Ritz vector.
//! The certificate applies it to `(S + σI)⁻¹` on the rotation scalars, whose
//! largest eigenvalue `1/(λ_min + σ)` is S's most negative one, well apart
//! from the rest.

use nalgebra::{DMatrix, SymmetricEigen};

/// `(μ, y)` with `‖y‖ = 1`, `A y ≈ μ y` (residual below `1e-9 μ`, or the
/// best after `restarts`). `apply(x, out)` writes `A x`.
pub fn largest_eigenpair(
    dim: usize,
    steps: usize,
    restarts: usize,
    mut apply: impl FnMut(&[f64], &mut [f64]),
) -> (f64, Vec<f64>) {
    // A deterministic start (the same bits natively and in wasm).
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut start: Vec<f64> = (0..dim)
        .map(|_| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        })
        .collect();
    normalize(&mut start);
    let steps = steps.clamp(1, dim.max(1));
    let mut best = (0.0, start.clone());
    let mut w = vec![0.0; dim];
    for _ in 0..=restarts {
        let mut basis: Vec<Vec<f64>> = vec![start.clone()];
        let (mut alpha, mut beta) = (Vec::new(), Vec::new());
        for k in 0..steps {
            apply(&basis[k], &mut w);
            let a = dot(&basis[k], &w);
            alpha.push(a);
            // Full reorthogonalization, twice ("twice is enough").
            for _ in 0..2 {
                for q in &basis {
                    let c = dot(q, &w);
                    w.iter_mut().zip(q).for_each(|(wi, qi)| *wi -= c * qi);
                }
            }
            let b = dot(&w, &w).sqrt();
            if k + 1 == steps || b <= 1e-13 * a.abs() {
                break;
            }
            beta.push(b);
            basis.push(w.iter().map(|x| x / b).collect());
        }
        let m = alpha.len();
        let t = DMatrix::from_fn(m, m, |r, c| {
            if r == c {
                alpha[r]
            } else if r + 1 == c {
                beta[r]
            } else if c + 1 == r {
                beta[c]
            } else {
                0.0
            }
        });
        let eig = SymmetricEigen::new(t);
        let top = (0..m)
            .max_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]))
            .unwrap_or(0);
        let mu = eig.eigenvalues[top];
        let mut y = vec![0.0; dim];
        for (k, q) in basis.iter().take(m).enumerate() {
            let s = eig.eigenvectors[(k, top)];
            y.iter_mut().zip(q).for_each(|(yi, qi)| *yi += s * qi);
        }
        normalize(&mut y);
        apply(&y, &mut w);
        let residual = w
            .iter()
            .zip(&y)
            .map(|(a, b)| (a - mu * b).powi(2))
            .sum::<f64>()
            .sqrt();
        best = (mu, y.clone());
        if residual <= 1e-9 * mu.abs() {
            break;
        }
        start = y;
    }
    best
}

pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn normalize(v: &mut [f64]) {
    let n = dot(v, v).sqrt();
    if n > 0.0 {
        v.iter_mut().for_each(|x| *x /= n);
    }
}

#[cfg(test)]
mod tests {
    use super::largest_eigenpair;

    #[test]
    fn finds_the_top_of_a_known_spectrum() {
        // diag(1..=50) rotated by a fixed Householder reflection.
        let n = 50;
        let u: Vec<f64> = (0..n).map(|i| ((i * 7 % 11) as f64) - 5.0).collect();
        let uu: f64 = u.iter().map(|x| x * x).sum();
        let apply = |x: &[f64], out: &mut [f64]| {
            // H D H x with H = I − 2uuᵀ/uᵀu.
            let reflect = |v: &mut Vec<f64>| {
                let c = 2.0 * v.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>() / uu;
                v.iter_mut().zip(&u).for_each(|(a, b)| *a -= c * b);
            };
            let mut v = x.to_vec();
            reflect(&mut v);
            v.iter_mut()
                .enumerate()
                .for_each(|(i, a)| *a *= (i + 1) as f64);
            reflect(&mut v);
            out.copy_from_slice(&v);
        };
        let (mu, y) = largest_eigenpair(n, 30, 5, apply);
        assert!((mu - 50.0).abs() < 1e-9, "{mu}");
        // y is H e₅₀ up to sign.
        let mut e = vec![0.0; n];
        e[n - 1] = 1.0;
        let c = 2.0 * u[n - 1] / uu;
        e.iter_mut().zip(&u).for_each(|(a, b)| *a -= c * b);
        let cos: f64 = y.iter().zip(&e).map(|(a, b)| a * b).sum();
        assert!((cos.abs() - 1.0).abs() < 1e-9, "{cos}");
    }
}
