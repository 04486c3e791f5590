//! `levenberg_marquardt` — the chapter's third algorithm box.
//!
//! Solve `(Ω + λ D) Δ = −b` with `D = diag Ω` (Marquardt's scaling, clamped
//! to `[min_diagonal, max_diagonal]` so that a direction with no information
//! still gets some damping), compare the actual decrease with the one the
//! linear model predicted,
//!
//! ```text
//! ϱ = (J(y) − J(y ⊞ Δ)) / (½ Δᵀ(λ D Δ − b)),
//! ```
//!
//! accept when the cost went down (`λ ← λ·max(⅓, 1 − (2ϱ − 1)³)`), else
//! reject and `λ ← 10λ`. A rejected trial re-solves with the same Ω.
//!
//! ```
//! use springs_solver::{factors::LinearFactor, FactorGraph, Values};
//! use springs_solver::optimizer::{levenberg_marquardt, LmConfig};
//! let mut g = FactorGraph::new();
//! g.add(LinearFactor::new(&[0], &[1.0], 2.0, 1.0).unwrap());
//! let s = levenberg_marquardt(&g, Values::from_scalars(vec![0.0]), &LmConfig::default()).unwrap();
//! assert!((s.values.scalars[0] - 2.0).abs() < 1e-6);
//! ```

use super::stepper::{Iterate, Linearization};
use super::{Solution, Termination, Trial, TrialMethod, Workspace};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::ordering::Ordering;
use crate::variables::Values;

#[derive(Clone, Debug, PartialEq)]
pub struct LmConfig {
    /// Cap on trials (linear solves), accepted or rejected.
    pub max_iterations: usize,
    /// Stop when an accepted step decreases J by less than this fraction.
    pub relative_tolerance: f64,
    /// Stop when J falls to this value.
    pub absolute_tolerance: f64,
    /// Stop when ‖Δ‖ of an accepted step is below this.
    pub step_tolerance: f64,
    pub lambda_initial: f64,
    pub lambda_min: f64,
    pub lambda_max: f64,
    pub min_diagonal: f64,
    pub max_diagonal: f64,
    /// Elimination ordering of the variables (fill-reducing by default).
    pub ordering: Ordering,
    /// Solve each step through the Schur complement of the landmarks.
    pub schur: bool,
}

impl Default for LmConfig {
    fn default() -> Self {
        LmConfig {
            max_iterations: 100,
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-24,
            step_tolerance: 1e-12,
            lambda_initial: 1e-3,
            lambda_min: 1e-12,
            lambda_max: 1e12,
            min_diagonal: 1e-6,
            max_diagonal: 1e32,
            ordering: Ordering::Amd,
            schur: false,
        }
    }
}

/// Levenberg–Marquardt as a state machine: [`trial`](TrialMethod::trial)
/// runs one trial, so a figure can animate iterations.
#[derive(Clone, Debug)]
pub struct LevenbergMarquardt {
    config: LmConfig,
    at: Iterate,
    lambda: f64,
    /// What the workspace holds for `at.values`. After an accepted trial it
    /// is [`Adopted`](Linearization::Adopted) when that trial was evaluated
    /// by linearizing it (cost and linearization from one pass), which LM
    /// does whenever the trial before was accepted too (the next is likely
    /// to be); after a rejected one, [`Ready`](Linearization::Ready).
    linearization: Linearization,
    scaled_diagonal: Vec<f64>,
    /// λ·D for the current trial (kept to reuse its allocation).
    damping: Vec<f64>,
}

impl LevenbergMarquardt {
    /// Checks the start and linearizes there: the first trial uses that
    /// linearization, and its cost is the initial cost (bit for bit
    /// `graph.cost(&initial)`, one pass instead of two).
    pub fn new(
        graph: &FactorGraph,
        workspace: &mut Workspace,
        initial: Values,
        config: LmConfig,
    ) -> Result<Self, SolverError> {
        workspace.check(graph, &initial)?;
        let cost = workspace.linearize_unchecked(graph, &initial);
        Ok(LevenbergMarquardt {
            lambda: config.lambda_initial,
            at: Iterate::start(initial, cost, workspace, config.max_iterations)?,
            config,
            linearization: Linearization::Adopted,
            scaled_diagonal: Vec::new(),
            damping: Vec::new(),
        })
    }

    pub fn lambda(&self) -> f64 {
        self.lambda
    }

