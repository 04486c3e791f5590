//! The figure's state: the Apartment's drive through the incremental
//! smoother, one record per step, what the pointer or the keyboard names,
//! and the readouts as the figure writes them.

use springs_scenes::apartment::{apartment, ApartmentConfig, FloorPlan, DEFAULT_SEED};
use springs_solver::factors::LandmarkPrior;
use springs_solver::incremental::{Drive, IncrementalParams, Value};
use springs_solver::optimizer::{gauss_newton, GnConfig};
use springs_solver::{FactorGraph, Key, Noise, Se2, Values};
use tiny_skia::Pixmap;

use super::tree::{hit_clique, layout_tree};
use super::{render_incremental, IncrementalError};
use crate::canvas::body_to_world;
use crate::canvas::Theme;
use crate::format::{self, key_name};
use crate::input::{in_range, CanvasSize};

/// GTSAM's skip and wildfire, and a relinearization threshold five times
/// tighter than its 0.1: on a graph this small relinearizing costs nothing,
/// and the drive ends 0.93 cm from the batch solution, a twentieth of the
/// batch map's own error (RMSE 0.20 m; `tests/incremental.rs`).
pub const FIGURE_PARAMS: IncrementalParams = IncrementalParams {
    relinearize_threshold: 0.01,
    relinearize_skip: 1,
    wildfire_threshold: 0.0001,
};

/// The longest time a step may be recorded with, ms.
const MAX_MS: f64 = 60_000.0;

/// What one step did, and what it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct StepRecord {
    /// Variables whose cliques were removed and eliminated again.
    pub reeliminated: usize,
    /// Ids of the cliques the step created (the re-eliminated top).
    pub cliques: Vec<usize>,
    /// J = Σ ρ(e) of the factors so far at the incremental estimate.
    pub cost: f64,
    /// The update's wall time and a batch re-solve's, ms, as measured by
    /// the caller (NaN until [`IncrementalFigure::record_times`]).
    pub ms_step: f64,
    pub ms_batch: f64,
}

/// Rusty's drive through the Apartment, one pose per step.
#[derive(Clone, Debug)]
pub struct IncrementalFigure {
    start: Drive,
    drive: Drive,
    pub(crate) walls: Vec<[[f64; 2]; 2]>,
    history: Vec<StepRecord>,
    /// The newest pose and its x–y marginal covariance, in the world frame.
    pub(crate) newest: Option<(Se2, [[f64; 2]; 2])>,
    /// J of the last batch re-solve.
    batch_cost: f64,
    pub(crate) hovered: Option<usize>,
    /// Keyboard focus: a position in the tree's layout order.
    focus: Option<usize>,
    drawn: CanvasSize,
    /// The palette it is drawn in (a reader's colour scheme).
    theme: Theme,
}

impl IncrementalFigure {
    /// The chapter's Apartment (seed 42's graph), nothing driven yet, with
    /// GTSAM's default thresholds.
    pub fn apartment() -> Result<IncrementalFigure, IncrementalError> {
        let scene = apartment(DEFAULT_SEED);
        let plan = FloorPlan::new(&ApartmentConfig::default().layout);
        let walls = plan
            .walls
            .iter()
            .map(|w| [[w.a.x, w.a.y], [w.b.x, w.b.y]])
            .collect();
        let drive = Drive::new(
            scene.graph().factors().to_vec(),
            scene.initial.clone(),
            FIGURE_PARAMS,
        )?;
        Ok(IncrementalFigure {
            start: drive.clone(),
            drive,
            walls,
            history: Vec::new(),
            newest: None,
            batch_cost: f64::NAN,
            hovered: None,
            focus: None,
            drawn: CanvasSize::UNDRAWN,
            theme: Theme::Light,
        })
    }

    pub fn drive(&self) -> &Drive {
        &self.drive
    }

    pub fn history(&self) -> &[StepRecord] {
        &self.history
    }

    /// Back to before the first pose.
    pub fn reset(&mut self) {
        self.drive = self.start.clone();
        self.history.clear();
        self.newest = None;
        self.batch_cost = f64::NAN;
        self.hovered = None;
        self.focus = None;
    }

