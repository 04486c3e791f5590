//! Linear least squares over 2-D unknowns, `min Σₖ ‖Aₖ u − zₖ‖²_{Wₖ}`, each
//! term touching one or two unknowns: the normal equations assembled into
//! an [`OmegaPattern`] and solved by the solver's own sparse Cholesky under
//! AMD — the same machinery as a Gauss–Newton step, on a smaller problem.

use nalgebra::{Matrix2, Vector2};

use crate::error::SolverError;
use crate::linear::{FactorizeError, OmegaPattern, ScalarOrdering, SparseCholesky};
use crate::ordering::{scalar_permutation, Ordering};
use crate::symbolic::GraphStructure;
use crate::variables::Key;

/// One term `‖Σ Aᵢ u_{vᵢ} − z‖²_W` over one or two unknowns.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Term {
    pub vars: [usize; 2],
    pub arity: usize,
    pub a: [Matrix2<f64>; 2],
    pub z: Vector2<f64>,
    /// The information matrix W (symmetric positive semi-definite).
    pub w: Matrix2<f64>,
}

impl Term {
    pub fn unary(v: usize, a: Matrix2<f64>, z: Vector2<f64>, w: Matrix2<f64>) -> Self {
        Term {
            vars: [v, v],
            arity: 1,
            a: [a, Matrix2::zeros()],
            z,
            w,
        }
    }

    pub fn binary(
        (u, au): (usize, Matrix2<f64>),
        (v, av): (usize, Matrix2<f64>),
        z: Vector2<f64>,
        w: Matrix2<f64>,
    ) -> Self {
        Term {
            vars: [u, v],
            arity: 2,
            a: [au, av],
            z,
            w,
        }
    }
}

/// Solves for `n` unknowns. Unknown `i` is reported as [`Key::Landmark`]`(i)`
/// in an error (it is a 2-D block to the factorization).
pub(crate) fn solve(n: usize, terms: &[Term]) -> Result<Vec<Vector2<f64>>, SolverError> {
    let structure = GraphStructure {
        keys: (0..n).map(Key::Landmark).collect(),
        factors: terms.iter().map(|t| t.vars[..t.arity].to_vec()).collect(),
    };
    let order = Ordering::Amd
        .variable_order(&structure)
        .map_err(|e| SolverError::Ordering {
            message: e.to_string(),
        })?;
    let pattern = OmegaPattern::new(&structure);
    let ordering = ScalarOrdering::Custom(scalar_permutation(&order, &structure));
    let mut cholesky =
        SparseCholesky::analyze(&pattern, &ordering).map_err(|_| SolverError::OutOfMemory)?;

    let mut omega = vec![0.0; pattern.nnz()];
    let mut rhs = vec![0.0; pattern.dim()];
    let index = pattern.index();
    for (k, t) in terms.iter().enumerate() {
        let layout = pattern.layout(k);
        let slots = pattern.factor_slots(k);
        // The term's columns in increasing variable order, as the pattern
        // lays them out: [A_first | A_second].
        let blocks: Vec<&Matrix2<f64>> = layout.block[..layout.arity]
            .iter()
            .map(|&b| &t.a[b])
            .collect();
        let column = |l: usize| blocks[l / 2].column(l % 2).into_owned();
        let len = 2 * layout.arity;
        let mut s = 0;
        for l2 in 0..len {
            let wc2 = t.w * column(l2);
            for l1 in 0..=l2 {
                omega[slots[s] as usize] += column(l1).dot(&wc2);
                s += 1;
            }
            let at = index.offset(layout.vars[l2 / 2]) + l2 % 2;
            rhs[at] += wc2.dot(&t.z);
        }
    }
    cholesky.factorize(&pattern, &omega).map_err(|e| match e {
        FactorizeError::OutOfMemory => SolverError::OutOfMemory,
        FactorizeError::NotPositiveDefinite { scalar } => SolverError::Singular {
            key: Key::Landmark(scalar / 2),
            component: scalar % 2,
        },
    })?;
    cholesky.solve_in_place(&mut rhs);
    if rhs.iter().any(|v| !v.is_finite()) {
        return Err(SolverError::NonFinite {
            what: "the linear initialization",
        });
    }
    Ok(rhs
        .chunks_exact(2)
        .map(|c| Vector2::new(c[0], c[1]))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain u₀ = (1, 2), u₁ − u₀ = (1, 0), u₂ − u₁ = (0, 1), and a
    /// redundant u₂ − u₀ = (1, 1): consistent, so solved exactly.
    #[test]
    fn solves_a_consistent_chain_exactly() {
        let i = Matrix2::identity();
        let terms = [
            Term::unary(0, i, Vector2::new(1.0, 2.0), i * 1e6),
            Term::binary((0, -i), (1, i), Vector2::new(1.0, 0.0), i),
            Term::binary((2, i), (1, -i), Vector2::new(0.0, 1.0), i * 4.0),
            Term::binary((0, -i), (2, i), Vector2::new(1.0, 1.0), i),
        ];
        let u = solve(3, &terms).unwrap();
        for (got, want) in u.iter().zip([[1.0, 2.0], [2.0, 2.0], [2.0, 3.0]]) {
            assert!((got - Vector2::from(want)).norm() < 1e-12, "{got:?}");
        }
    }

    #[test]
    fn an_unanchored_problem_is_singular() {
        let i = Matrix2::identity();
        let terms = [Term::binary((0, -i), (1, i), Vector2::zeros(), i)];
        assert!(matches!(
            solve(2, &terms),
            Err(SolverError::Singular { .. })
        ));
    }
}
