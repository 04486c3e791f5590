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
use springs_solver::optimizer::Workspace;
use springs_solver::ordering::Ordering;
use springs_solver::SolverError;

/// Ω linearized at a scene's initial values, and the workspace's symbolic
/// Cholesky of it in one ordering.
pub struct Factorization {
    workspace: Workspace,
}

impl std::fmt::Debug for Factorization {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Factorization")
            .field("nnz_l", &self.nnz_l())
            .finish()
    }
}

impl Factorization {
    /// Validates `scene`, orders it, analyses the factor (the workspace
    /// does all three) and linearizes at the initial values.
    pub fn prepare(scene: &Scene, ordering: &Ordering) -> Result<Self, SolverError> {
        let mut workspace = Workspace::new(scene.graph(), &scene.initial, ordering)?;
        workspace.linearize(scene.graph(), &scene.initial)?;
        Ok(Factorization { workspace })
    }

    /// One numeric factorization of Ω, reusing the symbolic analysis, as
    /// every Gauss–Newton or LM step does. Repeatable: time it as often as
    /// you like.
    pub fn factorize_once(&mut self) -> Result<(), SolverError> {
        self.workspace.factorize()
    }

    /// Structural nonzeros of the factor faer builds.
    pub fn nnz_l(&self) -> usize {
        self.workspace.cholesky().nnz_l()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springs_scenes::presets;
    use springs_solver::symbolic::eliminate;

    #[test]
    fn the_workspace_factor_has_the_symbolic_nnz_l_in_every_ordering() {
        let scene = presets::loop_graph();
        let s = scene.graph().structure(&scene.initial).unwrap();
        for o in Ordering::PRESETS {
            let mut f = Factorization::prepare(&scene, &o).unwrap();
            f.factorize_once().unwrap();
            f.factorize_once().unwrap();
            let e = eliminate(&s, &o.variable_order(&s).unwrap());
            assert_eq!(f.nnz_l(), e.nnz_l, "{}", o.name());
        }
    }
}
