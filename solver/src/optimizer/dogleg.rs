//! `dogleg` — Powell's dogleg: a trust region around the Gauss–Newton step.
//!
//! Each linearization gives two candidate steps, both from the model
//! `m(h) = J + gᵀh + ½ hᵀΩh` (g = b):
//!
//! ```text
//! h_gn = −Ω⁻¹ g                          the Gauss–Newton step
//! h_sd = −α D⁻¹ g,  α = gᵀD⁻¹g / (gᵀD⁻¹ Ω D⁻¹g)   the model's minimum along steepest descent
//! ```
//!
//! measured in the scaled norm `‖h‖_D = √(Σ Dₖ hₖ²)`, `D = diag Ω` clamped as
//! in Levenberg–Marquardt, so that a graph whose information is scaled by
//! 10¹² takes the same steps. Inside a radius Δ the step is `h_gn` when it
//! fits, else `h_sd` cut to the radius when even that leaves it, else the
//! point where the segment `h_sd → h_gn` crosses the radius. As in the
//! chapter's box, ϱ compares the actual decrease of J with the model's;
//! the trial is accepted when J went down, and
//!
//! ```text
//! ϱ > ¾:  Δ ← max(Δ, 3‖h‖_D)        ϱ < ¼:  Δ ← ¼‖h‖_D
//! ```
//!
//! A rejected trial costs a cost evaluation and no factorization: the two
//! candidates stay valid until the estimate moves. The first radius is
//! `‖h_gn‖_D`, so a graph Gauss–Newton solves is solved in Gauss–Newton's
//! steps. Convergence is declared on a full Gauss–Newton step whose
//! relative decrease is below the tolerance, or that is rejected while it
//! promised less than that (at a minimum, rounding can make J rise by a
//! hair); a step cut by the radius may decrease J little while far from a
//! minimum, so it never ends the solve.
//!
//! This is Springs' default back end ([`super::solve`]), chosen by
//! measurement against the chapter's Levenberg–Marquardt and Gauss–Newton;
//! the numbers are in [`super::solve`]'s module doc.
//!
//! ```
//! use springs_solver::{factors::LinearFactor, FactorGraph, Values};
//! use springs_solver::optimizer::{dogleg, DoglegConfig};
//! let mut g = FactorGraph::new();
//! g.add(LinearFactor::new(&[0], &[1.0], 2.0, 1.0).unwrap());
//! let s = dogleg(&g, Values::from_scalars(vec![0.0]), &DoglegConfig::default()).unwrap();
//! assert!((s.values.scalars[0] - 2.0).abs() < 1e-9);
//! ```

use super::stepper::{Iterate, Linearization};
use super::{Solution, Termination, Trial, TrialMethod, Workspace};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::ordering::Ordering;
use crate::variables::Values;

#[derive(Clone, Debug, PartialEq)]
pub struct DoglegConfig {
    /// Cap on trials (cost evaluations of a proposed step).
    pub max_iterations: usize,
    /// Stop when a full Gauss–Newton step decreases J by less than this
    /// fraction.
    pub relative_tolerance: f64,
    /// Stop when J falls to this value.
    pub absolute_tolerance: f64,
    /// Stop when ‖Δ‖ of an accepted step is below this.
    pub step_tolerance: f64,
    /// Stop when the radius (in the scaled norm) falls below this.
    pub min_radius: f64,
    pub min_diagonal: f64,
    pub max_diagonal: f64,
    /// Elimination ordering of the variables (fill-reducing by default).
    pub ordering: Ordering,
}

impl Default for DoglegConfig {
    fn default() -> Self {
        DoglegConfig {
            max_iterations: 100,
            relative_tolerance: 1e-10,
            absolute_tolerance: 1e-24,
            step_tolerance: 1e-12,
            min_radius: 1e-12,
            min_diagonal: 1e-6,
            max_diagonal: 1e32,
            ordering: Ordering::Amd,
        }
    }
}

/// Which of the dogleg's three steps a trial took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Leg {
    GaussNewton,
    SteepestDescent,
    Dogleg,
}

/// The two candidate steps at one linearization, and what the model needs
/// of them.
#[derive(Clone, Debug, Default)]
struct Candidates {
    gn: Vec<f64>,
    omega_gn: Vec<f64>,
    sd: Vec<f64>,
    omega_sd: Vec<f64>,
    scale: Vec<f64>,
    gn_norm: f64,
    sd_norm: f64,
}

