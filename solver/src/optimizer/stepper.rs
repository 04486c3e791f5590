//! One interface for stepping a solve: Gauss–Newton, the chapter's
//! Levenberg–Marquardt, Powell's dogleg and graduated non-convexity, so a
//! figure replays any of them without knowing which it runs.
//!
//! Two layers, as the algorithms have two shapes:
//! - a [`TrialMethod`] (GN, LM, dogleg) runs one *trial* over a graph and a
//!   [`Workspace`] it is lent, and shares one [`Iterate`] — the estimate,
//!   its J and the trial log — so the accessors are written once;
//! - a [`Stepper`] owns its problem and steps alone: [`Bound`] lends a
//!   trial method its own graph and workspace, and
//!   [`GraduatedNonConvexity`](super::GraduatedNonConvexity), which owns a
//!   graph already (its surrogates change the kernels), steps one stage of
//!   its μ schedule at a time.
//!
//! ```
//! use springs_solver::{factors::LinearFactor, FactorGraph, Values};
//! use springs_solver::optimizer::{Bound, LevenbergMarquardt, LmConfig, Progress, Stepper};
//! let mut g = FactorGraph::new();
//! g.add(LinearFactor::new(&[0], &[1.0], 2.0, 1.0).unwrap());
//! let lm = Bound::<LevenbergMarquardt>::new(g, Values::from_scalars(vec![0.0]), LmConfig::default());
//! let mut s: Box<dyn Stepper> = Box::new(lm.unwrap());
//! while s.step().unwrap() {}
//! assert!((s.values().scalars[0] - 2.0).abs() < 1e-6 && s.is_done());
//! assert!(matches!(s.progress(), Progress::Trials { trials: 1.., .. }));
//! //! ```

use super::{Report, Solution, Termination, Trial, Workspace};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::ordering::Ordering;
use crate::variables::Values;

use super::GncTermination;

/// Where a trial method stands: the estimate, its J, every trial so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Iterate {
    pub(super) values: Values,
    pub(super) cost: f64,
    pub(super) report: Report,
}

impl Iterate {
    /// Starts at `values` with cost `cost` over `ws`'s pattern, reserving
    /// room for `trials` trials (the log never reallocates mid-solve); a
    /// start whose cost is not finite is refused.
    pub(super) fn start(
        values: Values,
        cost: f64,
        ws: &Workspace,
        trials: usize,
    ) -> Result<Iterate, SolverError> {
        if !cost.is_finite() {
            return Err(SolverError::NonFinite {
                what: "the cost at the initial estimate",
            });
        }
        let mut report = Report::new(cost, ws.pattern().nnz(), ws.cholesky().nnz_l());
        report.trials.reserve(trials.min(MAX_RESERVED_TRIALS));
        Ok(Iterate {
            values,
            cost,
            report,
        })
    }
}

impl Iterate {
    /// Whether another trial may run: the method has not stopped, is under
    /// its cap of trials and J is above `zero`. When not, says why in the
    /// report.
    pub(super) fn another_trial(&mut self, max_trials: usize, zero: f64) -> bool {
        let report = &mut self.report;
        if report.termination != Termination::Running {
            return false;
        }
        if report.trials.len() >= max_trials {
            report.termination = Termination::MaxIterations;
        } else if self.cost <= zero {
            report.termination = Termination::ZeroCost;
        }
        report.termination == Termination::Running
    }
}

/// No trial log reserves more than this up front.
const MAX_RESERVED_TRIALS: usize = 1000;

/// What the workspace holds for the current estimate (the trial methods'
/// one piece of state about linearization).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Linearization {
    /// Nothing for this estimate: linearize before the next solve.
    Stale,
    /// The linearization at this estimate, made while it was evaluated
    /// (at the start, or by LM's fused trial), still to be checked.
    Adopted,
    /// Linearized and prepared (LM's damping diagonal, dogleg's two
    /// candidate steps): a further trial at this estimate reuses it.
    Ready,
}

/// A method that runs one trial at a time over a lent graph and workspace.
pub trait TrialMethod: Sized {
    type Config: Clone;

    /// Checks the start and prepares the first trial.
    fn start(
        graph: &FactorGraph,
        workspace: &mut Workspace,
        initial: Values,
        config: Self::Config,
    ) -> Result<Self, SolverError>;

    /// The configuration it was started with.
    fn config(&self) -> &Self::Config;

    /// The ordering its workspace is built with.
    fn ordering(config: &Self::Config) -> &Ordering;

    /// One trial, or `None` once the method has stopped.
    fn trial(
        &mut self,
        graph: &FactorGraph,
        workspace: &mut Workspace,
    ) -> Result<Option<Trial>, SolverError>;

    fn iterate(&self) -> &Iterate;

