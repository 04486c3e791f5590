//! `graduated_non_convexity` — the third rung of the chapter's escalation
//! ladder (Yang, Antonante, Tzoumas and Carlone, RA-L 2020), as a wrapper
//! over Levenberg–Marquardt.
//!
//! **Which factors.** The factors whose kernel is Geman–McClure(c) or
//! TLS(c) are *annealed*; every other factor keeps its own kernel all the
//! way through (the paper's known inliers: priors, odometry, sightings under
//! L2). So the robust scope is chosen where the kernel is chosen: for the
//! Apartment, the scenes' `with_false_closure(…, KernelScope::LoopClosures)`
//! puts GM on the true and the false loop closure, as the chapter's factrs
//! listing does, and GNC anneals those two; `KernelScope::All` puts it on
//! every factor, and GNC anneals all of them (the paper's setting).
//! All annealed factors must share one family.
//!
//! **The outer loop** ([`GraduatedNonConvexity::step`] runs one iteration):
//!
//! ```text
//! 0. least squares: the annealed factors under L2, LM from the initial values
//!    μ₀ from e²_max = max over annealed factors of (eₖ/cₖ)²   (GncFamily::initial_mu)
//! 1. repeat: put the surrogate ρ_μ on every annealed factor and solve with LM
//!    from the current estimate;
//!    stop  GM:  once μ = 1 has been solved (the surrogate is GM itself)
//!          TLS: weights binary (within `weight_tolerance` of 0 or 1),
//!               or the surrogate cost changed by < `cost_tolerance` (relative)
//!          both: `max_iterations` outer iterations
//!    μ ← GM: max(1, μ/1.4),  TLS: 1.4 μ
//! ```
//!
//! **Per-factor weights as kernels.** The paper alternates a weighted least
//! squares solve (weights fixed) with the closed-form weight update
//! `wₖ = w_μ(eₖ)`. Here each annealed factor carries the surrogate kernel
//! `Kernel::GncGm { c, mu }` / `Kernel::GncTls { c, mu }`, whose IRLS weight
//! *is* that closed form. LM's first linearization at the current estimate
//! is therefore exactly the paper's weighted step, and LM's own re-weighting
//! continues that alternation at fixed μ until `Σ ρ_μ` stops decreasing —
//! one LM solve per μ, with LM's step control and acceptance test on a cost
//! (`Σ ρ_μ`) that is consistent with its weights. Changing kernels keeps the
//! [`Workspace`] valid, so the symbolic factorization is done once.
//!
//! ```
//! use springs_solver::{factors::LinearFactor, FactorGraph, Kernel, Values};
//! use springs_solver::optimizer::{graduated_non_convexity, GncConfig};
//! // Five readings of one scalar near 0 and one at 12σ, Geman–McClure on all
//! // but the first (which anchors the graph); start next to the outlier.
//! let gm = Kernel::geman_mcclure(1.0).unwrap();
//! let mut g = FactorGraph::new();
//! for (k, z) in [-1.2, -0.5, 0.1, 0.6, 1.0, 12.0].into_iter().enumerate() {
//!     let f = LinearFactor::new(&[0], &[1.0], z, 1.0).unwrap();
//!     g.add(if k == 0 { f.into() } else { springs_solver::Factor::from(f).with_kernel(gm) });
//! }
//! let s = graduated_non_convexity(&g, Values::from_scalars(vec![9.0]), &GncConfig::default()).unwrap();
//! assert!(s.values.scalars[0].abs() < 1.0); // among the inliers, not at 12
//! ```

use std::fmt;

use super::{
    LevenbergMarquardt, LmConfig, Progress, Report, Stepper, Trial, TrialMethod, Workspace,
};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::kernels::{GncFamily, Kernel, KernelError, Scale, MU_STEP};
use crate::variables::Values;

/// GNC's settings; each outer iteration is an LM solve with `lm`.
#[derive(Clone, Debug, PartialEq)]
pub struct GncConfig {
    pub lm: LmConfig,
    /// The annealing factor, > 1 (the paper's 1.4).
    pub mu_step: f64,
    /// Outer iterations after the least-squares start.
    pub max_iterations: usize,
    /// TLS: weights this close to 0 or 1 count as decided.
    pub weight_tolerance: f64,
    /// TLS: stop when the surrogate cost changes by less than this fraction.
    pub cost_tolerance: f64,
}

impl Default for GncConfig {
    fn default() -> Self {
        GncConfig {
            lm: LmConfig::default(),
            mu_step: MU_STEP,
            max_iterations: 100,
            weight_tolerance: 1e-4,
            cost_tolerance: 1e-5,
        }
    }
}

