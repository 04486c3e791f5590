//! One numeric factorization, ready to be timed by the caller.
//!
//! The clock is the caller's — `performance.now()` around the call in wasm,
//! `Instant` in the CLI — so no timer sits inside a pure figure. Everything
//! that is not the factorization (validation, ordering, linearizing at the
//! initial values, faer's symbolic analysis, allocating L) happens in
//! [`Factorization::prepare`]; [`Factorization::factorize_once`] is exactly
//! one numeric Cholesky of Ω, as every Gauss–Newton or LM step does.
//!
//! ```
//! use springs_scenes::presets;
//! use springs_solver::ordering::Ordering;
//! use springs_widgets::orderings::Factorization;
//! let scene = presets::hub();
//! let mut f = Factorization::prepare(&scene, &Ordering::LandmarksFirst).unwrap();
//! let t0 = std::time::Instant::now();
//! f.factorize_once().unwrap();
//! let ms = t0.elapsed().as_secs_f64() * 1e3;
//! assert!(ms >= 0.0);
//! assert_eq!(f.nnz_l(), 351);
//! ```

use springs_scenes::scene::Scene;
use springs_solver::linear::{FactorizeError, ScalarOrdering, SparseCholesky};
use springs_solver::optimizer::Workspace;
use springs_solver::ordering::{scalar_permutation, Ordering};
use springs_solver::SolverError;

/// Ω linearized at a scene's initial values, and a symbolic Cholesky of it
/// in one ordering.
pub struct Factorization {
    workspace: Workspace,
    cholesky: SparseCholesky,
}

impl std::fmt::Debug for Factorization {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Factorization")
            .field("nnz_l", &self.cholesky.nnz_l())
            .finish()
    }
}

impl Factorization {
    /// Validates `scene`, orders it, linearizes at its initial values and
    /// analyses the factor.
    pub fn prepare(scene: &Scene, ordering: &Ordering) -> Result<Self, SolverError> {
        let mut workspace = Workspace::new(scene.graph(), &scene.initial, ordering)?;
        workspace.linearize(scene.graph(), &scene.initial)?;
        let order = ordering
            .variable_order(workspace.structure())
            .map_err(|e| SolverError::Ordering {
                message: e.to_string(),
            })?;
        let perm = scalar_permutation(&order, workspace.structure());
        // The workspace holds its own analysis but lends it only immutably;
        // a second one costs the symbolic work once, here, not in the timing.
        let cholesky = SparseCholesky::analyze(workspace.pattern(), &ScalarOrdering::Custom(perm))
            .map_err(|e| factorize_error(&workspace, e))?;
        Ok(Factorization {
            workspace,
            cholesky,
        })
    }

    /// One numeric factorization of Ω. Repeatable: time it as often as you
    /// like.
    pub fn factorize_once(&mut self) -> Result<(), SolverError> {
        let omega = &self.workspace.normal_equations().omega;
        self.cholesky
            .factorize(self.workspace.pattern(), omega)
            .map_err(|e| factorize_error(&self.workspace, e))
    }

    /// Structural nonzeros of the factor faer builds.
    pub fn nnz_l(&self) -> usize {
        self.cholesky.nnz_l()
    }
}

fn factorize_error(ws: &Workspace, e: FactorizeError) -> SolverError {
    match e {
        FactorizeError::OutOfMemory => SolverError::OutOfMemory,
        FactorizeError::NotPositiveDefinite { scalar } => {
            let (id, component) = ws
                .pattern()
                .index()
                .variable_of_scalar(scalar)
                .unwrap_or((0, 0));
            match ws.structure().keys.get(id) {
                Some(&key) => SolverError::Singular { key, component },
                None => SolverError::OutOfMemory,
            }
        }
    }
}