    /// Adds the next pose and its factors in one incremental update; false
    /// (and nothing changes) once every pose is in.
    pub fn step(&mut self) -> Result<bool, IncrementalError> {
        let Some(step) = self.drive.step()? else {
            return Ok(false);
        };
        let c = &step.covariance;
        let body = [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]];
        self.newest = Some((step.pose, body_to_world(body, step.pose.theta())));
        self.history.push(StepRecord {
            reeliminated: step.update.reeliminated,
            cliques: step.update.cliques,
            cost: self.drive.cost(),
            ms_step: f64::NAN,
            ms_batch: f64::NAN,
        });
        self.hovered = None;
        self.focus = None;
        Ok(true)
    }

    /// Every pose at once (reduced motion, or "to the end").
    pub fn run_to_end(&mut self) -> Result<(), IncrementalError> {
        while self.step()? {}
        Ok(())
    }

    /// What a batch smoother does every step, for the time trace: the graph
    /// so far solved by Gauss–Newton from the incremental estimate. Returns
    /// its J. Changes nothing the figure draws.
    pub fn solve_batch(&mut self) -> Result<f64, IncrementalError> {
        let (graph, values) = self.graph_so_far();
        let solution = gauss_newton(&graph, values, &GnConfig::default())?;
        self.batch_cost = graph.cost(&solution.values);
        Ok(self.batch_cost)
    }

    /// The factors so far and the estimate as a batch problem. The
    /// smoother lays θ out by key index, so a landmark not sighted yet but
    /// numbered below one that is sits there as padding; the batch graph
    /// holds it with a unit prior at zero (decoupled, J unchanged), since a
    /// batch solver refuses a variable no factor touches.
    pub fn graph_so_far(&self) -> (FactorGraph, Values) {
        let isam = self.drive.smoother();
        let mut graph = FactorGraph::new();
        for f in isam.factors() {
            graph.add(f.clone());
        }
        let estimate = isam.estimate();
        for i in 0..estimate.landmarks.len() {
            if !isam.contains(Key::Landmark(i)) {
                if let Ok(prior) = LandmarkPrior::new(i, [0.0, 0.0], Noise::unit()) {
                    graph.add(prior);
                }
            }
        }
        (graph, estimate)
    }

    /// The map after one final relinearization of everything (a
    /// Gauss–Newton step of the whole graph from the estimate).
    pub fn relinearize_all(&mut self) -> Result<(), IncrementalError> {
        self.drive.smoother_mut().relinearize_all()?;
        if let Some(record) = self.history.last_mut() {
            record.cost = self.drive.cost();
        }
        Ok(())
    }

    /// The caller's measurement of the last step: the update's time and a
    /// batch re-solve's, in ms.
    pub fn record_times(&mut self, ms_step: f64, ms_batch: f64) -> Result<(), IncrementalError> {
        let ms_step =
            in_range("ms_step", ms_step, 0.0, MAX_MS, "ms").map_err(IncrementalError::Time)?;
        let ms_batch =
            in_range("ms_batch", ms_batch, 0.0, MAX_MS, "ms").map_err(IncrementalError::Time)?;
        let record = self.history.last_mut().ok_or(IncrementalError::NoStep)?;
        record.ms_step = ms_step;
        record.ms_batch = ms_batch;
        Ok(())
    }

    /// Steps taken.
    pub fn step_index(&self) -> usize {
        self.history.len()
    }

    /// Steps in the drive.
    pub fn steps(&self) -> usize {
        self.drive.schedule().len()
    }

    pub fn is_done(&self) -> bool {
        self.drive.is_done()
    }

    /// Poses in the smoother.
    pub fn poses(&self) -> usize {
        let isam = self.drive.smoother();
        isam.keys()
            .iter()
            .filter(|k| matches!(k, Key::Pose(_)))
            .count()
    }

    /// Variables the last step re-eliminated (0 before the first).
    pub fn reeliminated(&self) -> usize {
        self.history.last().map_or(0, |r| r.reeliminated)
    }

    pub fn ms_step(&self) -> f64 {
        self.history.last().map_or(f64::NAN, |r| r.ms_step)
    }

    pub fn ms_batch(&self) -> f64 {
        self.history.last().map_or(f64::NAN, |r| r.ms_batch)
    }

    /// J of the factors so far at the incremental estimate.
    pub fn cost(&self) -> f64 {
        self.history.last().map_or(f64::NAN, |r| r.cost)
    }

    /// J of the last batch re-solve.
    pub fn batch_cost(&self) -> f64 {
        self.batch_cost
    }

    /// The cliques the last step re-eliminated.
    pub fn lit(&self) -> &[usize] {
        self.history.last().map_or(&[], |r| &r.cliques)
    }

    /// The estimate of every pose so far, in order.
    pub fn estimate_poses(&self) -> Vec<Se2> {
        let isam = self.drive.smoother();
        (0..self.poses())
            .filter_map(|i| match isam.estimate_of(Key::Pose(i)) {
                Ok(Value::Pose(x)) => Some(x),
                _ => None,
            })
            .collect()
    }

    /// A readout as the figure writes it.
    pub fn readout_text(&self, id: &str) -> Option<String> {
        Some(match id {
            "step" => format!("{} / {}", self.step_index(), self.steps()),
            "poses" => format::count(self.poses() as u64),
            "reeliminated" => format::count(self.reeliminated() as u64),
            "ms-step" => format::millis(self.ms_step()),
            "ms-batch" => format::millis(self.ms_batch()),
            "cost" => format::value(self.cost()),
            _ => return None,
        })
    }

    /// One line on where the drive is.
    pub fn status(&self) -> String {
        let n = self.step_index();
        if n == 0 {
            return format!(
                "Ready: {} poses to drive, one per step; each step re-eliminates only the top of the Bayes tree.",
                self.steps()
            );
        }
        let tree = self.drive.smoother().tree();
        let lit = self.lit().len();
        let done = if self.is_done() {
            " The drive is over."
        } else {
            ""
        };
        format!(
            "Step {n}: pose x{} in, {} of {} variables re-eliminated in {lit} of {} cliques.{done}",
            format::subscript(n - 1),
            self.reeliminated(),
            self.drive.smoother().num_variables(),
            tree.len()
        )
    }

    /// Names a clique: its frontal variables given its separator.
    pub fn describe_clique(&self, id: usize) -> Option<String> {
        let (frontals, separator) = self.drive.smoother().clique_keys(id)?;
        let names = |keys: &[Key]| {
            keys.iter()
                .map(|&k| key_name(k))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let lit = if self.lit().contains(&id) {
            ", re-eliminated this step"
        } else {
            ""
        };
        Some(if separator.is_empty() {
            format!("root clique: {}{lit}", names(&frontals))
        } else {
            format!(
                "clique {} given {}{lit}",
                names(&frontals),
                names(&separator)
            )
        })
    }

    /// The palette the figure is drawn in.
    pub fn set_theme(&mut self, theme: Theme) {
        self.theme = theme;
    }

    pub fn theme(&self) -> Theme {
        self.theme
    }

    /// The canvas size of the last render.
    pub fn drawn(&self) -> CanvasSize {
        self.drawn
    }

    pub fn render(
        &mut self,
        width: u32,
        height: u32,
        dpr: f64,
    ) -> Result<Pixmap, IncrementalError> {
        let size = CanvasSize::new(width, height, dpr)?;
        self.drawn = size;
        Ok(render_incremental(self, width, height, size.dpr))
    }

    /// Names the clique under (x, y), CSS px; lights it.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let d = self.drawn;
        self.hovered = hit_clique(self, d.width, d.height, d.dpr, x as f32, y as f32);
        self.hovered.and_then(|id| self.describe_clique(id))
    }

    pub fn clear_hover(&mut self) {
        self.hovered = None;
        self.focus = None;
    }

    /// Moves the keyboard focus `delta` cliques along the tree (root first,
    /// then level by level) and names the clique it lands on.
    pub fn focus_clique(&mut self, delta: i32) -> Option<String> {
        let d = self.drawn;
        let order: Vec<usize> = layout_tree(self, d.width, d.height, d.dpr)
            .iter()
            .map(|b| b.id)
            .collect();
        if order.is_empty() {
            return None;
        }
        let n = order.len() as i64;
        let at = match self.focus {
            Some(f) => (f as i64 + i64::from(delta)).rem_euclid(n),
            None if delta < 0 => n - 1,
            None => 0,
        } as usize;
        self.focus = Some(at);
        self.hovered = Some(order[at]);
        self.describe_clique(order[at])
    }
}