/// Why GNC stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GncTermination {
    Running,
    /// μ reached its final value and was solved (GM: μ = 1).
    MuFinal,
    /// TLS: every annealed weight is (nearly) 0 or 1.
    WeightsConverged,
    /// TLS: the surrogate cost stopped changing.
    CostConverged,
    /// The outer-iteration cap was reached.
    MaxIterations,
    /// TLS: at the least-squares solution every residual is already within
    /// `c/√2`, so least squares is the answer.
    AllInliers,
    /// No factor carries a GM or TLS kernel: the least-squares start was
    /// the whole solve.
    NothingToAnneal,
}

impl GncTermination {
    pub fn describe(&self) -> &'static str {
        match self {
            GncTermination::Running => "running",
            GncTermination::MuFinal => "converged: μ reached its final value",
            GncTermination::WeightsConverged => "converged: the weights are binary",
            GncTermination::CostConverged => "converged: the surrogate cost stopped changing",
            GncTermination::MaxIterations => "stopped at the outer-iteration cap",
            GncTermination::AllInliers => "every residual is an inlier at the least-squares start",
            GncTermination::NothingToAnneal => "no factor has a GM or TLS kernel to anneal",
        }
    }
}

/// One outer iteration: one LM solve.
#[derive(Clone, Debug, PartialEq)]
pub struct GncIteration {
    /// μ of the surrogate solved; `None` for the least-squares start.
    pub mu: Option<f64>,
    /// `Σ ρ` under this iteration's kernels at its result.
    pub cost: f64,
    /// Each annealed factor's weight at the result, parallel to
    /// [`GncReport::targets`].
    pub weights: Vec<f64>,
    /// The LM solve.
    pub lm: Report,
}

#[derive(Clone, Debug, PartialEq)]
pub struct GncReport {
    pub family: Option<GncFamily>,
    /// Indices of the annealed factors.
    pub targets: Vec<usize>,
    /// The least-squares start first, then one entry per μ.
    pub iterations: Vec<GncIteration>,
    pub termination: GncTermination,
}

impl GncReport {
    /// LM trials (linear solves) over every outer iteration.
    pub fn lm_trials(&self) -> usize {
        self.iterations.iter().map(|i| i.lm.iterations()).sum()
    }

    /// The μ values solved, in order.
    pub fn mu_schedule(&self) -> Vec<f64> {
        self.iterations.iter().filter_map(|i| i.mu).collect()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct GncSolution {
    pub values: Values,
    pub report: GncReport,
    /// Every factor's IRLS weight at the result under the kernel it was
    /// last solved with (1 for L2 factors).
    pub weights: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum GncError {
    Solver(SolverError),
    /// Two annealed factors ask for different families.
    MixedFamilies {
        first: usize,
        second: usize,
    },
    /// A setting out of range.
    BadConfig {
        what: &'static str,
        value: f64,
    },
}

impl fmt::Display for GncError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GncError::Solver(e) => write!(f, "{e}"),
            GncError::MixedFamilies { first, second } => write!(
                f,
                "factors {first} and {second} ask to be annealed towards different kernels \
                 (Geman–McClure and TLS); GNC anneals one family at a time"
            ),
            GncError::BadConfig { what, value } => {
                write!(f, "GNC setting {what} = {value} is out of range")
            }
        }
    }
}

impl std::error::Error for GncError {}

impl From<SolverError> for GncError {
    fn from(e: SolverError) -> Self {
        GncError::Solver(e)
    }
}

/// GNC as a state machine: [`step`](Self::step) runs one outer iteration
/// (one LM solve), so a figure can animate the annealing.
#[derive(Debug)]
pub struct GraduatedNonConvexity {
    config: GncConfig,
    family: Option<GncFamily>,
    /// (factor, its c).
    targets: Vec<(usize, Scale)>,
    graph: FactorGraph,
    workspace: Workspace,
    values: Values,
    /// The μ the next step solves at; `None` before the least-squares start.
    mu: Option<f64>,
    report: GncReport,
}

