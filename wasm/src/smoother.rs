//! w15.1, the loop-closure smoother, as JavaScript sees it.
//!
//! ```text
//! const s = new Smoother("apartment", 42);   // solved, from dead reckoning
//! s.set_inject(true); s.set_kernel("gm");    // every change re-solves
//! s.reset(); while (s.step()) { … }          // or replay it one LM trial at a time
//! s.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()), w, h);
//! ```
//!
//! Every setter validates its input, rebuilds the graph (the false closure
//! in or out, the kernel on both loop closures as in the chapter's factrs
//! listing, the chosen start) and runs Levenberg–Marquardt to the end, so a
//! change is one call and the next `render` shows its result. `reset` goes
//! back to the start and `step` replays the solve one trial at a time.
//! The second row of stat tiles (`bad_*`) is the same graph solved from the
//! bad start, always to the end.

use std::fmt::Write as _;

use springs_scenes::apartment::{
    initial_estimate, ApartmentConfig, FloorPlan, Start, BAD_START_TURN_BIAS, DEFAULT_SEED,
};
use springs_scenes::outliers::{inject_false_closure, FalseClosure, DEFAULT_LIE};
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::optimizer::{LevenbergMarquardt, LmConfig, Termination, Workspace};
use springs_solver::{Kernel, Key, Marginals, Values};
use springs_widgets::canvas::body_to_world;
use springs_widgets::smoother::{
    format_sigma, hit_test, render_smoother, Pose, SmootherView, Spring, SpringKind, Trial,
};
use springs_widgets::to_straight_rgba;
use tiny_skia::Pixmap;
use wasm_bindgen::prelude::*;

use crate::error::{in_range, js, FigureError};

/// The false closure's lie is dialled between 0 and this, in metres.
pub const MAX_LIE: f64 = 5.0;
/// The kernel parameter (Huber's k, the others' c) range, in σ.
pub const KERNEL_PARAM_MIN: f64 = 0.1;
pub const KERNEL_PARAM_MAX: f64 = 10.0;
/// The largest seed a JavaScript number holds exactly.
const MAX_SEED: f64 = 9_007_199_254_740_991.0;
/// Largest canvas side, in device pixels.
const MAX_SIDE: u32 = 4096;

const KERNELS: [&str; 4] = ["l2", "huber", "cauchy", "gm"];

/// Where the optimizer starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartName {
    /// Dead reckoning: the odometry chained as reported.
    Odometry,
    /// The chapter's bad start: every turn over-reported by a further 25 %.
    Bad,
}

impl StartName {
    pub fn parse(name: &str) -> Result<Self, FigureError> {
        match name {
            "odometry" => Ok(StartName::Odometry),
            "bad" => Ok(StartName::Bad),
            other => Err(FigureError::new(format!(
                "init must be 'odometry' or 'bad', got '{other}'"
            ))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StartName::Odometry => "odometry",
            StartName::Bad => "bad",
        }
    }

    fn start(self) -> Start {
        match self {
            StartName::Odometry => Start::DeadReckoning,
            StartName::Bad => Start::BadOdometry {
                extra_turn_bias: BAD_START_TURN_BIAS,
            },
        }
    }
}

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
    /// LM trials so far (accepted or rejected).
    pub iterations: usize,
    /// `w = ρ′(e)/e` of the false closure, when it is in the graph.
    pub false_weight: Option<f64>,
    /// Its whitened residual, σ.
    pub false_sigma: Option<f64>,
}

/// The figure's settings, all validated.
#[derive(Clone, Debug, PartialEq)]
struct Settings {
    inject: bool,
    lie: f64,
    kernel: &'static str,
    kernel_param: f64,
    start: StartName,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            inject: false,
            lie: DEFAULT_LIE,
            kernel: "l2",
            kernel_param: 1.0,
            start: StartName::Odometry,
        }
    }
}

impl Settings {
    fn kernel(&self) -> Result<Kernel, FigureError> {
        Ok(Kernel::from_name(self.kernel, self.kernel_param)?)
    }
}

/// One Levenberg–Marquardt solve of one graph from one start.
struct Run {
    scene: Scene,
    false_factor: Option<usize>,
    start: Values,
    workspace: Workspace,
    lm: LevenbergMarquardt,
}

