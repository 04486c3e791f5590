//! A clique of the Bayes tree and the dense algebra on it.
//!
//! Eliminating a clique's frontal variables F from the information form
//! `Λ δ = η` gathered over F ∪ S (S its separator) is a partial Cholesky:
//!
//! ```text
//! L_FF L_FFᵀ = Λ_FF          y_F = L_FF⁻¹ η_F
//! L_SF       = Λ_SF L_FF⁻ᵀ
//! Λ̃_SS = Λ_SS − L_SF L_SFᵀ  η̃_S = η_S − L_SF y_F
//! ```
//!
//! `[L_FF; L_SF]` are the columns of L the clique owns and, with `y_F`, its
//! conditional `p(δ_F | δ_S)`: `L_FFᵀ δ_F = y_F − L_SFᵀ δ_S`. `(Λ̃_SS, η̃_S)`
//! is the Schur complement passed to the parent — the *separator factor*,
//! cached so that an orphaned clique can be re-attached without being
//! eliminated again.

use crate::linear::PIVOT_TOLERANCE;

/// Frontal variables and separator (variable slots, frontals in elimination
/// order), the tree links, and the numbers of the conditional.
#[derive(Clone, Debug)]
pub struct Clique {
    pub(crate) frontals: Vec<usize>,
    pub(crate) separator: Vec<usize>,
    pub(crate) parent: Option<usize>,
    pub(crate) children: Vec<usize>,
    /// Scalars of F and of S.
    pub(crate) frontal_dim: usize,
    pub(crate) separator_dim: usize,
    /// `[L_FF; L_SF]`, column-major, `(frontal_dim + separator_dim) ×
    /// frontal_dim`, zero above the diagonal.
    pub(crate) l: Vec<f64>,
    /// `y_F`.
    pub(crate) y: Vec<f64>,
    /// `Λ̃_SS` (its lower triangle packed column by column: rows q..ns of
    /// column q, for q in 0..ns) and `η̃_S`.
    pub(crate) separator_information: Vec<f64>,
    pub(crate) separator_eta: Vec<f64>,
    /// The update that last eliminated this clique.
    pub(crate) eliminated_at: u64,
}

impl Clique {
    /// Rows of the clique's local system: F's scalars, then S's.
    pub(crate) fn rows(&self) -> usize {
        self.frontal_dim + self.separator_dim
    }

    /// The parent clique's id (none for a root).
    pub fn parent(&self) -> Option<usize> {
        self.parent
    }

    pub fn is_root(&self) -> bool {
        self.parent.is_none()
    }

    /// Child cliques' ids.
    pub fn children(&self) -> &[usize] {
        &self.children
    }

    /// Frontal and separator variable counts.
    pub fn sizes(&self) -> (usize, usize) {
        (self.frontals.len(), self.separator.len())
    }

    /// Structural nonzeros of the columns of L this clique owns: a dense
    /// lower triangle over F and a dense `|S| × |F|` block.
    pub fn nnz_l(&self) -> usize {
        let f = self.frontal_dim;
        f * (f + 1) / 2 + f * self.separator_dim
    }

    /// `δ_F` from `δ_S` (in `x[nf..]`); writes `δ_F` into `x[..nf]`.
    pub(crate) fn solve_conditional(&self, x: &mut [f64]) {
        let (nf, n) = (self.frontal_dim, self.rows());
        x[..nf].copy_from_slice(&self.y);
        back_substitute(&self.l, n, nf, x);
    }
}

/// `Lᵀ x = z` on the clique's columns: `x[..nf]` holds z_F and becomes
/// `L_FF⁻ᵀ (z_F − L_SFᵀ x_S)`, with x_S known in `x[nf..n]`.
pub(crate) fn back_substitute(l: &[f64], n: usize, nf: usize, x: &mut [f64]) {
    for k in (0..nf).rev() {
        let col = &l[k * n..(k + 1) * n];
        let s = dot(&col[k + 1..n], &x[k + 1..n]);
        x[k] = (x[k] - s) / col[k];
    }
}

/// `L x = e` on the clique's columns: turns `x[..nf]` into z_F and
/// subtracts `L_SF z_F` from `x[nf..n]`.
pub(crate) fn forward_substitute(l: &[f64], n: usize, nf: usize, x: &mut [f64]) {
    for k in 0..nf {
        let col = &l[k * n..(k + 1) * n];
        x[k] /= col[k];
        let z = x[k];
        for (xi, li) in x[k + 1..n].iter_mut().zip(&col[k + 1..n]) {
            *xi -= li * z;
        }
    }
}

