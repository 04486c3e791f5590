//! Ours: `levenberg_marquardt` / `gauss_newton` from the graph, each call
//! building its own workspace (ordering, pattern, symbolic factorization),
//! as the peers do inside their `optimize`.

use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig};

use super::{Method, Outcome, PeerError, Prepared, Rule};
use crate::problems::Problem;

/// Our solver on one problem.
pub struct Springs<'p> {
    problem: &'p Problem,
}

impl<'p> Springs<'p> {
    pub fn new(problem: &'p Problem) -> Self {
        Springs { problem }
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
                levenberg_marquardt(&p.graph, p.initial.clone(), &config)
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
