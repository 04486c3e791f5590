//! One solve of one graph from one start, replayable a step at a time.
//!
//! A kernel back end (`l2`, `huber`, `cauchy`, `gm`, `dcs`) is one
//! Levenberg–Marquardt solve and a step is one LM trial. Graduated
//! non-convexity (`gnc-gm`) is a sequence of LM solves, one per μ of its
//! schedule, and a step is one of those *stages*: the least-squares start,
//! then each surrogate from nearly convex down to Geman–McClure itself.

use springs_scenes::apartment::initial_estimate;
use springs_scenes::outliers::{inject_false_closure, FalseClosure};
use springs_scenes::scene::Scene;
use springs_solver::optimizer::{
    BackEnd, GncConfig, GncTermination, GraduatedNonConvexity, LevenbergMarquardt, LmConfig,
    Termination, Trial, Workspace,
};
use springs_solver::{FactorGraph, Values};

use super::error::SmootherError;
use super::settings::{Settings, StartName};
use super::workspaces::Workspaces;
use super::Readouts;

/// A factor whose IRLS weight is below this pulls with less than a
/// hundredth of its least-squares pull: the tiles count it as switched off
/// (Geman–McClure(1) beyond 3σ, Cauchy(1) beyond 10σ, Huber(1) beyond 100σ).
pub(crate) const SWITCHED_OFF: f64 = 0.01;

/// The optimizer behind a run.
enum Solve {
    Lm {
        workspace: Box<Workspace>,
        lm: Box<LevenbergMarquardt>,
    },
    Gnc(Box<GraduatedNonConvexity>),
}

impl Solve {
    fn new(
        graph: &FactorGraph,
        start: &Values,
        back_end: BackEnd,
        workspaces: &mut Workspaces,
    ) -> Result<Solve, SmootherError> {
        if back_end.is_gnc() {
            let gnc = GraduatedNonConvexity::new(graph, start.clone(), GncConfig::default())?;
            return Ok(Solve::Gnc(Box::new(gnc)));
        }
        let config = LmConfig::default();
        let mut workspace = workspaces.take(graph, start, &config.ordering)?;
        let lm = LevenbergMarquardt::new(graph, &mut workspace, start.clone(), config)?;
        Ok(Solve::Lm {
            workspace,
            lm: Box::new(lm),
        })
    }
}

pub(crate) struct Run {
    pub(crate) scene: Scene,
    pub(crate) false_factor: Option<usize>,
    start: Values,
    back_end: BackEnd,
    solve: Solve,
}

impl Run {
    /// Builds the run's graph, its start (`start`, built from the graph: the
    /// bad start relocalizes through its false closure) and its solver,
    /// taking a kept workspace when one matches the graph's topology.
    pub(crate) fn new(
        base: &Scene,
        settings: &Settings,
        start: StartName,
        workspaces: &mut Workspaces,
    ) -> Result<Run, SmootherError> {
        let mut scene = base.clone();
        let false_factor = if settings.inject {
            let spec = FalseClosure {
                error: settings.lie,
                ..FalseClosure::default()
            };
            Some(inject_false_closure(&mut scene, &spec)?)
        } else {
            None
        };
        // The kernel on every factor (springs_scenes::outliers says why);
        // for GNC, the kernel it anneals towards.
        let back_end = settings.back_end()?;
        scene.set_kernel(back_end.kernel());
        let start = initial_estimate(&scene, start.start())?;
        let solve = Solve::new(scene.graph(), &start, back_end, workspaces)?;
        Ok(Run {
            scene,
            false_factor,
            start,
            back_end,
            solve,
        })
    }

    /// Back to the start, before the first step.
    pub(crate) fn reset(&mut self) -> Result<(), SmootherError> {
        match &mut self.solve {
            Solve::Lm { workspace, lm } => {
                **lm = LevenbergMarquardt::new(
                    self.scene.graph(),
                    workspace,
                    self.start.clone(),
                    LmConfig::default(),
                )?;
            }
            Solve::Gnc(_) => {
                let mut none = Workspaces::default();
                self.solve = Solve::new(self.scene.graph(), &self.start, self.back_end, &mut none)?;
            }
        }
        Ok(())
    }

    /// The run's LM workspace, for the next run to reuse.
    pub(crate) fn into_workspace(self) -> Option<Box<Workspace>> {
        match self.solve {
            Solve::Lm { workspace, .. } => Some(workspace),
            Solve::Gnc(_) => None,
        }
    }

    /// One LM trial, or one GNC stage; false once the solve has stopped.
    pub(crate) fn step(&mut self) -> Result<bool, SmootherError> {
        Ok(match &mut self.solve {
            Solve::Lm { workspace, lm } => lm.step(self.scene.graph(), workspace)?.is_some(),
            Solve::Gnc(gnc) => gnc.step()?.is_some(),
        })
    }

    pub(crate) fn run_to_end(&mut self) -> Result<(), SmootherError> {
        while self.step()? {}
        Ok(())
    }

