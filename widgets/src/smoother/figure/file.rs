//! A reader's own pose graph on w15.1: a g2o or TORO file, read, converted
//! and solved by Levenberg–Marquardt one trial at a time (so a worker can
//! report progress between trials), and drawn as the smoother draws the
//! Apartment — poses, and every factor a spring coloured by its residual.
//!
//! The reading and the conversion are springs-scenes' (`g2o::read`,
//! `g2o::to_factor_graph`: line-numbered errors, the σ = 1e-3 anchor when a
//! file has no gauge); the solve is springs-solver's. Here: the glue, the
//! progress estimate and the view.
//!
//! **Progress.** LM stops when an accepted step lowers J by less than the
//! relative tolerance τ, and on these graphs the relative decrease dₖ falls
//! roughly geometrically, so `ln(d₁/dₖ) / ln(d₁/τ)` estimates the fraction of
//! the way to that stop. [`FileSolve::progress`] is the running maximum of
//! that and of trials / the trial cap, and 1 once LM has stopped.
//!
//! ```
//! use springs_widgets::smoother::FileSolve;
//! let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.2 0 0\nVERTEX_SE2 2 2 0.3 0\n\
//!             EDGE_SE2 0 1 1 0 0 100 0 0 100 0 100\nEDGE_SE2 1 2 1 0 0 100 0 0 100 0 100\n\
//!             EDGE_SE2 0 2 2 0 0 100 0 0 100 0 100\n";
//! let mut solve = FileSolve::parse("toy.g2o", text)?;
//! assert_eq!((solve.poses(), solve.factors()), (3, 4)); // and the anchor prior
//! while solve.step()? {}
//! assert!(solve.cost() < 1e-9 && solve.progress() == 1.0);
//! let err = FileSolve::parse("bad.g2o", "VERTEX_SE2 0 0 0 zero\n").err();
//! assert!(err.is_some_and(|e| e.to_string().starts_with("line 1: ")));
//! # Ok::<(), springs_widgets::smoother::FileError>(())
//! ```

use springs_scenes::g2o;
use springs_solver::certify::{verdict, Verdict};
use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{LevenbergMarquardt, LmConfig, Termination, Workspace};
use springs_solver::{FactorGraph, Key};
use tiny_skia::Pixmap;

use super::error::FileError;
use super::to_view::{point, poses};
use crate::canvas::Theme;
use crate::format::key_markup;
use crate::input::CanvasSize;
use crate::smoother::{render_smoother, Layers, SmootherView, Spring, SpringKind, Trial};

/// A file's graph and its solve in progress.
pub struct FileSolve {
    name: String,
    graph: FactorGraph,
    kinds: Vec<SpringKind>,
    notes: Vec<String>,
    workspace: Workspace,
    lm: LevenbergMarquardt,
    config: LmConfig,
    /// The relative decrease of the first accepted step.
    first_decrease: Option<f64>,
    progress: f64,
    /// The palette it is drawn in.
    theme: Theme,
}

impl FileSolve {
    /// Reads `text` (g2o or TORO, detected), converts it and sets up LM from
    /// the file's initial values. `name` is for messages only.
    pub fn parse(name: &str, text: &str) -> Result<FileSolve, FileError> {
        FileSolve::from_file(name, &g2o::read(text)?)
    }

    /// A graph already read (a JSON document, an author's JavaScript
    /// object): converted and set up as [`parse`](Self::parse) does.
    pub fn from_file(name: &str, file: &g2o::PoseGraphFile) -> Result<FileSolve, FileError> {
        let converted = g2o::to_factor_graph(file)?;
        let config = LmConfig::default();
        let graph = converted.graph;
        let mut workspace = Workspace::new(&graph, &converted.values, &config.ordering)?;
        let lm = LevenbergMarquardt::new(&graph, &mut workspace, converted.values, config.clone())?;
        let kinds = graph.factors().iter().map(|f| kind(f.keys())).collect();
        Ok(FileSolve {
            name: name.to_string(),
            graph,
            kinds,
            notes: converted.conversion.notes,
            workspace,
            lm,
            config,
            first_decrease: None,
            progress: 0.0,
            theme: Theme::Light,
        })
    }

