//! Ours: `levenberg_marquardt` / `gauss_newton` from the graph, each call
//! building its own workspace (ordering, pattern, symbolic factorization),
//! as the peers do inside their `optimize`; or, [`Springs::keeping_workspace`],
//! LM re-run with the workspace of the first solve kept — what w15.1 does on
//! every input, where the topology does not change.

use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{
    gauss_newton, levenberg_marquardt, GnConfig, LevenbergMarquardt, LmConfig, Workspace,
};

use super::{Method, Outcome, PeerError, Prepared, Rule};
use crate::problems::Problem;

/// Our solver on one problem.
pub struct Springs<'p> {
    problem: &'p Problem,
    /// `Some` when solves reuse one workspace (built by the first solve).
    kept: Option<Option<Workspace>>,
}

impl<'p> Springs<'p> {
    pub fn new(problem: &'p Problem) -> Self {
        Springs {
            problem,
            kept: None,
        }
    }

    /// LM only: the first solve builds the workspace, later ones reuse it.
    pub fn keeping_workspace(problem: &'p Problem) -> Self {
        Springs {
            problem,
            kept: Some(None),
        }
    }
}

impl Prepared for Springs<'_> {
    fn name(&self) -> &'static str {
        "springs"
    }

    fn solve(&mut self, method: Method, rule: &Rule) -> Result<Outcome, PeerError> {
        let p = self.problem;
        let solution = match method {
            Method::LevenbergMarquardt => {
                let config = LmConfig {
                    max_iterations: rule.max_iterations,
                    relative_tolerance: rule.relative_tolerance,
                    lambda_initial: rule.lambda_initial,
                    ..LmConfig::default()
                };
                match &mut self.kept {
                    None => levenberg_marquardt(&p.graph, p.initial.clone(), &config),
                    Some(kept) => kept_solve(p, kept, config),
                }
            }
            Method::GaussNewton => {
                let config = GnConfig {
                    max_iterations: rule.max_iterations,
                    relative_tolerance: rule.relative_tolerance,
                    ..GnConfig::default()
                };
                gauss_newton(&p.graph, p.initial.clone(), &config)
            }
        }
        .map_err(|e| PeerError::Failed {
            solver: "springs",
            message: e.to_string(),
        })?;
        Ok(Outcome {
            iterations: solution.report.trials.len(),
            values: solution.values,
            own_cost: None,
        })
    }
}

/// LM with the kept workspace (built here the first time).
fn kept_solve(
    p: &Problem,
    kept: &mut Option<Workspace>,
    config: LmConfig,
) -> Result<springs_solver::optimizer::Solution, springs_solver::SolverError> {
    let ws = match kept {
        Some(ws) => ws,
        None => kept.insert(Workspace::new(&p.graph, &p.initial, &config.ordering)?),
    };
    LevenbergMarquardt::new(&p.graph, ws, p.initial.clone(), config)?.run(&p.graph, ws)
}
