//! w15.1's figure state: the Apartment scene, the settings, the solve and
//! its replay, the readouts, and the [`SmootherView`] they draw as.
//!
//! Every setter validates its input, rebuilds the graph (the false closure
//! in or out, the back end's kernel, the chosen start) and solves to the
//! end, so a change is one call and the next render shows its result.
//! `reset` goes back to the start and `step` replays the solve one step at
//! a time (an LM trial, or for graduated non-convexity one stage of its μ
//! schedule). The second row of stat tiles (`bad_row`) is the same graph
//! solved from the bad start, always to the end. A page that wants its
//! first frame sooner builds with [`SmootherFigure::try_new_deferred`]: that
//! row waits for [`SmootherFigure::try_solve_bad_row`] or the first setting
//! change.
//!
//! ## The robustness setup
//!
//! The chapter's claim is that Huber's answer does not depend on the start
//! and Geman–McClure's does, completely. Two choices make that visible
//! (measured, and argued, in `springs_scenes::outliers`):
//!
//! * **The kernel guards every factor.** With odometry (or odometry and
//!   sightings) under L2, no start traps Geman–McClure: a map that agrees
//!   with the lie must tear somewhere, and L2 springs — whose pull grows
//!   without bound, where a redescending kernel's is capped — pull every
//!   tear shut. Guarding the odometry too lets the kernel switch a torn
//!   spring off, as it would a slipping wheel's.
//! * **The bad start is the front end that believed the lie**: dead
//!   reckoning, relocalized through the false closure when the robot
//!   reaches x31. It is self-consistent with the lie everywhere but at the
//!   tear into x31 and the true closure home, and it is dead reckoning when
//!   no lie is injected. It traps Geman–McClure only once the lie is big
//!   enough, which is what exercise 5 asks the reader to find (a start
//!   that is merely bad traps it erratically: turns over-reported by a
//!   further 25 % never, by 75 % at a 0.5 m and a 3 m lie but not at
//!   1.6 m; `scenes/examples/robustness.rs`).
//!
//! A back end's clean map is that back end without the false closure: GM(1)
//! on every factor also discounts honest 2σ residuals (weight 0.04), so its
//! clean RMSE is 0.207 m, not least squares' 0.202. The tiles' "switched
//! off" counts the factors whose weight is below 0.01.
//!
//! ```
//! use springs_widgets::smoother::SmootherFigure;
//! let mut fig = SmootherFigure::apartment()?;
//! let clean = fig.readouts().rmse;
//! fig.try_set_inject(true)?; // the 1.6 m lie on a loop closure
//! assert!(fig.readouts().rmse > 3.0 * clean);
//! fig.try_set_kernel("huber")?; // convex: one minimum, whatever the start
//! let bad = fig.bad_row().unwrap().rmse;
//! assert!((bad - fig.readouts().rmse).abs() < 0.01 * bad);
//! fig.try_set_kernel("gm")?;
//! let bad = fig.bad_row().unwrap();
//! assert!(bad.rmse > 2.0 * fig.readouts().rmse && bad.switched_off > 50);
//! fig.try_set_kernel("gnc-gm")?; // least squares first: the start is forgotten
//! assert!(fig.bad_row().unwrap().rmse < 1.1 * fig.readouts().rmse);
//! assert_eq!(
//!     fig.try_set_lie(12.0).unwrap_err().to_string(),
//!     "lie must be between 0 and 5 m, got 12"
//! );
//! let pixmap = fig.render_pixmap(720, 440, 1.0)?;
//! assert_eq!(pixmap.width(), 720);
//! # Ok::<(), springs_widgets::smoother::SmootherError>(())
//! ```

mod error;
mod export;
mod file;
mod run;
mod settings;
mod text;
mod to_view;
mod workspaces;

#[cfg(test)]
mod tests;

pub use error::{FileError, SmootherError};
pub use file::FileSolve;
pub use settings::{Settings, StartName, BACK_ENDS, MAX_LIE, MAX_SEED};

use std::fmt::Write as _;

use springs_scenes::apartment::{ApartmentConfig, FloorPlan, DEFAULT_SEED};
use springs_scenes::scene::Scene;
use springs_solver::certify::{verdict, Verdict};
use springs_solver::sort::sort_indices_by;
use springs_solver::Kernel;
use tiny_skia::Pixmap;

