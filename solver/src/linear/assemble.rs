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

    /// Ω[j][j].
    pub fn diagonal(&self, pattern: &OmegaPattern) -> Vec<f64> {
        pattern
            .diagonal_slots()
            .iter()
            .map(|&s| self.omega[s])
            .collect()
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
        let wj = j * w;
        let h: SMatrix<f64, 6, 6> = wj.transpose() * j;
        let g: SVector<f64, 6> = wj.transpose() * lin.residual;

        let slots = pattern.factor_slots(k);
        let len = layout.len();
        let mut s = 0;
        for l2 in 0..len {
            for l1 in 0..=l2 {
                out.omega[slots[s] as usize] += h[(l1, l2)];
                s += 1;
            }
            let (v, comp) = layout.scalar(l2);
            out.b[index.offset(v) + comp] += g[l2];
        }
    }
    out.cost = cost;
}