impl Run {
    fn new(base: &Scene, settings: &Settings, start: &Values) -> Result<Run, FigureError> {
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
        scene.set_kernel_on(
            &[FactorKind::LoopClosure, FactorKind::FalseLoopClosure],
            settings.kernel()?,
        );
        let config = LmConfig::default();
        let workspace = Workspace::new(scene.graph(), start, &config.ordering)?;
        let lm = LevenbergMarquardt::new(scene.graph(), &workspace, start.clone(), config)?;
        Ok(Run {
            scene,
            false_factor,
            start: start.clone(),
            workspace,
            lm,
        })
    }

    fn reset(&mut self) -> Result<(), FigureError> {
        self.lm = LevenbergMarquardt::new(
            self.scene.graph(),
            &self.workspace,
            self.start.clone(),
            LmConfig::default(),
        )?;
        Ok(())
    }

    /// One trial; false once the optimizer has stopped.
    fn step(&mut self) -> Result<bool, FigureError> {
        Ok(self
            .lm
            .step(self.scene.graph(), &mut self.workspace)?
            .is_some())
    }

    fn run_to_end(&mut self) -> Result<(), FigureError> {
        while self.step()? {}
        Ok(())
    }

    fn values(&self) -> &Values {
        self.lm.values()
    }

    fn readouts(&self) -> Result<Readouts, FigureError> {
        let (scene, values) = (&self.scene, self.values());
        let false_factor = self.false_factor.and_then(|k| scene.graph().factor(k));
        Ok(Readouts {
            rmse: scene.trajectory_rmse(values)?,
            landmark_rmse: scene.landmark_rmse(values)?,
            drift: scene.final_drift(values)?,
            cost: self.lm.cost(),
            iterations: self.lm.report().iterations(),
            false_weight: false_factor.map(|f| f.kernel.weight(f.error(values))),
            false_sigma: false_factor.map(|f| f.error(values)),
        })
    }

    /// `eₖ` for every factor at the current estimate.
    fn errors(&self) -> Vec<f64> {
        self.scene.factor_errors(self.values())
    }
}

/// w15.1: the Apartment loop, smoothed by Levenberg–Marquardt, with a false
/// loop closure to inject and a robust kernel to defend against it.
#[wasm_bindgen]
pub struct Smoother {
    base: Scene,
    plan: FloorPlan,
    /// Dead reckoning and the bad start, for the base scene.
    starts: [Values; 2],
    settings: Settings,
    run: Run,
    readouts: Readouts,
    bad_row: Readouts,
    ellipses: bool,
    /// The highlighted spring (hovered or focused), a factor index.
    selected: Option<usize>,
    /// The last render's size, for hit tests.
    frame: (u32, u32, f32),
    pixels: Vec<u8>,
}

