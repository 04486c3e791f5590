//! One solve of one graph from one start, replayable a step at a time.
//!
//! A kernel back end (`l2`, `huber`, `cauchy`, `gm`, `dcs`) is one
//! Levenberg–Marquardt solve and a step is one LM trial. Graduated
//! non-convexity (`gnc-gm`) is a sequence of LM solves, one per μ of its
//! schedule, and a step is one of those *stages*: the least-squares start,
//! then each surrogate from nearly convex down to Geman–McClure itself.
//! Either is a [`Stepper`]; this file does not ask which.

use springs_scenes::apartment::initial_estimate;
use springs_scenes::outliers::{inject_false_closure, FalseClosure};
use springs_scenes::scene::Scene;
use springs_solver::optimizer::{
    BackEnd, Bound, GncConfig, GncTermination, GraduatedNonConvexity, LevenbergMarquardt, LmConfig,
    Progress, Stepper, Termination, Trial,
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

/// The back end's stepper: the chapter's LM (in a kept workspace when one
/// matches the graph's topology), or GNC.
fn stepper(
    graph: &FactorGraph,
    start: &Values,
    back_end: BackEnd,
    workspaces: &mut Workspaces,
) -> Result<Box<dyn Stepper>, SmootherError> {
    if back_end.is_gnc() {
        let gnc = GraduatedNonConvexity::new(graph, start.clone(), GncConfig::default())?;
        return Ok(Box::new(gnc));
    }
    let config = LmConfig::default();
    let workspace = workspaces.take(graph, start, &config.ordering)?;
    let lm = Bound::<LevenbergMarquardt>::with_workspace(
        graph.clone(),
        workspace,
        start.clone(),
        config,
    )?;
    Ok(Box::new(lm))
}

pub(crate) struct Run {
    pub(crate) scene: Scene,
    pub(crate) false_factor: Option<usize>,
    start: Values,
    gnc: bool,
    solve: Box<dyn Stepper>,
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
        let solve = stepper(scene.graph(), &start, back_end, workspaces)?;
        Ok(Run {
            scene,
            false_factor,
            start,
            gnc: back_end.is_gnc(),
            solve,
        })
    }

    /// The scene's graph (the kernel on every factor, the false closure when
    /// injected: not GNC's surrogates) and the run's start.
    pub(crate) fn scene_and_start(&self) -> (&FactorGraph, &Values) {
        (self.scene.graph(), &self.start)
    }

    /// Back to the start, before the first step.
    pub(crate) fn reset(&mut self) -> Result<(), SmootherError> {
        Ok(self.solve.restart(self.start.clone())?)
    }

    /// The run's workspace, for the next run to reuse.
    pub(crate) fn into_workspace(self) -> Option<Box<springs_solver::optimizer::Workspace>> {
        self.solve.into_workspace()
    }

    /// One LM trial, or one GNC stage; false once the solve has stopped.
    pub(crate) fn step(&mut self) -> Result<bool, SmootherError> {
        Ok(self.solve.step()?)
    }

    pub(crate) fn run_to_end(&mut self) -> Result<(), SmootherError> {
        while self.step()? {}
        Ok(())
    }

    pub(crate) fn is_gnc(&self) -> bool {
        self.gnc
    }

    pub(crate) fn done(&self) -> bool {
        self.solve.is_done()
    }

    pub(crate) fn values(&self) -> &Values {
        self.solve.values()
    }

    /// The graph with the kernels of the current step: the scene's, or for
    /// GNC the surrogates of the stage last solved. Weights come from here.
    pub(crate) fn graph(&self) -> &FactorGraph {
        self.solve.graph()
    }

    /// J = Σ ρ(eₖ) under [`graph`](Self::graph)'s kernels.
    pub(crate) fn cost(&self) -> f64 {
        self.solve.cost()
    }

    /// J before the first trial, and every LM trial so far, in order (for
    /// GNC each stage's trials follow the last, under its own surrogate).
    pub(crate) fn trials(&self) -> (f64, Vec<&Trial>) {
        self.solve.trials()
    }

    pub(crate) fn readouts(&self) -> Result<Readouts, SmootherError> {
        let (scene, values) = (&self.scene, self.values());
        let false_factor = self.false_factor.and_then(|k| self.graph().factor(k));
        Ok(Readouts {
            rmse: scene.trajectory_rmse(values)?,
            landmark_rmse: scene.landmark_rmse(values)?,
            drift: scene.final_drift(values)?,
            cost: self.cost(),
            iterations: self.trials().1.len(),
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
        status(self.solve.progress())
    }
}

/// A solve's progress in words.
fn status(progress: Progress) -> String {
    let trials = |n: usize| if n == 1 { "trial" } else { "trials" };
    match progress {
        Progress::Trials {
            trials: 0,
            termination: Termination::Running,
        } => "at the start, before any LM trial".to_string(),
        Progress::Trials {
            trials: n,
            termination: Termination::Running,
        } => format!("after {n} LM {}", trials(n)),
        Progress::Trials {
            trials: n,
            termination: t,
        } => format!("{}, after {n} LM {}", t.describe(), trials(n)),
        Progress::Stages {
            stages,
            last_mu,
            next_mu,
            trials: n,
            termination,
        } => {
            let s = if stages == 1 { "stage" } else { "stages" };
            match (termination, next_mu) {
                (GncTermination::Running, _) if stages == 0 => {
                    "at the start, before GNC's least-squares stage".to_string()
                }
                (GncTermination::Running, Some(mu)) => format!(
                    "GNC: {stages} {s} solved (last μ = {}), next μ = {}, after {n} LM {}",
                    last_mu.map_or_else(|| "∞, least squares".to_string(), mu_text),
                    mu_text(mu),
                    trials(n)
                ),
                (GncTermination::Running, None) => {
                    format!("GNC: {stages} {s}, after {n} LM {}", trials(n))
                }
                (t, _) => format!(
                    "GNC {}, after {stages} {s} and {n} LM {}",
                    t.describe(),
                    trials(n)
                ),
            }
        }
    }
}

fn mu_text(mu: f64) -> String {
    if mu >= 100.0 {
        format!("{mu:.0}")
    } else {
        format!("{mu:.2}")
    }
}