/// Four running sums, so the additions do not wait on one another (a
/// clique's separator runs to hundreds of scalars).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a4, b4) = (a[..n].chunks_exact(4), b[..n].chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut s = [0.0f64; 4];
    for (x, y) in a4.zip(b4) {
        for i in 0..4 {
            s[i] += x[i] * y[i];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

/// Partial Cholesky of the `n × n` system `m` (column-major, lower triangle
/// read and written) with right-hand side `eta`: eliminates the first `nf`
/// scalars in place, leaving `[L_FF; L_SF]` in the first `nf` columns, `y_F`
/// in `eta[..nf]`, and the Schur complement `(Λ̃_SS, η̃_S)` in the trailing
/// block. Returns the local scalar whose pivot vanished, if one did.
///
/// The frontal panel is factored first (each of its columns updated by the
/// ones before it), then the trailing block takes all `nf` columns in one
/// pass: its columns are read and written once, not once per frontal scalar.
pub(crate) fn partial_cholesky(
    m: &mut [f64],
    eta: &mut [f64],
    n: usize,
    nf: usize,
) -> Result<(), usize> {
    let (panel, trailing) = m.split_at_mut(nf * n);
    for k in 0..nf {
        let (done, rest) = panel.split_at_mut(k * n);
        let col = &mut rest[..n];
        for p in 0..k {
            let lp = &done[p * n..(p + 1) * n];
            let lkp = lp[k];
            if lkp != 0.0 {
                for (t, l) in col[k..].iter_mut().zip(&lp[k..]) {
                    *t -= l * lkp;
                }
            }
        }
        let d = col[k];
        // The diagonal before elimination is not kept, so the test is on
        // the pivot's own scale: positive and not lost to rounding against
        // the largest entry of its column.
        let scale = col[k..].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let positive = d > PIVOT_TOLERANCE * scale;
        if !positive || !d.is_finite() {
            return Err(k);
        }
        let lkk = d.sqrt();
        col[k] = lkk;
        for v in &mut col[k + 1..] {
            *v /= lkk;
        }
        eta[k] /= lkk;
        let ek = eta[k];
        for (e, l) in eta[k + 1..].iter_mut().zip(&col[k + 1..]) {
            *e -= l * ek;
        }
    }
    // Λ̃_SS = Λ_SS − L_SF L_SFᵀ, lower triangle, column by column.
    for j in nf..n {
        let target = &mut trailing[(j - nf) * n + j..(j - nf + 1) * n];
        for k in 0..nf {
            let lk = &panel[k * n + j..(k + 1) * n];
            let ljk = lk[0];
            if ljk == 0.0 {
                continue;
            }
            for (t, l) in target.iter_mut().zip(lk) {
                *t -= l * ljk;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn partial_cholesky_is_the_schur_complement() {
        // A 4×4 SPD system; eliminate the first two scalars.
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                4.0, 1.0, 0.5, 0.2, //
                1.0, 3.0, 0.3, 0.1, //
                0.5, 0.3, 2.0, 0.4, //
                0.2, 0.1, 0.4, 1.5,
            ],
        );
        let eta = DVector::from_vec(vec![1.0, -2.0, 0.5, 0.25]);
        let mut m: Vec<f64> = a.as_slice().to_vec();
        let mut e: Vec<f64> = eta.as_slice().to_vec();
        partial_cholesky(&mut m, &mut e, 4, 2).unwrap();
        let aff = a.view((0, 0), (2, 2)).into_owned();
        let afs = a.view((0, 2), (2, 2)).into_owned();
        let schur =
            a.view((2, 2), (2, 2)) - afs.transpose() * aff.clone().try_inverse().unwrap() * &afs;
        let eta_s = eta.rows(2, 2) - afs.transpose() * aff.try_inverse().unwrap() * eta.rows(0, 2);
        for i in 0..2 {
            for j in 0..=i {
                assert!((m[(j + 2) * 4 + i + 2] - schur[(i, j)]).abs() < 1e-14);
            }
            assert!((e[2 + i] - eta_s[i]).abs() < 1e-14);
        }
        // And the conditional then gives the full solution.
        let full = a.clone().cholesky().unwrap().solve(&eta);
        let clique = Clique {
            frontals: vec![0],
            separator: vec![1],
            parent: None,
            children: Vec::new(),
            frontal_dim: 2,
            separator_dim: 2,
            l: m[..8].to_vec(),
            y: e[..2].to_vec(),
            separator_information: Vec::new(),
            separator_eta: Vec::new(),
            eliminated_at: 0,
        };
        let mut x = vec![0.0, 0.0, full[2], full[3]];
        clique.solve_conditional(&mut x);
        assert!((x[0] - full[0]).abs() < 1e-14 && (x[1] - full[1]).abs() < 1e-14);
        assert_eq!(clique.nnz_l(), 3 + 4);
    }

    #[test]
    fn a_zero_pivot_is_reported_with_its_scalar() {
        let mut m = vec![1.0, 1.0, 1.0, 1.0];
        let mut e = vec![0.0, 0.0];
        assert_eq!(partial_cholesky(&mut m, &mut e, 2, 2), Err(1));
    }
}
