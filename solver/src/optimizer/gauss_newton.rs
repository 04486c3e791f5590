//! `gauss_newton` — the chapter's second algorithm box: linearize, solve
//! `Ω Δ = −b`, retract, until the relative decrease of J is below tolerance.
//! No damping: a step may raise the cost, and Gauss–Newton takes it anyway.

use super::stepper::Iterate;
use super::{Solution, Termination, Trial, TrialMethod, Workspace};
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

/// Gauss–Newton as a state machine: [`trial`](TrialMethod::trial) takes
/// one undamped step.
#[derive(Clone, Debug)]
pub struct GaussNewton {
    config: GnConfig,
    at: Iterate,
}

impl TrialMethod for GaussNewton {
    type Config = GnConfig;

    fn start(
        graph: &FactorGraph,
        ws: &mut Workspace,
        initial: Values,
        config: GnConfig,
    ) -> Result<Self, SolverError> {
        ws.check(graph, &initial)?;
        let cost = graph.cost(&initial);
        Ok(GaussNewton {
            at: Iterate::start(initial, cost, ws, config.max_iterations)?,
            config,
        })
    }

    fn config(&self) -> &GnConfig {
        &self.config
    }

    fn ordering(config: &GnConfig) -> &Ordering {
        &config.ordering
    }

    fn trial(
        &mut self,
        graph: &FactorGraph,
        ws: &mut Workspace,
    ) -> Result<Option<Trial>, SolverError> {
        let (cap, zero) = (self.config.max_iterations, self.config.absolute_tolerance);
        if !self.at.another_trial(cap, zero) {
            return Ok(None);
        }
        let at = &mut self.at;
        ws.linearize(graph, &at.values)?;
        ws.solve(None)?;
        let predicted: f64 = -0.5
            * ws.delta
                .iter()
                .zip(&ws.normal.b)
                .map(|(d, b)| d * b)
                .sum::<f64>();
        let step_norm = ws.delta.iter().map(|d| d * d).sum::<f64>().sqrt();
        ws.retract_trial(&at.values);
        std::mem::swap(&mut at.values, &mut ws.trial);
        let new_cost = graph.cost(&at.values);
        if !new_cost.is_finite() {
            return Err(SolverError::NonFinite {
                what: "the cost after a Gauss–Newton step",
            });
        }
        let trial = Trial {
            iteration: at.report.trials.len() + 1,
            cost_before: at.cost,
            cost: new_cost,
            accepted: true,
            lambda: 0.0,
            step_norm,
            gain_ratio: if predicted > 0.0 {
                (at.cost - new_cost) / predicted
            } else {
                0.0
            },
        };
        at.report.trials.push(trial);
        let relative = (at.cost - new_cost).abs() / at.cost;
        at.cost = new_cost;
        if relative < self.config.relative_tolerance {
            at.report.termination = Termination::Converged;
        }
        Ok(Some(trial))
    }

    fn iterate(&self) -> &Iterate {
        &self.at
    }

    fn into_iterate(self) -> Iterate {
        self.at
    }
}

/// Solves `graph` from `initial` with Gauss–Newton in a given workspace.
pub fn gauss_newton_with(
    graph: &FactorGraph,
    ws: &mut Workspace,
    initial: Values,
    config: &GnConfig,
) -> Result<Solution, SolverError> {
    GaussNewton::start(graph, ws, initial, config.clone())?.run(graph, ws)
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