use crate::canvas::Theme;
use crate::input::{in_range, CanvasSize};

use super::{hit_test, render_smoother, SmootherFrames, SmootherView};
use crate::format::{self, sigma as format_sigma};
use run::Run;
use settings::back_end_named;
use text::{label, plain};
use workspaces::Workspaces;

/// What the stat tiles show, for one estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readouts {
    /// Trajectory RMSE against the truth, m.
    pub rmse: f64,
    pub landmark_rmse: f64,
    /// Distance from the estimated last pose to the true one, m.
    pub drift: f64,
    /// J = Σ ρ(eₖ).
    pub cost: f64,
    /// LM trials so far (accepted or rejected; for GNC, over every stage).
    pub iterations: usize,
    /// `w = ρ′(e)/e` of the false closure, when it is in the graph.
    pub false_weight: Option<f64>,
    /// Its whitened residual, σ.
    pub false_sigma: Option<f64>,
    /// Factors whose weight is below 0.01: switched off by the kernel.
    pub switched_off: usize,
}

impl Readouts {
    /// Tile `id` (the DOM's test id: `rmse`, `landmark-rmse`, `drift`,
    /// `cost`, `iterations`, `switched-off`, `false-weight`, `false-sigma`) written as the
    /// figure writes it, the weight and the σ as the canvas does; `None`
    /// for an unknown id or a closure that is not in the graph.
    pub fn text(&self, id: &str) -> Option<String> {
        Some(match id {
            "rmse" => format!("{:.3}", self.rmse),
            "landmark-rmse" => format!("{:.3}", self.landmark_rmse),
            "drift" => format!("{:.2}", self.drift),
            "cost" if self.cost >= 1000.0 => format!("{:.0}", self.cost),
            "cost" => format!("{:.1}", self.cost),
            "iterations" => self.iterations.to_string(),
            "switched-off" => self.switched_off.to_string(),
            "false-weight" => format::weight(self.false_weight?),
            "false-sigma" => format::sigma_number(self.false_sigma?),
            _ => return None,
        })
    }
}

/// w15.1: the Apartment loop, smoothed, with a false loop closure to inject
/// and a robust back end to defend against it.
pub struct SmootherFigure {
    base: Scene,
    plan: FloorPlan,
    settings: Settings,
    run: Run,
    readouts: Readouts,
    /// `None` until the bad-start row is solved (see `try_new_deferred`).
    bad_row: Option<Readouts>,
    ellipses: bool,
    /// The highlighted spring (hovered or focused), a factor index.
    selected: Option<usize>,
    /// The last render's size, for hit tests.
    drawn: CanvasSize,
    /// Symbolic analyses of earlier solves, reused while the topology holds.
    workspaces: Workspaces,
    /// The palette it is drawn in.
    theme: Theme,
    /// The layer kept between frames (what a drag does not move).
    frames: SmootherFrames,
}

impl SmootherFigure {
    /// The scene (only `apartment`) with a seed, solved from dead reckoning
    /// and, for the second row, from the bad start.
    pub fn try_new(scene: &str, seed: f64) -> Result<SmootherFigure, SmootherError> {
        let mut figure = SmootherFigure::try_new_deferred(scene, seed)?;
        figure.try_solve_bad_row()?;
        Ok(figure)
    }