/// Powell's dogleg as a state machine: [`step`](Self::step) runs one trial.
#[derive(Clone, Debug)]
pub struct Dogleg {
    config: DoglegConfig,
    at: Iterate,
    /// Δ, in the scaled norm; `None` until the first linearization.
    radius: Option<f64>,
    /// What the workspace holds for `at.values` ([`Ready`](Linearization::Ready):
    /// the candidates belong to it).
    linearization: Linearization,
    candidates: Candidates,
    step: Vec<f64>,
    omega_step: Vec<f64>,
}

impl Dogleg {
    /// Checks the start and linearizes there (one pass: the initial cost is
    /// bit for bit `graph.cost(&initial)`).
    pub fn new(
        graph: &FactorGraph,
        workspace: &mut Workspace,
        initial: Values,
        config: DoglegConfig,
    ) -> Result<Self, SolverError> {
        workspace.check(graph, &initial)?;
        let cost = workspace.linearize_unchecked(graph, &initial);
        Ok(Dogleg {
            at: Iterate::start(initial, cost, workspace, config.max_iterations)?,
            config,
            radius: None,
            linearization: Linearization::Adopted,
            candidates: Candidates::default(),
            step: Vec::new(),
            omega_step: Vec::new(),
        })
    }

    /// The trust-region radius Δ the next trial uses (scaled norm).
    pub fn radius(&self) -> Option<f64> {
        self.radius
    }

    /// Linearizes at the current estimate (unless the workspace holds it)
    /// and computes both candidate steps.
    fn linearize(&mut self, graph: &FactorGraph, ws: &mut Workspace) -> Result<(), SolverError> {
        if std::mem::replace(&mut self.linearization, Linearization::Stale)
            == Linearization::Adopted
        {
            ws.check_linearization()?;
        } else {
            ws.linearize(graph, &self.at.values)?;
        }
        let (lo, hi) = (self.config.min_diagonal, self.config.max_diagonal);
        let c = &mut self.candidates;
        let omega = &ws.normal.omega;
        c.scale.clear();
        c.scale.extend(
            ws.pattern()
                .diagonal_slots()
                .iter()
                .map(|&s| omega[s].clamp(lo, hi)),
        );
        // A singular Ω (a landmark seen along one bearing, a free gauge
        // direction the priors pin only weakly) still has a descent step:
        // damp it by a hair of its own diagonal.
        if ws.solve(None).is_err() {
            let damping: Vec<f64> = c.scale.iter().map(|d| 1e-9 * d).collect();
            ws.solve(Some(&damping))?;
        }
        c.gn.clone_from(&ws.delta);
        let n = c.gn.len();
        c.omega_gn.resize(n, 0.0);
        ws.normal.omega_times(ws.pattern(), &c.gn, &mut c.omega_gn);

        // Steepest descent in the scaled metric: p = −D⁻¹g, minimized along.
        let g = &ws.normal.b;
        c.sd.clear();
        c.sd.extend(g.iter().zip(&c.scale).map(|(g, d)| -g / d));
        c.omega_sd.resize(n, 0.0);
        ws.normal.omega_times(ws.pattern(), &c.sd, &mut c.omega_sd);
        let g_dinv_g: f64 = g.iter().zip(&c.scale).map(|(g, d)| g * g / d).sum();
        let curvature: f64 = dot(&c.sd, &c.omega_sd);
        let alpha = if curvature > 0.0 {
            g_dinv_g / curvature
        } else {
            0.0
        };
        c.sd.iter_mut().for_each(|v| *v *= alpha);
        c.omega_sd.iter_mut().for_each(|v| *v *= alpha);
        c.gn_norm = scaled_norm(&c.gn, &c.scale);
        c.sd_norm = scaled_norm(&c.sd, &c.scale);
        if self.radius.is_none() {
            self.radius = Some(c.gn_norm.max(self.config.min_radius));
        }
        self.linearization = Linearization::Ready;
        Ok(())
    }