    /// Runs one trial. Returns it, or `None` once the optimizer has stopped.
    pub fn step(
        &mut self,
        graph: &FactorGraph,
        ws: &mut Workspace,
    ) -> Result<Option<Trial>, SolverError> {
        let (cap, zero) = (self.config.max_iterations, self.config.absolute_tolerance);
        if !self.at.another_trial(cap, zero) {
            return Ok(None);
        }
        let at = &mut self.at;
        // A fresh linearization also evaluates the next trial by
        // linearizing it; a re-solve at a rejected point by its cost alone.
        let fuse = self.linearization != Linearization::Ready;
        if fuse {
            if std::mem::replace(&mut self.linearization, Linearization::Stale)
                == Linearization::Adopted
            {
                ws.check_linearization()?;
            } else {
                ws.linearize(graph, &at.values)?;
            }
            let (lo, hi) = (self.config.min_diagonal, self.config.max_diagonal);
            let omega = &ws.normal.omega;
            self.scaled_diagonal.clear();
            self.scaled_diagonal.extend(
                ws.pattern()
                    .diagonal_slots()
                    .iter()
                    .map(|&s| omega[s].clamp(lo, hi)),
            );
            self.linearization = Linearization::Ready;
        }
        let lambda = self.lambda;
        self.damping.clear();
        self.damping
            .extend(self.scaled_diagonal.iter().map(|d| lambda * d));
        let add = &self.damping;
        ws.solve(Some(add))?;

        // Predicted decrease of the damped model: ½ Δᵀ(λ D Δ − b).
        let predicted: f64 = 0.5
            * ws.delta
                .iter()
                .zip(add)
                .zip(&ws.normal.b)
                .map(|((d, a), b)| d * (a * d - b))
                .sum::<f64>();
        let step_norm = ws.delta.iter().map(|d| d * d).sum::<f64>().sqrt();
        ws.retract_trial(&at.values);
        let trial_cost = if fuse {
            ws.linearize_trial(graph)
        } else {
            graph.cost(&ws.trial)
        };
        if trial_cost.is_nan() {
            return Err(SolverError::NonFinite {
                what: "the cost after a step",
            });
        }
        let gain_ratio = if predicted > 0.0 {
            (at.cost - trial_cost) / predicted
        } else {
            0.0
        };
        let accepted = trial_cost < at.cost;
        let trial = Trial {
            iteration: at.report.trials.len() + 1,
            cost_before: at.cost,
            cost: trial_cost,
            accepted,
            lambda,
            step_norm,
            gain_ratio,
        };
        at.report.trials.push(trial);

        if accepted {
            let decrease = (at.cost - trial_cost) / at.cost;
            std::mem::swap(&mut at.values, &mut ws.trial);
            at.cost = trial_cost;
            self.linearization = if fuse {
                ws.adopt_trial_linearization();
                Linearization::Adopted
            } else {
                Linearization::Stale
            };
            let factor = (1.0 - (2.0 * gain_ratio - 1.0).powi(3)).max(1.0 / 3.0);
            self.lambda = (self.lambda * factor).max(self.config.lambda_min);
            if decrease < self.config.relative_tolerance {
                at.report.termination = Termination::Converged;
            } else if step_norm < self.config.step_tolerance {
                at.report.termination = Termination::SmallStep;
            } else if at.cost <= self.config.absolute_tolerance {
                at.report.termination = Termination::ZeroCost;
            }
        } else {
            self.lambda *= 10.0;
            if self.lambda > self.config.lambda_max {
                at.report.termination = Termination::LambdaTooLarge;
            }
        }
        Ok(Some(trial))
    }
}

impl TrialMethod for LevenbergMarquardt {
    type Config = LmConfig;

    fn start(
        graph: &FactorGraph,
        workspace: &mut Workspace,
        initial: Values,
        config: LmConfig,
    ) -> Result<Self, SolverError> {
        LevenbergMarquardt::new(graph, workspace, initial, config)
    }

    fn config(&self) -> &LmConfig {
        &self.config
    }

    fn ordering(config: &LmConfig) -> &Ordering {
        &config.ordering
    }

    fn trial(
        &mut self,
        graph: &FactorGraph,
        workspace: &mut Workspace,
    ) -> Result<Option<Trial>, SolverError> {
        self.step(graph, workspace)
    }

    fn iterate(&self) -> &Iterate {
        &self.at
    }

    fn into_iterate(self) -> Iterate {
        self.at
    }
}

/// Solves `graph` from `initial` with Levenberg–Marquardt.
pub fn levenberg_marquardt(
    graph: &FactorGraph,
    initial: Values,
    config: &LmConfig,
) -> Result<Solution, SolverError> {
    let mut ws = Workspace::new(graph, &initial, &config.ordering)?;
    ws.set_schur(config.schur);
    LevenbergMarquardt::new(graph, &mut ws, initial, config.clone())?.run(graph, &mut ws)
}