    pub(crate) fn is_gnc(&self) -> bool {
        matches!(self.solve, Solve::Gnc(_))
    }

    pub(crate) fn done(&self) -> bool {
        match &self.solve {
            Solve::Lm { lm, .. } => lm.is_done(),
            Solve::Gnc(gnc) => gnc.is_done(),
        }
    }

    pub(crate) fn values(&self) -> &Values {
        match &self.solve {
            Solve::Lm { lm, .. } => lm.values(),
            Solve::Gnc(gnc) => gnc.values(),
        }
    }

    /// The graph with the kernels of the current step: the scene's, or for
    /// GNC the surrogates of the stage last solved. Weights come from here.
    pub(crate) fn graph(&self) -> &FactorGraph {
        match &self.solve {
            Solve::Lm { .. } => self.scene.graph(),
            Solve::Gnc(gnc) => gnc.graph(),
        }
    }

    /// J = Σ ρ(eₖ) under [`graph`](Self::graph)'s kernels.
    pub(crate) fn cost(&self) -> f64 {
        match &self.solve {
            Solve::Lm { lm, .. } => lm.cost(),
            Solve::Gnc(gnc) => gnc
                .report()
                .iterations
                .last()
                .map_or_else(|| gnc.graph().cost(gnc.values()), |it| it.cost),
        }
    }

    /// LM trials so far (for GNC, over every stage).
    pub(crate) fn trials_count(&self) -> usize {
        match &self.solve {
            Solve::Lm { lm, .. } => lm.report().iterations(),
            Solve::Gnc(gnc) => gnc.report().lm_trials(),
        }
    }

    /// J before the first trial, and every LM trial so far, in order (for
    /// GNC each stage's trials follow the last, under its own surrogate).
    pub(crate) fn trials(&self) -> (f64, Vec<&Trial>) {
        match &self.solve {
            Solve::Lm { lm, .. } => (
                lm.report().initial_cost,
                lm.report().trials.iter().collect(),
            ),
            Solve::Gnc(gnc) => {
                let its = &gnc.report().iterations;
                let initial = its
                    .first()
                    .map_or_else(|| gnc.graph().cost(gnc.values()), |it| it.lm.initial_cost);
                (initial, its.iter().flat_map(|it| &it.lm.trials).collect())
            }
        }
    }

    pub(crate) fn readouts(&self) -> Result<Readouts, SmootherError> {
        let (scene, values) = (&self.scene, self.values());
        let false_factor = self.false_factor.and_then(|k| self.graph().factor(k));
        Ok(Readouts {
            rmse: scene.trajectory_rmse(values)?,
            landmark_rmse: scene.landmark_rmse(values)?,
            drift: scene.final_drift(values)?,
            cost: self.cost(),
            iterations: self.trials_count(),
            false_weight: false_factor.map(|f| f.kernel.weight(f.error(values))),
            false_sigma: false_factor.map(|f| f.error(values)),
            switched_off: self
                .graph()
                .factors()
                .iter()
                .filter(|f| f.kernel.weight(f.error(values)) < SWITCHED_OFF)
                .count(),
        })
    }

    /// `eₖ` for every factor at the current estimate.
    pub(crate) fn errors(&self) -> Vec<f64> {
        self.scene.factor_errors(self.values())
    }

    /// Where the solve stands, in words.
    pub(crate) fn status(&self) -> String {
        let n = self.trials_count();
        let trials = if n == 1 { "trial" } else { "trials" };
        match &self.solve {
            Solve::Lm { lm, .. } => match lm.report().termination {
                Termination::Running if n == 0 => "at the start, before any LM trial".to_string(),
                Termination::Running => format!("after {n} LM {trials}"),
                t => format!("{}, after {n} LM {trials}", t.describe()),
            },
            Solve::Gnc(gnc) => {
                let report = gnc.report();
                let stages = report.iterations.len();
                let s = if stages == 1 { "stage" } else { "stages" };
                match (report.termination, gnc.mu()) {
                    (GncTermination::Running, _) if stages == 0 => {
                        "at the start, before GNC's least-squares stage".to_string()
                    }
                    (GncTermination::Running, Some(mu)) => format!(
                        "GNC: {stages} {s} solved (last μ = {}), next μ = {}, after {n} LM {trials}",
                        last_mu(report.iterations.last().and_then(|i| i.mu)),
                        mu_text(mu)
                    ),
                    (GncTermination::Running, None) => {
                        format!("GNC: {stages} {s}, after {n} LM {trials}")
                    }
                    (t, _) => format!(
                        "GNC {}, after {stages} {s} and {n} LM {trials}",
                        t.describe()
                    ),
                }
            }
        }
    }
}

fn last_mu(mu: Option<f64>) -> String {
    mu.map_or_else(|| "∞, least squares".to_string(), mu_text)
}

fn mu_text(mu: f64) -> String {
    if mu >= 100.0 {
        format!("{mu:.0}")
    } else {
        format!("{mu:.2}")
    }
}