impl GraduatedNonConvexity {
    /// Validates the configuration and the graph, finds the factors to
    /// anneal and runs the symbolic analysis once.
    pub fn new(graph: &FactorGraph, initial: Values, config: GncConfig) -> Result<Self, GncError> {
        if !(config.mu_step.is_finite() && config.mu_step > 1.0) {
            return Err(GncError::BadConfig {
                what: "mu_step",
                value: config.mu_step,
            });
        }
        for (what, value) in [
            ("weight_tolerance", config.weight_tolerance),
            ("cost_tolerance", config.cost_tolerance),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(GncError::BadConfig { what, value });
            }
        }
        let mut family: Option<(GncFamily, usize)> = None;
        let mut targets = Vec::new();
        for (k, f) in graph.factors().iter().enumerate() {
            if let Some((fam, c)) = GncFamily::of(&f.kernel) {
                match family {
                    Some((first, at)) if first != fam => {
                        return Err(GncError::MixedFamilies {
                            first: at,
                            second: k,
                        })
                    }
                    None => family = Some((fam, k)),
                    _ => {}
                }
                targets.push((k, c));
            }
        }
        let mut workspace = Workspace::new(graph, &initial, &config.lm.ordering)?;
        workspace.set_schur(config.lm.schur);
        let family = family.map(|(f, _)| f);
        Ok(GraduatedNonConvexity {
            report: GncReport {
                family,
                targets: targets.iter().map(|t| t.0).collect(),
                iterations: Vec::new(),
                termination: GncTermination::Running,
            },
            config,
            family,
            targets,
            graph: graph.clone(),
            workspace,
            values: initial,
            mu: None,
        })
    }

    pub fn family(&self) -> Option<GncFamily> {
        self.family
    }

    /// The μ the next step will solve at (`None` before the least-squares
    /// start has run, and once GNC has stopped).
    pub fn mu(&self) -> Option<f64> {
        if self.is_done() {
            None
        } else {
            self.mu
        }
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    /// The graph with the kernels of the last solve (surrogates on the
    /// annealed factors).
    pub fn graph(&self) -> &FactorGraph {
        &self.graph
    }

    pub fn report(&self) -> &GncReport {
        &self.report
    }

    pub fn is_done(&self) -> bool {
        self.report.termination != GncTermination::Running
    }

    /// Runs one outer iteration. Returns it, or `None` once GNC has stopped.
    pub fn step(&mut self) -> Result<Option<&GncIteration>, SolverError> {
        if self.is_done() {
            return Ok(None);
        }
        let Some(mu) = self.mu else {
            return self.least_squares_start().map(Some);
        };
        if self.report.iterations.len() > self.config.max_iterations {
            self.report.termination = GncTermination::MaxIterations;
            return Ok(None);
        }
        let Some(family) = self.family else {
            self.report.termination = GncTermination::NothingToAnneal;
            return Ok(None);
        };
        for &(k, c) in &self.targets {
            let kernel = family.surrogate(c, mu).map_err(|e| bad_mu(&e, mu))?;
            set_kernel(&mut self.graph, k, kernel);
        }
        let previous = self.report.iterations.last().map(|i| i.cost);
        self.solve(Some(mu))?;
        let (cost, binary) = match self.report.iterations.last() {
            Some(it) => (
                it.cost,
                it.weights
                    .iter()
                    .all(|w| w.min(1.0 - w) <= self.config.weight_tolerance),
            ),
            None => (f64::NAN, false),
        };
        let outer = self.report.iterations.len() - 1;
        let termination = match family {
            GncFamily::GemanMcClure if family.is_final(mu) => Some(GncTermination::MuFinal),
            GncFamily::TruncatedLeastSquares if binary => Some(GncTermination::WeightsConverged),
            GncFamily::TruncatedLeastSquares
                if previous.is_some_and(|p| {
                    outer > 1 && (cost - p).abs() <= self.config.cost_tolerance * p.abs().max(1e-12)
                }) =>
            {
                Some(GncTermination::CostConverged)
            }
            _ if family.is_final(mu) => Some(GncTermination::MuFinal),
            _ if outer >= self.config.max_iterations => Some(GncTermination::MaxIterations),
            _ => None,
        };
        match termination {
            Some(t) => self.report.termination = t,
            None => self.mu = Some(family.next_mu(mu, self.config.mu_step)),
        }
        Ok(self.report.iterations.last())
    }

    /// Step 0: the annealed factors under L2, then μ₀.
    fn least_squares_start(&mut self) -> Result<&GncIteration, SolverError> {
        for &(k, _) in &self.targets {
            set_kernel(&mut self.graph, k, Kernel::L2);
        }
        self.solve(None)?;
        let Some(family) = self.family else {
            self.report.termination = GncTermination::NothingToAnneal;
            return self.last();
        };
        // μ₀ depends on e²/c² only: take the worst ratio over the targets.
        let ratio = self
            .targets
            .iter()
            .filter_map(|&(k, c)| self.graph.factor(k).map(|f| (f.error(&self.values), c)))
            .map(|(e, c)| (e / c.get()) * (e / c.get()))
            .fold(0.0, f64::max);
        let unit = Scale::new(1.0).map_err(|e| bad_mu(&e, 1.0))?;
        match family.initial_mu(unit, ratio) {
            Some(mu0) => self.mu = Some(mu0),
            None => {
                for &(k, c) in &self.targets {
                    set_kernel(&mut self.graph, k, family.target(c));
                }
                if let Some(it) = self.report.iterations.last_mut() {
                    it.weights = target_weights(&self.graph, &self.targets, &self.values);
                }
                self.report.termination = GncTermination::AllInliers;
            }
        }
        self.last()
    }

    fn last(&self) -> Result<&GncIteration, SolverError> {
        self.report.iterations.last().ok_or(SolverError::NonFinite {
            what: "the GNC iteration just solved",
        })
    }

    /// One LM solve of the current graph from the current values.
    fn solve(&mut self, mu: Option<f64>) -> Result<(), SolverError> {
        let lm = LevenbergMarquardt::new(
            &self.graph,
            &mut self.workspace,
            self.values.clone(),
            self.config.lm.clone(),
        )?;
        let solution = lm.run(&self.graph, &mut self.workspace)?;
        self.values = solution.values;
        self.report.iterations.push(GncIteration {
            mu,
            cost: self.graph.cost(&self.values),
            weights: target_weights(&self.graph, &self.targets, &self.values),
            lm: solution.report,
        });
        Ok(())
    }

    /// Steps until GNC stops.
    pub fn run(mut self) -> Result<GncSolution, GncError> {
        while self.step()?.is_some() {}
        Ok(self.finish())
    }

    /// The estimate, report and weights as they stand.
    pub fn finish(self) -> GncSolution {
        let weights = self
            .graph
            .factors()
            .iter()
            .map(|f| f.kernel.weight(f.error(&self.values)))
            .collect();
        GncSolution {
            values: self.values,
            report: self.report,
            weights,
        }
    }
}