    /// One LM trial; false once LM has stopped.
    pub fn step(&mut self) -> Result<bool, FileError> {
        let Some(trial) = self.lm.step(&self.graph, &mut self.workspace)? else {
            return Ok(false);
        };
        let (before, after, accepted) = (trial.cost_before, trial.cost, trial.accepted);
        let mut estimate = self.lm.report().iterations() as f64 / self.config.max_iterations as f64;
        if accepted && before > 0.0 {
            let d = (before - after) / before;
            let tau = self.config.relative_tolerance;
            let d1 = *self.first_decrease.get_or_insert(d);
            if d1 > tau && d > 0.0 {
                estimate = estimate.max(libm::log(d1 / d) / libm::log(d1 / tau));
            }
        }
        self.progress = self.progress.max(estimate.clamp(0.0, 1.0));
        Ok(true)
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// How far the solve is, in [0, 1]: an estimate while LM runs (see the
    /// module docs), 1 once it has stopped.
    pub fn progress(&self) -> f64 {
        if self.done() {
            1.0
        } else {
            self.progress
        }
    }

    pub fn done(&self) -> bool {
        self.lm.is_done()
    }

    /// LM trials so far.
    pub fn iterations(&self) -> usize {
        self.lm.report().iterations()
    }

    /// The trial cap.
    pub fn max_iterations(&self) -> usize {
        self.config.max_iterations
    }

    /// J = ½ Σ ‖r̃‖² at the current estimate.
    pub fn cost(&self) -> f64 {
        self.lm.cost()
    }

    pub fn initial_cost(&self) -> f64 {
        self.lm.report().initial_cost
    }

    pub fn poses(&self) -> usize {
        self.lm.values().poses.len()
    }

    pub fn landmarks(&self) -> usize {
        self.lm.values().landmarks.len()
    }

    pub fn factors(&self) -> usize {
        self.graph.len()
    }

    /// The certificate of global optimality for the current estimate
    /// ([`certify::verdict`](springs_solver::certify::verdict)): certified
    /// with how close J is to the best possible, not certified (a lower
    /// minimum may exist), or not certifiable (landmarks, several priors).
    /// A full certification: call it once the solve has stopped.
    pub fn certify(&self) -> Verdict {
        verdict(&self.graph, self.lm.values())
    }

    /// The converter's notes (the anchor it added, skipped tags, …).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// "city10000.g2o: 10000 poses, 20688 factors".
    pub fn summary(&self) -> String {
        let mut s = format!("{}: {} poses", self.name, self.poses());
        if self.landmarks() > 0 {
            s += &format!(", {} landmarks", self.landmarks());
        }
        s + &format!(", {} factors", self.factors())
    }

    /// Where the solve stands, in words.
    pub fn status(&self) -> String {
        let report = self.lm.report();
        let n = report.iterations();
        let trials = if n == 1 { "trial" } else { "trials" };
        let j = format!("J = {}", cost_text(self.cost()));
        match report.termination {
            Termination::Running if n == 0 => format!("{j}, before any LM trial"),
            Termination::Running => format!("{j} after {n} LM {trials}"),
            t => format!("{}: {j} after {n} LM {trials}", t.describe()),
        }
    }

    /// The graph as the smoother draws it: the estimate, every factor a
    /// spring, the cost inset; no floor plan, truth or dead reckoning.
    pub fn view(&self) -> SmootherView {
        let values = self.lm.values();
        let springs = self
            .graph
            .factors()
            .iter()
            .zip(&self.kinds)
            .map(|(f, &kind)| {
                let keys = f.keys();
                let from = keys.first().map_or([f64::NAN; 2], |&k| point(values, k));
                let to = keys.get(1).map_or(from, |&k| point(values, k));
                let e = f.error(values);
                Spring {
                    from,
                    to,
                    kind,
                    e,
                    weight: f.kernel.weight(e),
                    label: label(kind, keys),
                }
            })
            .collect();
        let report = self.lm.report();
        SmootherView {
            estimate: poses(values),
            landmarks: values.landmarks.iter().map(|m| [m.x, m.y]).collect(),
            springs,
            initial_cost: Some(report.initial_cost),
            trials: report
                .trials
                .iter()
                .map(|t| Trial {
                    cost: t.cost,
                    accepted: t.accepted,
                })
                .collect(),
            layers: Layers {
                walls: false,
                truth: false,
                dead_reckoning: false,
                ..Layers::default()
            },
            theme: self.theme,
            ..SmootherView::default()
        }
    }

    /// The palette the graph is drawn in (a reader's colour scheme).
    pub fn set_theme(&mut self, theme: Theme) {
        self.theme = theme;
    }

    /// The view as a premultiplied pixmap, `width × height` device pixels.
    pub fn render(&self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, FileError> {
        let size = CanvasSize::new(width, height, dpr)?;
        Ok(render_smoother(&self.view(), width, height, size.dpr))
    }
}

/// Consecutive poses are odometry, any other pose pair a loop closure.
fn kind(keys: &[Key]) -> SpringKind {
    match keys {
        [_] => SpringKind::Prior,
        [Key::Pose(i), Key::Pose(j)] if i.abs_diff(*j) == 1 => SpringKind::Odometry,
        [Key::Pose(_), Key::Pose(_)] => SpringKind::LoopClosure,
        _ => SpringKind::Sighting,
    }
}

fn label(kind: SpringKind, keys: &[Key]) -> String {
    let names: Vec<String> = keys.iter().map(|&k| key_markup(k)).collect();
    match kind {
        SpringKind::Prior => format!("prior on {}", names.join("")),
        SpringKind::Odometry => format!("odometry {}", names.join("→")),
        SpringKind::Sighting => format!("sighting {}", names.join("→")),
        _ => format!("loop closure {}", names.join("–")),
    }
}

fn cost_text(j: f64) -> String {
    if j >= 1e6 {
        format!("{j:.3e}")
    } else {
        format!("{j:.3}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DATASETS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/datasets/");

    #[test]
    fn a_malformed_file_names_its_line() {
        let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 7 1 0 0 1 0 0 1 0 1\n";
        let e = FileSolve::parse("bad.g2o", text)
            .err()
            .map(|e| e.to_string());
        assert_eq!(
            e.as_deref(),
            Some("line 3: EDGE_SE2 names vertex 7, which the file never defines")
        );
        assert!(FileSolve::parse("empty.g2o", "").is_err());
    }

    #[test]
    fn a_toro_loop_solves_and_draws_its_loop_closure() {
        let text = "VERTEX2 0 0 0 0\nVERTEX2 1 1.1 0 1.5\nVERTEX2 2 1.2 1.1 3.0\nVERTEX2 3 0.1 1.0 -1.6\n\
                    EDGE2 0 1 1 0 1.5708 100 0 100 400 0 0\nEDGE2 1 2 1 0 1.5708 100 0 100 400 0 0\n\
                    EDGE2 2 3 1 0 1.5708 100 0 100 400 0 0\nEDGE2 3 0 1 0 1.5708 100 0 100 400 0 0\n";
        let mut s = FileSolve::parse("square.graph", text).unwrap();
        assert_eq!(s.summary(), "square.graph: 4 poses, 5 factors");
        assert_eq!(s.progress(), 0.0);
        let j0 = s.cost();
        let mut last = 0.0;
        while s.step().unwrap() {
            assert!(s.progress() >= last, "progress went back");
            last = s.progress();
        }
        assert_eq!(s.progress(), 1.0);
        assert!(s.cost() < 1e-3 * j0, "J {} from {j0}", s.cost());
        let view = s.view();
        let kinds: Vec<SpringKind> = view.springs.iter().map(|s| s.kind).collect();
        assert_eq!(
            kinds
                .iter()
                .filter(|k| **k == SpringKind::LoopClosure)
                .count(),
            1
        );
        assert_eq!(view.trials.len(), s.iterations());
        assert!(s.status().starts_with("converged"), "{}", s.status());
        let pixmap = s.render(400, 200, 1.0).unwrap();
        assert!(pixmap.pixels().iter().any(|p| p.red() < 200));
        assert!(s.render(0, 200, 1.0).is_err());
    }

    /// city10000 reaches the reference J = 255.9937253 (as `springs solve`).
    #[test]
    #[ignore = "a few seconds in debug: cargo test -p springs-widgets -- --ignored city10000"]
    fn city10000_solves_to_the_reference_and_renders() {
        let path = format!("{DATASETS}city10000.g2o");
        let Ok(text) = std::fs::read_to_string(&path) else {
            panic!("{path} is missing");
        };
        let t = std::time::Instant::now();
        let mut s = FileSolve::parse("city10000.g2o", &text).unwrap();
        let parsed = t.elapsed();
        let mut progress = Vec::new();
        while s.step().unwrap() {
            progress.push(s.progress());
        }
        let solved = t.elapsed();
        assert!((s.cost() - 255.9937253).abs() < 1e-6, "J = {}", s.cost());
        let pixmap = s.render(1760, 840, 2.0).unwrap();
        println!(
            "parse {parsed:?}, solve {:?}, render {:?}; progress {progress:.2?}",
            solved - parsed,
            t.elapsed() - solved
        );
        assert_eq!(pixmap.width(), 1760);
    }
}
