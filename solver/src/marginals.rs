//! Marginal covariances: blocks of `Ω⁻¹` at the optimum.
//!
//! At convergence `p(y | z) ≈ N(ŷ, Ω⁻¹)`. `Σ` is dense but `Ω` is not, so
//! each requested block is computed by sparse back-substitution with the
//! Cholesky factor (`L Lᵀ X = E`, one right-hand side per scalar of the
//! block) — never by inverting Ω.
//!
//! ```
//! use springs_solver::{factors::LinearFactor, FactorGraph, Key, Values, Marginals};
//! let mut g = FactorGraph::new();
//! g.add(LinearFactor::new(&[0], &[1.0], 0.0, 4.0).unwrap()); // σ = 0.5
//! let mut m = Marginals::new(&g, &Values::from_scalars(vec![0.0])).unwrap();
//! assert!((m.covariance(Key::Scalar(0)).unwrap()[(0, 0)] - 0.25).abs() < 1e-12);
//! ```

use nalgebra::DMatrix;

use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::optimizer::Workspace;
use crate::ordering::Ordering;
use crate::variables::{Key, Values};

pub struct Marginals {
    workspace: Workspace,
    values: Values,
}

impl Marginals {
    /// Linearizes at `values` (normally the optimum) and factors Ω.
    pub fn new(graph: &FactorGraph, values: &Values) -> Result<Self, SolverError> {
        let mut workspace = Workspace::new(graph, values, &Ordering::Amd)?;
        workspace.linearize(graph, values)?;
        workspace.factorize_undamped()?;
        Ok(Marginals {
            workspace,
            values: values.clone(),
        })
    }

    fn block_of(&self, key: Key) -> Result<(usize, usize), SolverError> {
        let id = self
            .values
            .id(key)
            .ok_or(SolverError::MissingVariable { factor: 0, key })?;
        let index = self.workspace.pattern().index();
        Ok((index.offset(id), index.dim(id)))
    }

    /// Columns `cols` of `Ω⁻¹`, column-major `n × cols.len()`.
    fn solve_columns(&mut self, cols: &[usize]) -> Result<Vec<f64>, SolverError> {
        let n = self.workspace.pattern().dim();
        let mut rhs = vec![0.0; n * cols.len()];
        for (j, &c) in cols.iter().enumerate() {
            rhs[j * n + c] = 1.0;
        }
        let chol = self.workspace.factorize_undamped()?;
        chol.solve_many_in_place(&mut rhs, cols.len());
        Ok(rhs)
    }

    /// The marginal covariance of one variable: its diagonal block of Ω⁻¹.
    pub fn covariance(&mut self, key: Key) -> Result<DMatrix<f64>, SolverError> {
        self.joint(key, key)
    }

    /// The joint block `Σ[a][b]` between two variables.
    pub fn joint(&mut self, a: Key, b: Key) -> Result<DMatrix<f64>, SolverError> {
        let (oa, da) = self.block_of(a)?;
        let (ob, db) = self.block_of(b)?;
        let cols: Vec<usize> = (ob..ob + db).collect();
        let x = self.solve_columns(&cols)?;
        let n = self.workspace.pattern().dim();
        Ok(DMatrix::from_fn(da, db, |r, c| x[c * n + oa + r]))
    }

    /// Every variable's marginal covariance, in id order, solved in batches.
    pub fn all(&mut self) -> Result<Vec<DMatrix<f64>>, SolverError> {
        let keys = self.values.keys();
        let n = self.workspace.pattern().dim();
        let mut out = Vec::with_capacity(keys.len());
        for chunk in keys.chunks(32) {
            let mut cols = Vec::new();
            let mut blocks = Vec::new();
            for &k in chunk {
                let (o, d) = self.block_of(k)?;
                blocks.push((o, d, cols.len()));
                cols.extend(o..o + d);
            }
            let x = self.solve_columns(&cols)?;
            for (o, d, first) in blocks {
                out.push(DMatrix::from_fn(d, d, |r, c| x[(first + c) * n + o + r]));
            }
        }
        Ok(out)
    }
}