impl Stepper for GraduatedNonConvexity {
    fn step(&mut self) -> Result<bool, SolverError> {
        Ok(GraduatedNonConvexity::step(self)?.is_some())
    }

    fn is_done(&self) -> bool {
        GraduatedNonConvexity::is_done(self)
    }

    fn values(&self) -> &Values {
        &self.values
    }

    fn graph(&self) -> &FactorGraph {
        &self.graph
    }

    /// The last stage's J under its surrogates (before any, J at the start).
    fn cost(&self) -> f64 {
        self.report
            .iterations
            .last()
            .map_or_else(|| self.graph.cost(&self.values), |it| it.cost)
    }

    fn trials(&self) -> (f64, Vec<&Trial>) {
        let its = &self.report.iterations;
        let initial = its
            .first()
            .map_or_else(|| self.graph.cost(&self.values), |it| it.lm.initial_cost);
        (initial, its.iter().flat_map(|it| &it.lm.trials).collect())
    }

    fn progress(&self) -> Progress {
        Progress::Stages {
            stages: self.report.iterations.len(),
            last_mu: self.report.iterations.last().and_then(|i| i.mu),
            next_mu: self.mu(),
            trials: self.report.lm_trials(),
            termination: self.report.termination,
        }
    }

    /// Back to `start` with the target kernels, before the least-squares
    /// stage; the workspace (its symbolic analysis) is kept.
    fn restart(&mut self, start: Values) -> Result<(), SolverError> {
        self.workspace.check(&self.graph, &start)?;
        if let Some(family) = self.family {
            for &(k, c) in &self.targets {
                set_kernel(&mut self.graph, k, family.target(c));
            }
        }
        self.values = start;
        self.mu = None;
        self.report.iterations.clear();
        self.report.termination = GncTermination::Running;
        Ok(())
    }

    /// GNC's workspace carries its own settings (Schur, ordering): none is
    /// handed on.
    fn into_workspace(self: Box<Self>) -> Option<Box<Workspace>> {
        None
    }
}

fn set_kernel(graph: &mut FactorGraph, k: usize, kernel: Kernel) {
    if let Some(f) = graph.factor_mut(k) {
        f.kernel = kernel;
    }
}

fn target_weights(graph: &FactorGraph, targets: &[(usize, Scale)], values: &Values) -> Vec<f64> {
    targets
        .iter()
        .map(|&(k, _)| {
            graph
                .factor(k)
                .map_or(f64::NAN, |f| f.kernel.weight(f.error(values)))
        })
        .collect()
}

/// A μ whose surrogate cannot be built: it (or its square) is not finite,
/// as when a residual of absurd size sets μ₀.
fn bad_mu(_: &KernelError, _mu: f64) -> SolverError {
    SolverError::NonFinite {
        what: "graduated non-convexity's μ",
    }
}

/// Solves `graph` from `initial` with graduated non-convexity over the
/// factors that carry a Geman–McClure or TLS kernel.
pub fn graduated_non_convexity(
    graph: &FactorGraph,
    initial: Values,
    config: &GncConfig,
) -> Result<GncSolution, GncError> {
    GraduatedNonConvexity::new(graph, initial, config.clone())?.run()
}