    /// The step inside radius `r`, into `self.step` and `self.omega_step`.
    fn choose(&mut self, r: f64) -> Leg {
        let c = &self.candidates;
        let (leg, beta, sd_factor) = if c.gn_norm <= r {
            (Leg::GaussNewton, 1.0, 0.0)
        } else if c.sd_norm >= r || c.sd_norm == 0.0 {
            let t = if c.sd_norm > 0.0 { r / c.sd_norm } else { 0.0 };
            (Leg::SteepestDescent, 0.0, t)
        } else {
            // ‖h_sd + β(h_gn − h_sd)‖_D = r, β ∈ (0, 1).
            let (mut a, mut b, mut cc) = (0.0, 0.0, 0.0);
            for ((gn, sd), d) in c.gn.iter().zip(&c.sd).zip(&c.scale) {
                let diff = gn - sd;
                a += d * diff * diff;
                b += 2.0 * d * sd * diff;
                cc += d * sd * sd;
            }
            cc -= r * r;
            let disc = (b * b - 4.0 * a * cc).max(0.0).sqrt();
            // The root in (0, 1), in the form that does not cancel.
            let beta = if b >= 0.0 {
                -2.0 * cc / (b + disc)
            } else {
                (disc - b) / (2.0 * a)
            };
            (
                Leg::Dogleg,
                beta.clamp(0.0, 1.0),
                1.0 - beta.clamp(0.0, 1.0),
            )
        };
        let n = c.gn.len();
        self.step.resize(n, 0.0);
        self.omega_step.resize(n, 0.0);
        for k in 0..n {
            self.step[k] = beta * c.gn[k] + sd_factor * c.sd[k];
            self.omega_step[k] = beta * c.omega_gn[k] + sd_factor * c.omega_sd[k];
        }
        leg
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
        if self.linearization != Linearization::Ready {
            self.linearize(graph, ws)?;
        }
        let radius = self.radius.unwrap_or(self.config.min_radius);
        let leg = self.choose(radius);

        // m(0) − m(h) = −gᵀh − ½ hᵀΩh.
        let g = &ws.normal.b;
        let predicted = -dot(g, &self.step) - 0.5 * dot(&self.step, &self.omega_step);
        let step_norm = self.step.iter().map(|d| d * d).sum::<f64>().sqrt();
        let scaled = scaled_norm(&self.step, &self.candidates.scale);
        ws.delta.clone_from(&self.step);
        ws.retract_trial(&self.at.values);
        let trial_cost = graph.cost(&ws.trial);
        if trial_cost.is_nan() {
            return Err(SolverError::NonFinite {
                what: "the cost after a step",
            });
        }
        let gain_ratio = if predicted > 0.0 {
            (self.at.cost - trial_cost) / predicted
        } else {
            0.0
        };
        let accepted = trial_cost < self.at.cost;
        let trial = Trial {
            iteration: self.at.report.trials.len() + 1,
            cost_before: self.at.cost,
            cost: trial_cost,
            accepted,
            lambda: radius,
            step_norm,
            gain_ratio,
        };
        self.at.report.trials.push(trial);

        let mut next = radius;
        if gain_ratio > 0.75 {
            next = next.max(3.0 * scaled);
        } else if gain_ratio < 0.25 {
            next = 0.25 * scaled;
        }
        self.radius = Some(next);

        if accepted {
            let decrease = (self.at.cost - trial_cost) / self.at.cost;
            std::mem::swap(&mut self.at.values, &mut ws.trial);
            self.at.cost = trial_cost;
            self.linearization = Linearization::Stale;
            if leg == Leg::GaussNewton && decrease < self.config.relative_tolerance {
                self.at.report.termination = Termination::Converged;
            } else if step_norm < self.config.step_tolerance {
                self.at.report.termination = Termination::SmallStep;
            } else if self.at.cost <= self.config.absolute_tolerance {
                self.at.report.termination = Termination::ZeroCost;
            }
        } else if leg == Leg::GaussNewton
            && predicted <= self.config.relative_tolerance * self.at.cost
        {
            // The full Gauss–Newton step promises less than the tolerance
            // and rounding took even that: the estimate is at the minimum.
            self.at.report.termination = Termination::Converged;
        } else if next < self.config.min_radius {
            self.at.report.termination = Termination::TrustRegionTooSmall;
        }
        Ok(Some(trial))
    }
}

impl TrialMethod for Dogleg {
    type Config = DoglegConfig;

    fn start(
        graph: &FactorGraph,
        workspace: &mut Workspace,
        initial: Values,
        config: DoglegConfig,
    ) -> Result<Self, SolverError> {
        Dogleg::new(graph, workspace, initial, config)
    }

    fn config(&self) -> &DoglegConfig {
        &self.config
    }

    fn ordering(config: &DoglegConfig) -> &Ordering {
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

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn scaled_norm(h: &[f64], scale: &[f64]) -> f64 {
    h.iter()
        .zip(scale)
        .map(|(h, d)| d * h * h)
        .sum::<f64>()
        .sqrt()
}

/// Solves `graph` from `initial` with Powell's dogleg.
pub fn dogleg(
    graph: &FactorGraph,
    initial: Values,
    config: &DoglegConfig,
) -> Result<Solution, SolverError> {
    let mut ws = Workspace::new(graph, &initial, &config.ordering)?;
    Dogleg::new(graph, &mut ws, initial, config.clone())?.run(graph, &mut ws)
}
