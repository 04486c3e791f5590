//! `gauss_newton` — the chapter's second algorithm box: linearize, solve
//! `Ω Δ = −b`, retract, until the relative decrease of J is below tolerance.
//! No damping: a step may raise the cost, and Gauss–Newton takes it anyway.

use super::{Report, Solution, Termination, Trial, Workspace};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::ordering::Ordering;
use crate::variables::Values;

#[derive(Clone, Debug, PartialEq)]
pub struct GnConfig {
    pub max_iterations: usize,
    pub relative_tolerance: f64,
    pub absolute_tolerance: f64,
    /// Elimination ordering of the variables (fill-reducing by default).
    pub ordering: Ordering,
}

impl Default for GnConfig {
    fn default() -> Self {
        GnConfig {
            max_iterations: 100,
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-24,
            ordering: Ordering::Amd,
        }
    }
}

/// Solves `graph` from `initial` with Gauss–Newton in a given workspace.
pub fn gauss_newton_with(
    graph: &FactorGraph,
    ws: &mut Workspace,
    initial: Values,
    config: &GnConfig,
) -> Result<Solution, SolverError> {
    ws.check(graph, &initial)?;
    let mut values = initial;
    let mut cost = graph.cost(&values);
    if !cost.is_finite() {
        return Err(SolverError::NonFinite {
            what: "the cost at the initial estimate",
        });
    }
    let mut report = Report::new(cost, ws.pattern().nnz(), ws.cholesky().nnz_l());
    report.termination = Termination::MaxIterations;
    report.trials.reserve(config.max_iterations.min(1000));
    for iteration in 1..=config.max_iterations {
        if cost <= config.absolute_tolerance {
            report.termination = Termination::ZeroCost;
            break;
        }
        ws.linearize(graph, &values)?;
        ws.solve(None)?;
        let predicted: f64 = -0.5
            * ws.delta
                .iter()
                .zip(&ws.normal.b)
                .map(|(d, b)| d * b)
                .sum::<f64>();
        let step_norm = ws.delta.iter().map(|d| d * d).sum::<f64>().sqrt();
        ws.retract_trial(&values);
        std::mem::swap(&mut values, &mut ws.trial);
        let new_cost = graph.cost(&values);
        if !new_cost.is_finite() {
            return Err(SolverError::NonFinite {
                what: "the cost after a Gauss–Newton step",
            });
        }
        report.trials.push(Trial {
            iteration,
            cost_before: cost,
            cost: new_cost,
            accepted: true,
            lambda: 0.0,
            step_norm,
            gain_ratio: if predicted > 0.0 {
                (cost - new_cost) / predicted
            } else {
                0.0
            },
        });
        let relative = (cost - new_cost).abs() / cost;
        cost = new_cost;
        if relative < config.relative_tolerance {
            report.termination = Termination::Converged;
            break;
        }
    }
    Ok(Solution { values, report })
}

/// Solves `graph` from `initial` with Gauss–Newton.
pub fn gauss_newton(
    graph: &FactorGraph,
    initial: Values,
    config: &GnConfig,
) -> Result<Solution, SolverError> {
    let mut ws = Workspace::new(graph, &initial, &config.ordering)?;
    gauss_newton_with(graph, &mut ws, initial, config)
}