    /// [`try_new`](Self::try_new) without the bad-start row: the figure can
    /// be drawn at once (nothing drawn depends on that row), and
    /// [`bad_row`](Self::bad_row) is `None` until
    /// [`try_solve_bad_row`](Self::try_solve_bad_row) or a setting change
    /// solves it. Same results as `try_new` once it is solved.
    pub fn try_new_deferred(scene: &str, seed: f64) -> Result<SmootherFigure, SmootherError> {
        if scene != "apartment" {
            return Err(SmootherError::UnknownScene {
                name: scene.to_string(),
            });
        }
        if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= MAX_SEED) {
            return Err(SmootherError::BadSeed { value: seed });
        }
        let config = ApartmentConfig::default();
        let base = config.build(seed as u64)?;
        let plan = FloorPlan::new(&config.layout);
        let settings = Settings::default();
        let mut workspaces = Workspaces::default();
        let mut run = Run::new(&base, &settings, settings.start, &mut workspaces)?;
        run.run_to_end()?;
        let readouts = run.readouts()?;
        Ok(SmootherFigure {
            base,
            plan,
            settings,
            run,
            readouts,
            bad_row: None,
            ellipses: false,
            selected: None,
            drawn: CanvasSize::UNDRAWN,
            workspaces,
            theme: Theme::Light,
            frames: SmootherFrames::default(),
        })
    }

    /// Solves the bad-start row at the current settings, if it is not
    /// solved yet (see [`try_new_deferred`](Self::try_new_deferred)).
    pub fn try_solve_bad_row(&mut self) -> Result<(), SmootherError> {
        if self.bad_row.is_none() {
            let settings = self.settings.clone();
            self.bad_row = Some(self.solve_bad_row(&settings)?);
        }
        Ok(())
    }

    /// The book's scene and seed.
    pub fn apartment() -> Result<SmootherFigure, SmootherError> {
        SmootherFigure::try_new("apartment", DEFAULT_SEED as f64)
    }

    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    pub fn readouts(&self) -> &Readouts {
        &self.readouts
    }

    /// The second row of tiles: the same graph solved from the bad start;
    /// `None` while a deferred row waits to be solved.
    pub fn bad_row(&self) -> Option<&Readouts> {
        self.bad_row.as_ref()
    }

    pub fn ellipses(&self) -> bool {
        self.ellipses
    }

    /// Applies new settings: rebuilds, solves to the end; keeps the old
    /// settings if anything fails.
    fn apply(&mut self, settings: Settings) -> Result<(), SmootherError> {
        let mut run = Run::new(&self.base, &settings, settings.start, &mut self.workspaces)?;
        run.run_to_end()?;
        let readouts = run.readouts()?;
        let bad_row = self.solve_bad_row(&settings)?;
        if run.scene.graph().len() != self.run.scene.graph().len() {
            self.selected = None;
        }
        self.settings = settings;
        if let Some(old) = std::mem::replace(&mut self.run, run).into_workspace() {
            self.workspaces.give(old);
        }
        self.readouts = readouts;
        self.bad_row = Some(bad_row);
        Ok(())
    }

    fn solve_bad_row(&mut self, settings: &Settings) -> Result<Readouts, SmootherError> {
        let mut bad = Run::new(&self.base, settings, StartName::Bad, &mut self.workspaces)?;
        bad.run_to_end()?;
        let readouts = bad.readouts();
        if let Some(ws) = bad.into_workspace() {
            self.workspaces.give(ws);
        }
        readouts
    }

    pub fn try_set_inject(&mut self, on: bool) -> Result<(), SmootherError> {
        let settings = Settings {
            inject: on,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    /// The false closure's error, 0–[`MAX_LIE`] m.
    pub fn try_set_lie(&mut self, metres: f64) -> Result<(), SmootherError> {
        let lie = in_range("lie", metres, 0.0, MAX_LIE, "m")?;
        let settings = Settings {
            lie,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    /// One of [`BACK_ENDS`], on every factor.
    pub fn try_set_kernel(&mut self, name: &str) -> Result<(), SmootherError> {
        let settings = Settings {
            kernel: back_end_named(name)?,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_set_kernel_param(&mut self, value: f64) -> Result<(), SmootherError> {
        let kernel_param = self.settings.kernel.check(value)?;
        let settings = Settings {
            kernel_param,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    /// `odometry` or `bad`.
    pub fn try_set_init(&mut self, name: &str) -> Result<(), SmootherError> {
        let settings = Settings {
            start: StartName::parse(name)?,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn set_ellipses(&mut self, on: bool) {
        self.ellipses = on;
    }

    /// One LM trial (one GNC stage); false once the solve has stopped.
    pub fn try_step(&mut self) -> Result<bool, SmootherError> {
        let stepped = self.run.step()?;
        self.readouts = self.run.readouts()?;
        Ok(stepped)
    }

    pub fn try_run_to_end(&mut self) -> Result<(), SmootherError> {
        self.run.run_to_end()?;
        self.readouts = self.run.readouts()?;
        Ok(())
    }

    pub fn try_reset(&mut self) -> Result<(), SmootherError> {
        self.run.reset()?;
        self.readouts = self.run.readouts()?;
        Ok(())
    }

    pub fn done(&self) -> bool {
        self.run.done()
    }

    /// The certificate of global optimality for the estimate shown
    /// ([`certify::verdict`](springs_solver::certify::verdict)): under least
    /// squares the Apartment's map is certified (its sightings eliminated
    /// into the pose graph); under a robust kernel it is not certifiable.
    pub fn certificate(&self) -> Verdict {
        verdict(self.run.scene.graph(), self.run.values())
    }

    /// Whether a step is a GNC stage rather than an LM trial.
    pub fn steps_are_stages(&self) -> bool {
        self.run.is_gnc()
    }

    /// The figure as a premultiplied pixmap, `width × height` device
    /// pixels at `dpr` (also what the CLI writes to PNG).
    pub fn render_pixmap(
        &self,
        width: u32,
        height: u32,
        dpr: f64,
    ) -> Result<Pixmap, SmootherError> {
        let size = CanvasSize::new(width, height, dpr)?;
        Ok(render_smoother(&self.view()?, width, height, size.dpr))
    }

    /// [`render_pixmap`](Self::render_pixmap), remembering the frame for
    /// [`hover`](Self::hover) and keeping what the next frame can reuse
    /// (the same pixels, fewer drawn: [`SmootherFrames`]).
    pub fn render(&mut self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, SmootherError> {
        let size = CanvasSize::new(width, height, dpr)?;
        let view = self.view()?;
        let pixmap = self.frames.render(&view, width, height, size.dpr);
        self.drawn = size;
        Ok(pixmap)
    }

    /// Highlights the spring under the CSS-pixel point (x, y) of the last
    /// render and describes it, or clears the highlight.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let view = self.view().ok()?;
        let CanvasSize { width, height, dpr } = self.drawn;
        self.selected = if x.is_finite() && y.is_finite() {
            hit_test(&view, width, height, dpr, x as f32, y as f32)
        } else {
            None
        };
        self.selected.map(|k| self.describe(k))
    }

    /// Moves the highlight `delta` places through the springs ordered from
    /// the tensest down (from the top when nothing is highlighted), and
    /// describes the new one.
    pub fn focus_spring(&mut self, delta: i32) -> Option<String> {
        let errors = self.run.errors();
        if errors.is_empty() {
            return None;
        }
        let mut ranked: Vec<usize> = (0..errors.len()).collect();
        sort_indices_by(&mut ranked, &mut |a, b| errors[b].total_cmp(&errors[a]));
        let n = ranked.len() as i64;
        let next = match self
            .selected
            .and_then(|k| ranked.iter().position(|&r| r == k))
        {
            Some(at) => (at as i64 + delta as i64).rem_euclid(n),
            None if delta < 0 => n - 1,
            None => 0,
        };
        let k = ranked[next as usize];
        self.selected = Some(k);
        Some(self.describe(k))
    }

    pub fn clear_focus(&mut self) {
        self.selected = None;
    }

    /// "odometry x₁₂→x₁₃: e = 1.3σ", with the weight when the kernel is robust.
    pub fn describe(&self, k: usize) -> String {
        let Some(f) = self.run.graph().factor(k) else {
            return String::new();
        };
        let e = f.error(self.run.values());
        let mut s = format!("{}: {}", plain(&label(&self.run.scene, k)), format_sigma(e));
        if f.kernel != Kernel::L2 {
            let _ = write!(s, ", weight {}", format::weight(f.kernel.weight(e)));
        }
        s
    }

    /// "tensest spring: false loop closure x₂–x₃₁, e = 35σ".
    pub fn worst(&self) -> String {
        match self.run.scene.worst_factor(self.run.values()) {
            Ok((k, e)) => format!(
                "tensest spring: {}, {}",
                plain(&label(&self.run.scene, k)),
                format_sigma(e)
            ),
            Err(e) => e.to_string(),
        }
    }

    /// Where the solve stands, in words.
    pub fn status(&self) -> String {
        self.run.status()
    }

    /// The figure's state: the scene and the current estimate as plain data.
    pub fn view(&self) -> Result<SmootherView, SmootherError> {
        let view = to_view::smoother_view(&self.run, &self.plan, self.selected, self.ellipses)?;
        Ok(SmootherView {
            theme: self.theme,
            ..view
        })
    }

    /// The palette the figure is drawn in (a reader's colour scheme).
    pub fn set_theme(&mut self, theme: Theme) {
        self.theme = theme;
    }
}