/// The plain-Rust API, tested natively.
impl Smoother {
    pub fn try_new(scene: &str, seed: f64) -> Result<Smoother, FigureError> {
        crate::panic_hook::install();
        if scene != "apartment" {
            return Err(FigureError::new(format!(
                "unknown scene '{scene}': w15.1 runs on 'apartment'"
            )));
        }
        if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= MAX_SEED) {
            return Err(FigureError::new(format!(
                "seed must be a whole number between 0 and 2^53 − 1, got {seed}"
            )));
        }
        let config = ApartmentConfig::default();
        let base = config.build(seed as u64)?;
        let plan = FloorPlan::new(&config.layout);
        let starts = [
            initial_estimate(&base, StartName::Odometry.start())?,
            initial_estimate(&base, StartName::Bad.start())?,
        ];
        let settings = Settings::default();
        let mut run = Run::new(&base, &settings, &starts[0])?;
        run.run_to_end()?;
        let readouts = run.readouts()?;
        let mut smoother = Smoother {
            base,
            plan,
            starts,
            settings,
            run,
            readouts,
            bad_row: readouts,
            ellipses: false,
            selected: None,
            frame: (1, 1, 1.0),
            pixels: Vec::new(),
        };
        smoother.solve_bad_row()?;
        Ok(smoother)
    }

    /// The book's scene and seed.
    pub fn apartment() -> Result<Smoother, FigureError> {
        Smoother::try_new("apartment", DEFAULT_SEED as f64)
    }

    pub fn readouts(&self) -> &Readouts {
        &self.readouts
    }

    pub fn bad_row(&self) -> &Readouts {
        &self.bad_row
    }

    fn start_values(&self, start: StartName) -> &Values {
        match start {
            StartName::Odometry => &self.starts[0],
            StartName::Bad => &self.starts[1],
        }
    }

    /// Applies new settings: rebuilds, solves to the end, keeps the old
    /// settings if anything fails.
    fn apply(&mut self, settings: Settings) -> Result<(), FigureError> {
        let mut run = Run::new(&self.base, &settings, self.start_values(settings.start))?;
        run.run_to_end()?;
        let readouts = run.readouts()?;
        let old = std::mem::replace(&mut self.settings, settings);
        if let Err(e) = self.solve_bad_row() {
            self.settings = old;
            return Err(e);
        }
        if run.scene.graph().len() != self.run.scene.graph().len() {
            self.selected = None;
        }
        self.run = run;
        self.readouts = readouts;
        Ok(())
    }

    fn solve_bad_row(&mut self) -> Result<(), FigureError> {
        let mut bad = Run::new(&self.base, &self.settings, &self.starts[1])?;
        bad.run_to_end()?;
        self.bad_row = bad.readouts()?;
        Ok(())
    }

    pub fn try_set_inject(&mut self, on: bool) -> Result<(), FigureError> {
        let settings = Settings {
            inject: on,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_set_lie(&mut self, metres: f64) -> Result<(), FigureError> {
        let lie = in_range("lie", metres, 0.0, MAX_LIE, "m")?;
        let settings = Settings {
            lie,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_set_kernel(&mut self, name: &str) -> Result<(), FigureError> {
        let kernel = KERNELS.iter().find(|k| **k == name).ok_or_else(|| {
            FigureError::new(format!(
                "kernel must be one of l2, huber, cauchy, gm, got '{name}'"
            ))
        })?;
        let settings = Settings {
            kernel,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_set_kernel_param(&mut self, value: f64) -> Result<(), FigureError> {
        let kernel_param = in_range(
            "kernel parameter",
            value,
            KERNEL_PARAM_MIN,
            KERNEL_PARAM_MAX,
            "σ",
        )?;
        let settings = Settings {
            kernel_param,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_set_init(&mut self, name: &str) -> Result<(), FigureError> {
        let settings = Settings {
            start: StartName::parse(name)?,
            ..self.settings.clone()
        };
        self.apply(settings)
    }

    pub fn try_step(&mut self) -> Result<bool, FigureError> {
        let stepped = self.run.step()?;
        self.readouts = self.run.readouts()?;
        Ok(stepped)
    }

    pub fn try_run_to_end(&mut self) -> Result<(), FigureError> {
        self.run.run_to_end()?;
        self.readouts = self.run.readouts()?;
        Ok(())
    }

    pub fn try_reset(&mut self) -> Result<(), FigureError> {
        self.run.reset()?;
        self.readouts = self.run.readouts()?;
        Ok(())
    }

    /// The figure as a premultiplied pixmap, `width × height` device
    /// pixels at `dpr` (also what the CLI writes to PNG).
    pub fn render_pixmap(&self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, FigureError> {
        if !(1..=MAX_SIDE).contains(&width) || !(1..=MAX_SIDE).contains(&height) {
            return Err(FigureError::new(format!(
                "canvas must be between 1 and {MAX_SIDE} device pixels on each side, got {width} × {height}"
            )));
        }
        let dpr = in_range("devicePixelRatio", dpr, 0.25, 8.0, "")? as f32;
        Ok(render_smoother(&self.view()?, width, height, dpr))
    }

    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        let pixmap = self.render_pixmap(width, height, dpr)?;
        self.pixels = to_straight_rgba(&pixmap);
        self.frame = (width, height, dpr as f32);
        Ok(())
    }

    /// Highlights the spring under the CSS-pixel point (x, y) of the last
    /// render and describes it, or clears the highlight.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let view = self.view().ok()?;
        let (w, h, dpr) = self.frame;
        self.selected = if x.is_finite() && y.is_finite() {
            hit_test(&view, w, h, dpr, x as f32, y as f32)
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
        ranked.sort_by(|&a, &b| errors[b].total_cmp(&errors[a]));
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
        let Some(f) = self.run.scene.graph().factor(k) else {
            return String::new();
        };
        let e = f.error(self.run.values());
        let mut s = format!("{}: {}", plain(&self.label(k)), format_sigma(e));
        if f.kernel != Kernel::L2 {
            let _ = write!(s, ", weight {}", weight(f.kernel.weight(e)));
        }
        s
    }

    /// "tensest spring: false loop closure x₃–x₂₆, e = 35σ".
    pub fn worst(&self) -> String {
        match self.run.scene.worst_factor(self.run.values()) {
            Ok((k, e)) => format!(
                "tensest spring: {}, {}",
                plain(&self.label(k)),
                format_sigma(e)
            ),
            Err(e) => e.to_string(),
        }
    }

    /// A factor's name in the figure's markup: "loop closure $x$₅₄–$x$₀".
    fn label(&self, k: usize) -> String {
        let Some(info) = self.run.scene.info(k) else {
            return String::new();
        };
        let keys: Vec<String> = info.keys.iter().map(|key| key_markup(*key)).collect();
        match info.kind {
            FactorKind::Prior => format!("prior on {}", keys.join("")),
            FactorKind::Odometry | FactorKind::Sighting => {
                format!("{} {}", info.kind.name(), keys.join("→"))
            }
            _ => format!("{} {}", info.kind.name(), keys.join("–")),
        }
    }

    /// Where the solve stands, in words.
    pub fn status(&self) -> String {
        let report = self.run.lm.report();
        let n = report.iterations();
        let trials = if n == 1 { "trial" } else { "trials" };
        match report.termination {
            Termination::Running if n == 0 => "at the start, before any LM trial".to_string(),
            Termination::Running => format!("after {n} LM {trials}"),
            t => format!("{}, after {n} LM {trials}", t.describe()),
        }
    }

    pub fn done(&self) -> bool {
        self.run.lm.is_done()
    }

    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }

    /// The figure's state: the scene and the current estimate as plain data.
    fn view(&self) -> Result<SmootherView, FigureError> {
        let run = &self.run;
        let (scene, values) = (&run.scene, run.values());
        let poses = |v: &Values| -> Vec<Pose> {
            v.poses
                .iter()
                .map(|p| Pose::new(p.x(), p.y(), p.theta()))
                .collect()
        };
        let point = |key: Key| -> [f64; 2] {
            match key {
                Key::Pose(i) => values
                    .poses
                    .get(i)
                    .map_or([f64::NAN; 2], |p| [p.x(), p.y()]),
                Key::Landmark(j) => values
                    .landmarks
                    .get(j)
                    .map_or([f64::NAN; 2], |m| [m.x, m.y]),
                Key::Scalar(_) => [f64::NAN; 2],
            }
        };
        let springs = scene
            .graph()
            .factors()
            .iter()
            .zip(scene.factors())
            .enumerate()
            .map(|(k, (f, info))| {
                let from = info.keys.first().map_or([f64::NAN; 2], |&key| point(key));
                let to = info.keys.get(1).map_or(from, |&key| point(key));
                let e = f.error(values);
                Spring {
                    from,
                    to,
                    kind: spring_kind(info.kind),
                    e,
                    weight: f.kernel.weight(e),
                    label: self.label(k),
                }
            })
            .collect();
        let walls: Vec<[[f64; 2]; 2]> = self
            .plan
            .walls
            .iter()
            .map(|w| [[w.a.x, w.a.y], [w.b.x, w.b.y]])
            .collect();
        let report = run.lm.report();
        let mut view = SmootherView {
            world: bounds(&walls),
            walls,
            truth: scene.truth.as_ref().map(poses).unwrap_or_default(),
            dead_reckoning: scene.dead_reckoning.as_ref().map(poses).unwrap_or_default(),
            estimate: poses(values),
            landmarks_truth: scene
                .truth
                .as_ref()
                .map(|t| t.landmarks.iter().map(|m| [m.x, m.y]).collect())
                .unwrap_or_default(),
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
            hovered: self.selected,
            ..SmootherView::default()
        };
        view.layers.ellipses = self.ellipses;
        if self.ellipses {
            let (poses, landmarks) = self.covariances()?;
            view.pose_covariances = poses;
            view.landmark_covariances = landmarks;
        }
        Ok(view)
    }

    /// Position marginals of every pose (rotated to the world frame) and
    /// landmark, from Ω at the current estimate.
    #[allow(clippy::type_complexity)]
    fn covariances(
        &self,
    ) -> Result<(Vec<Option<[[f64; 2]; 2]>>, Vec<Option<[[f64; 2]; 2]>>), FigureError> {
        let values = self.run.values();
        let mut marginals = Marginals::new(self.run.scene.graph(), values)?;
        let block = |m: &nalgebra::DMatrix<f64>| [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]];
        let mut poses = Vec::with_capacity(values.poses.len());
        for (i, p) in values.poses.iter().enumerate() {
            let c = marginals.covariance(Key::Pose(i))?;
            poses.push(Some(body_to_world(block(&c), p.theta())));
        }
        let mut landmarks = Vec::with_capacity(values.landmarks.len());
        for j in 0..values.landmarks.len() {
            landmarks.push(Some(block(&marginals.covariance(Key::Landmark(j))?)));
        }
        Ok((poses, landmarks))
    }
}

/// The floor plan's extent plus a margin, so the view stays put while the
/// estimate moves.
fn bounds(walls: &[[[f64; 2]; 2]]) -> Option<[[f64; 2]; 2]> {
    const PAD: f64 = 0.6;
    let mut b: Option<[[f64; 2]; 2]> = None;
    for &p in walls.iter().flatten() {
        let [lo, hi] = b.get_or_insert([p, p]);
        *lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        *hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    b.map(|[lo, hi]| [[lo[0] - PAD, lo[1] - PAD], [hi[0] + PAD, hi[1] + PAD]])
}

fn spring_kind(kind: FactorKind) -> SpringKind {
    match kind {
        FactorKind::Prior => SpringKind::Prior,
        FactorKind::Odometry | FactorKind::Other => SpringKind::Odometry,
        FactorKind::LoopClosure => SpringKind::LoopClosure,
        FactorKind::Sighting => SpringKind::Sighting,
        FactorKind::FalseLoopClosure => SpringKind::FalseClosure,
    }
}

/// `$x$₁₂` for pose 12, `$m$₃` for landmark 3.
fn key_markup(key: Key) -> String {
    let letter = match key {
        Key::Pose(_) => 'x',
        Key::Landmark(_) => 'm',
        Key::Scalar(_) => 'y',
    };
    let digits: String = key
        .index()
        .to_string()
        .chars()
        .filter_map(|d| d.to_digit(10))
        .filter_map(|d| char::from_u32(0x2080 + d))
        .collect();
    format!("${letter}${digits}")
}

/// Markup without its `$` signs, for the DOM.
fn plain(markup: &str) -> String {
    markup.replace('$', "")
}

fn weight(w: f64) -> String {
    if w >= 0.01 {
        format!("{w:.3}")
    } else {
        format!("{w:.1e}")
    }
}

/// The JavaScript API. Methods taking input return `Result`, so a bad value
/// becomes an exception with the message of [`FigureError`].
#[wasm_bindgen]
impl Smoother {
    /// `new Smoother("apartment", 42)`: the scene, solved from dead reckoning.
    #[wasm_bindgen(constructor)]
    pub fn new(scene: &str, seed: f64) -> Result<Smoother, JsError> {
        Smoother::try_new(scene, seed).map_err(js)
    }

    pub fn set_inject(&mut self, on: bool) -> Result<(), JsError> {
        self.try_set_inject(on).map_err(js)
    }

    /// The false closure's error, 0–5 m.
    pub fn set_lie(&mut self, metres: f64) -> Result<(), JsError> {
        self.try_set_lie(metres).map_err(js)
    }

    /// `l2`, `huber`, `cauchy` or `gm`, on both loop closures.
    pub fn set_kernel(&mut self, name: &str) -> Result<(), JsError> {
        self.try_set_kernel(name).map_err(js)
    }

    /// Huber's k or the others' c, in σ.
    pub fn set_kernel_param(&mut self, value: f64) -> Result<(), JsError> {
        self.try_set_kernel_param(value).map_err(js)
    }

    /// `odometry` or `bad`.
    pub fn set_init(&mut self, name: &str) -> Result<(), JsError> {
        self.try_set_init(name).map_err(js)
    }

    /// Draw the 95 % covariance ellipses from the marginals.
    pub fn set_ellipses(&mut self, on: bool) {
        self.ellipses = on;
    }

    /// One LM trial; false once the solve has stopped.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.try_step().map_err(js)
    }

    pub fn run_to_end(&mut self) -> Result<(), JsError> {
        self.try_run_to_end().map_err(js)
    }

    /// Back to the start, before the first trial.
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.try_reset().map_err(js)
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.done()
    }

    /// Draws into the pixel buffer: `width × height` device pixels at `dpr`.
    pub fn render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), JsError> {
        self.try_render(width, height, dpr).map_err(js)
    }

    /// Where the straight-alpha RGBA pixels of the last render start in wasm memory.
    pub fn pixels_ptr(&self) -> *const u8 {
        self.pixels.as_ptr()
    }

    pub fn pixels_len(&self) -> usize {
        self.pixels.len()
    }

    /// Names the spring under (x, y), CSS px from the canvas's top left.
    #[wasm_bindgen(js_name = hover)]
    pub fn js_hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.hover(x, y)
    }

    /// Keyboard: the next (+1) or previous (−1) spring, tensest first.
    #[wasm_bindgen(js_name = focus_spring)]
    pub fn js_focus_spring(&mut self, delta: i32) -> Option<String> {
        self.focus_spring(delta)
    }

    #[wasm_bindgen(js_name = clear_focus)]
    pub fn js_clear_focus(&mut self) {
        self.clear_focus()
    }

    #[wasm_bindgen(js_name = worst)]
    pub fn js_worst(&self) -> String {
        self.worst()
    }

    #[wasm_bindgen(js_name = status)]
    pub fn js_status(&self) -> String {
        self.status()
    }

    /// The settings, as the controls show them.
    #[wasm_bindgen(getter)]
    pub fn inject(&self) -> bool {
        self.settings.inject
    }

    #[wasm_bindgen(getter)]
    pub fn lie(&self) -> f64 {
        self.settings.lie
    }

    #[wasm_bindgen(getter)]
    pub fn kernel(&self) -> String {
        self.settings.kernel.to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn kernel_param(&self) -> f64 {
        self.settings.kernel_param
    }

    #[wasm_bindgen(getter)]
    pub fn init(&self) -> String {
        self.settings.start.name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn ellipses(&self) -> bool {
        self.ellipses
    }

    #[wasm_bindgen(getter)]
    pub fn rmse(&self) -> f64 {
        self.readouts.rmse
    }

    #[wasm_bindgen(getter)]
    pub fn landmark_rmse(&self) -> f64 {
        self.readouts.landmark_rmse
    }

    #[wasm_bindgen(getter)]
    pub fn drift(&self) -> f64 {
        self.readouts.drift
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.readouts.cost
    }

    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.readouts.iterations as u32
    }

    /// `undefined` when no false closure is injected.
    #[wasm_bindgen(getter)]
    pub fn false_weight(&self) -> Option<f64> {
        self.readouts.false_weight
    }

    #[wasm_bindgen(getter)]
    pub fn false_sigma(&self) -> Option<f64> {
        self.readouts.false_sigma
    }

    #[wasm_bindgen(getter)]
    pub fn bad_rmse(&self) -> f64 {
        self.bad_row.rmse
    }

    #[wasm_bindgen(getter)]
    pub fn bad_landmark_rmse(&self) -> f64 {
        self.bad_row.landmark_rmse
    }

    #[wasm_bindgen(getter)]
    pub fn bad_drift(&self) -> f64 {
        self.bad_row.drift
    }

    #[wasm_bindgen(getter)]
    pub fn bad_cost(&self) -> f64 {
        self.bad_row.cost
    }

    #[wasm_bindgen(getter)]
    pub fn bad_iterations(&self) -> u32 {
        self.bad_row.iterations as u32
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_weight(&self) -> Option<f64> {
        self.bad_row.false_weight
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_sigma(&self) -> Option<f64> {
        self.bad_row.false_sigma
    }
}

// Natively; inside wasm the same checks run from tests/node_selfcheck.rs.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn smoother() -> Smoother {
        Smoother::apartment().expect("the book's scene builds")
    }

    // The chapter's numbers (0.197 m clean, ≥ 3× with the lie, Geman–McClure
    // within 10 %) are the scenes' calibration, pinned by springs-scenes and
    // by the browser test; here only the plumbing's direction is checked.
    #[test]
    fn clean_solve_converges() {
        let s = smoother();
        let r = s.readouts();
        assert!(r.rmse.is_finite() && r.rmse < 1.0, "rmse {}", r.rmse);
        assert!(r.iterations > 0 && s.done());
        assert_eq!(r.false_weight, None);
        assert!(s.status().starts_with("converged"), "{}", s.status());
    }

    #[test]
    fn inject_hurts_and_a_robust_kernel_heals() {
        let mut s = smoother();
        let clean = s.readouts().rmse;
        s.try_set_inject(true).unwrap();
        let l2 = s.readouts().rmse;
        assert!(l2 > clean, "clean {clean}, injected {l2}");
        assert_eq!(s.readouts().false_weight, Some(1.0));
        s.try_set_kernel("gm").unwrap();
        let gm = s.readouts().rmse;
        assert!(
            (gm - clean).abs() < (l2 - clean).abs(),
            "clean {clean}, l2 {l2}, gm {gm}"
        );
        assert!(s.readouts().false_weight.unwrap() < 1e-2);
        s.try_set_inject(false).unwrap();
        assert_eq!(s.readouts().false_sigma, None);
        assert!((s.readouts().rmse - clean).abs() < 0.05);
    }

    #[test]
    fn bad_input_is_refused_with_a_message() {
        let mut s = smoother();
        let e = s.try_set_lie(12.0).unwrap_err();
        assert_eq!(e.message(), "lie must be between 0 and 5 m, got 12");
        assert!(s.try_set_lie(f64::NAN).is_err());
        assert!(s
            .try_set_kernel("tukey")
            .unwrap_err()
            .message()
            .contains("tukey"));
        assert!(s.try_set_kernel_param(0.0).is_err());
        assert!(s.try_set_init("good").is_err());
        assert!(s.try_render(0, 10, 1.0).is_err());
        assert!(s.try_render(10, 10, f64::INFINITY).is_err());
        assert!(Smoother::try_new("office", 42.0).is_err());
        assert!(Smoother::try_new("apartment", -1.0).is_err());
        assert!(Smoother::try_new("apartment", 1.5).is_err());
        // A refused value leaves the figure as it was.
        assert_eq!(s.settings, Settings::default());
    }

    #[test]
    fn reset_and_step_replay_the_solve() {
        let mut s = smoother();
        let end = *s.readouts();
        s.try_reset().unwrap();
        assert_eq!(s.readouts().iterations, 0);
        assert!(s.readouts().rmse > end.rmse);
        let mut n = 0;
        while s.try_step().unwrap() {
            n += 1;
        }
        assert_eq!(n, end.iterations);
        assert_eq!(*s.readouts(), end);
    }

    #[test]
    fn render_is_straight_rgba_and_hover_names_a_spring() {
        let mut s = smoother();
        s.try_set_inject(true).unwrap();
        s.try_render(600, 300, 2.0).unwrap();
        assert_eq!(s.pixels().len(), 600 * 300 * 4);
        assert!(s.pixels().chunks(4).any(|p| p[0] != 255 || p[1] != 255));
        let first = s.focus_spring(1).unwrap();
        assert!(first.starts_with("false loop closure"), "{first}");
        assert!(s.focus_spring(-1).is_some());
        s.set_ellipses(true);
        s.try_render(300, 150, 1.0).unwrap();
        assert!(s.hover(-100.0, -100.0).is_none());
        assert!(s.worst().contains("false loop closure"));
    }
}
