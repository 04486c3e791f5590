//! `linearize_graph` — the chapter's first algorithm box: one pass over the
//! factors, one IRLS weight each, `Ω = Σ w JᵀJ`, `b = Σ w Jᵀr̄`, `J = Σ ρ(e)`.

use nalgebra::{SMatrix, SVector};

use super::OmegaPattern;
use crate::graph::FactorGraph;
use crate::variables::Values;

/// The normal equations `Ω Δ = −b` at one linearization point. `omega`
/// holds values in the slots of an [`OmegaPattern`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NormalEquations {
    pub omega: Vec<f64>,
    pub b: Vec<f64>,
    pub cost: f64,
}

impl NormalEquations {
    pub fn zeros(pattern: &OmegaPattern) -> Self {
        NormalEquations {
            omega: vec![0.0; pattern.nnz()],
            b: vec![0.0; pattern.dim()],
            cost: 0.0,
        }
    }

    /// `Ω[j][j]` for every scalar j.
    pub fn diagonal(&self, pattern: &OmegaPattern) -> Vec<f64> {
        pattern
            .diagonal_slots()
            .iter()
            .map(|&s| self.omega[s])
            .collect()
    }

    /// `y ← Ω x`, reading the stored upper triangle as the symmetric Ω.
    pub fn omega_times(&self, pattern: &OmegaPattern, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
        for c in 0..pattern.dim() {
            let mut yc = 0.0;
            let range = col_ptr[c]..col_ptr[c + 1];
            for (&r, &v) in row_idx[range.clone()].iter().zip(&self.omega[range]) {
                y[r] += v * x[c];
                if r != c {
                    yc += v * x[r];
                }
            }
            y[c] += yc;
        }
    }

    /// Ω as a dense symmetric matrix, for tests and small figures.
    pub fn omega_dense(&self, pattern: &OmegaPattern) -> nalgebra::DMatrix<f64> {
        let n = pattern.dim();
        let mut m = nalgebra::DMatrix::zeros(n, n);
        for c in 0..n {
            for s in pattern.col_ptr()[c]..pattern.col_ptr()[c + 1] {
                let r = pattern.row_idx()[s];
                m[(r, c)] = self.omega[s];
                m[(c, r)] = self.omega[s];
            }
        }
        m
    }
}

/// Linearizes every factor of `graph` at `values` into `out` (overwritten,
/// no allocation). The pattern must have been built from this graph.
pub fn linearize_graph(
    graph: &FactorGraph,
    values: &Values,
    pattern: &OmegaPattern,
    out: &mut NormalEquations,
) {
    out.omega.clear();
    out.omega.resize(pattern.nnz(), 0.0);
    out.b.clear();
    out.b.resize(pattern.dim(), 0.0);
    let mut cost = 0.0;
    let index = pattern.index();
    for (k, factor) in graph.factors().iter().enumerate() {
        let lin = factor.linearize(values, true);
        let e = lin.error();
        let w = factor.kernel.weight(e);
        cost += factor.kernel.rho(e);

        // Stack the blocks in increasing variable order: J = [J_a | J_c].
        let layout = pattern.layout(k);
        let mut j = SMatrix::<f64, 3, 6>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&lin.jacobians[layout.block[0]]);
        if layout.arity == 2 {
            j.fixed_view_mut::<3, 3>(0, layout.dims[0])
                .copy_from(&lin.jacobians[layout.block[1]]);
        }
        // L2 factors (w = 1) skip the product: x·1 = x exactly.
        let wj = if w == 1.0 { j } else { j * w };
        let r = &lin.residual;

        let slots = pattern.factor_slots(k);
        let d0 = layout.dims[0];
        let off = [
            index.offset(layout.vars[0]),
            index.offset(layout.vars[layout.arity - 1]),
        ];
        // Compile-time sizes per factor shape: the loops unroll and the
        // slot list is bounds-checked once.
        let (omega, b) = (&mut out.omega, &mut out.b);
        match layout.len() {
            6 => scatter::<6>(&wj, &j, r, slots, d0, off, omega, b),
            5 => scatter::<5>(&wj, &j, r, slots, d0, off, omega, b),
            4 => scatter::<4>(&wj, &j, r, slots, d0, off, omega, b),
            3 => scatter::<3>(&wj, &j, r, slots, d0, off, omega, b),
            2 => scatter::<2>(&wj, &j, r, slots, d0, off, omega, b),
            _ => scatter::<1>(&wj, &j, r, slots, d0, off, omega, b),
        }
    }
    out.cost = cost;
}

/// Adds a factor's `N × N` local `w JᵀJ` (upper triangle only, in its slot
/// order) to Ω and its `w Jᵀr̄` to b. Local scalar `l` is component `l` of
/// the first variable below `d0`, else component `l − d0` of the second.
///
/// Each entry is summed over the three rows in the order nalgebra's
/// `wjᵀ * j` uses, so Ω is bit-for-bit the full product's upper triangle.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn scatter<const N: usize>(
    wj: &SMatrix<f64, 3, 6>,
    j: &SMatrix<f64, 3, 6>,
    r: &SVector<f64, 3>,
    slots: &[u32],
    d0: usize,
    off: [usize; 2],
    omega: &mut [f64],
    b: &mut [f64],
) {
    let slots = &slots[..N * (N + 1) / 2];
    let mut s = 0;
    for l2 in 0..N {
        for l1 in 0..=l2 {
            let h = wj[(0, l1)] * j[(0, l2)] + wj[(1, l1)] * j[(1, l2)] + wj[(2, l1)] * j[(2, l2)];
            omega[slots[s] as usize] += h;
            s += 1;
        }
        let i = if l2 < d0 {
            off[0] + l2
        } else {
            off[1] + l2 - d0
        };
        b[i] += wj[(0, l2)] * r[0] + wj[(1, l2)] * r[1] + wj[(2, l2)] * r[2];
    }
}