    fn into_iterate(self) -> Iterate;

    fn values(&self) -> &Values {
        &self.iterate().values
    }

    fn cost(&self) -> f64 {
        self.iterate().cost
    }

    fn report(&self) -> &Report {
        &self.iterate().report
    }

    fn is_done(&self) -> bool {
        self.iterate().report.termination != Termination::Running
    }

    /// Trials until the method stops.
    fn run(mut self, graph: &FactorGraph, ws: &mut Workspace) -> Result<Solution, SolverError> {
        while self.trial(graph, ws)?.is_some() {}
        Ok(self.finish())
    }

    /// The estimate and report as they stand.
    fn finish(self) -> Solution {
        let it = self.into_iterate();
        Solution {
            values: it.values,
            report: it.report,
        }
    }
}

/// Where a solve stands, for a caller to put in words.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Progress {
    /// A trial method: trials so far, and why it stopped (`Running` if it
    /// has not).
    Trials {
        trials: usize,
        termination: Termination,
    },
    /// Graduated non-convexity: stages solved, the μ of the last one
    /// (`None`: the least-squares start), the μ the next solves at, LM
    /// trials over every stage, why it stopped.
    Stages {
        stages: usize,
        last_mu: Option<f64>,
        next_mu: Option<f64>,
        trials: usize,
        termination: GncTermination,
    },
}

/// A solve that owns its problem and advances one step at a time: a
/// GN, LM or dogleg trial, or one GNC stage.
pub trait Stepper {
    /// One step; `false` once the solve has stopped.
    fn step(&mut self) -> Result<bool, SolverError>;

    fn is_done(&self) -> bool;

    fn values(&self) -> &Values;

    /// The graph whose kernels define the current J (for GNC, the
    /// surrogates of the stage last solved).
    fn graph(&self) -> &FactorGraph;

    /// J = Σ ρ(eₖ) under [`graph`](Self::graph)'s kernels.
    fn cost(&self) -> f64;

    /// J before the first trial, and every trial so far in order (for GNC
    /// each stage's trials follow the last's, under its own surrogate).
    fn trials(&self) -> (f64, Vec<&Trial>);

    fn progress(&self) -> Progress;

    /// Back to `start`, keeping the symbolic analysis.
    fn restart(&mut self, start: Values) -> Result<(), SolverError>;

    /// The workspace, for a next solve of the same topology to reuse.
    fn into_workspace(self: Box<Self>) -> Option<Box<Workspace>>;
}

/// A trial method with its own graph and workspace.
#[derive(Debug)]
pub struct Bound<M> {
    graph: FactorGraph,
    workspace: Box<Workspace>,
    method: M,
}

impl<M: TrialMethod> Bound<M> {
    /// Builds the workspace (the symbolic analysis) and starts at `initial`.
    pub fn new(
        graph: FactorGraph,
        initial: Values,
        config: M::Config,
    ) -> Result<Self, SolverError> {
        let workspace = Box::new(Workspace::new(&graph, &initial, M::ordering(&config))?);
        Bound::with_workspace(graph, workspace, initial, config)
    }

    /// Starts at `initial` in a workspace made for `graph`'s topology.
    pub fn with_workspace(
        graph: FactorGraph,
        mut workspace: Box<Workspace>,
        initial: Values,
        config: M::Config,
    ) -> Result<Self, SolverError> {
        let method = M::start(&graph, &mut workspace, initial, config)?;
        Ok(Bound {
            graph,
            workspace,
            method,
        })
    }

    pub fn method(&self) -> &M {
        &self.method
    }
}

impl<M: TrialMethod> Stepper for Bound<M> {
    fn step(&mut self) -> Result<bool, SolverError> {
        Ok(self
            .method
            .trial(&self.graph, &mut self.workspace)?
            .is_some())
    }

    fn is_done(&self) -> bool {
        self.method.is_done()
    }

    fn values(&self) -> &Values {
        self.method.values()
    }

    fn graph(&self) -> &FactorGraph {
        &self.graph
    }

    fn cost(&self) -> f64 {
        self.method.cost()
    }

    fn trials(&self) -> (f64, Vec<&Trial>) {
        let report = self.method.report();
        (report.initial_cost, report.trials.iter().collect())
    }

    fn progress(&self) -> Progress {
        let report = self.method.report();
        Progress::Trials {
            trials: report.trials.len(),
            termination: report.termination,
        }
    }

    fn restart(&mut self, start: Values) -> Result<(), SolverError> {
        let config = self.method.config().clone();
        self.method = M::start(&self.graph, &mut self.workspace, start, config)?;
        Ok(())
    }

    fn into_workspace(self: Box<Self>) -> Option<Box<Workspace>> {
        Some(self.workspace)
    }
}
