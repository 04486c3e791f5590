//! What w15.4 shows: which kernels, their parameter, the e-marker, the axis,
//! and the 1-D location problem (outlier, start, GNC frame). Every setter
//! validates (clamps, or ignores a non-finite number) and returns the value
//! it kept, so the page can put it back on its slider. The numbers the page
//! prints — readouts, the estimate, the GNC frames — come from here, computed
//! by the solver's kernels.

use springs_solver::kernels::{
    GncFamily, GncStage, IrlsConfig, Kernel, KernelError, Location, Scale,
};

use crate::canvas::Theme;

/// A kernel the figure can draw. DCS's parameter is Φ = p² for the
/// figure's parameter p, so every kernel's kink sits at p σ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlotKernel {
    L2,
    Huber,
    Cauchy,
    GemanMcClure,
    Dcs,
    Tls,
}

impl PlotKernel {
    pub const ALL: [PlotKernel; 6] = [
        PlotKernel::L2,
        PlotKernel::Huber,
        PlotKernel::Cauchy,
        PlotKernel::GemanMcClure,
        PlotKernel::Dcs,
        PlotKernel::Tls,
    ];

    /// The solver's short name (`l2`, `huber`, `cauchy`, `gm`, `dcs`, `tls`),
    /// which is also the `<name>` of the page's `kernel-<name>` toggle and
    /// `rho-<name>` / `influence-<name>` / `weight-<name>` readouts.
    pub fn name(self) -> &'static str {
        match self {
            PlotKernel::L2 => "l2",
            PlotKernel::Huber => "huber",
            PlotKernel::Cauchy => "cauchy",
            PlotKernel::GemanMcClure => "gm",
            PlotKernel::Dcs => "dcs",
            PlotKernel::Tls => "tls",
        }
    }

    pub fn from_name(name: &str) -> Result<PlotKernel, KernelError> {
        PlotKernel::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| KernelError::UnknownKernel {
                name: name.to_string(),
            })
    }

    /// The name the figure prints.
    pub fn label(self) -> &'static str {
        match self {
            PlotKernel::L2 => "L2",
            PlotKernel::Huber => "Huber",
            PlotKernel::Cauchy => "Cauchy",
            PlotKernel::GemanMcClure => "Geman–McClure",
            PlotKernel::Dcs => "DCS",
            PlotKernel::Tls => "TLS",
        }
    }

    pub(crate) fn index(self) -> usize {
        match self {
            PlotKernel::L2 => 0,
            PlotKernel::Huber => 1,
            PlotKernel::Cauchy => 2,
            PlotKernel::GemanMcClure => 3,
            PlotKernel::Dcs => 4,
            PlotKernel::Tls => 5,
        }
    }
}

/// How the e axis (and, for `Log`, every value axis) is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Axis {
    /// e from 0 to 40σ; values linear, tall curves clipped at the top.
    #[default]
    Linear,
    /// Log–log: e from 0.1σ to 40σ, values in decades, so power laws are
    /// straight lines (w: slope 0, −1, −2, −4 for L2, Huber, Cauchy, GM).
    Log,
}

impl Axis {
    pub fn name(self) -> &'static str {
        match self {
            Axis::Linear => "linear",
            Axis::Log => "log",
        }
    }

    pub fn from_name(name: &str) -> Option<Axis> {
        match name {
            "linear" => Some(Axis::Linear),
            "log" => Some(Axis::Log),
            _ => None,
        }
    }
}

/// What a pointer can grab.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The e-marker (any of the three kernel panels).
    E,
    /// The initial guess of the location problem.
    Start,
    /// The outlier of the location problem.
    Outlier,
    /// A legend entry: clicking toggles the kernel.
    Kernel(PlotKernel),
}

/// One kernel's values at the e-marker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readout {
    pub kernel: PlotKernel,
    pub rho: f64,
    pub influence: f64,
    pub weight: f64,
}

/// The kernel parameter (Huber's k, the others' c, √Φ for DCS), in σ.
pub const PARAM_RANGE: (f64, f64) = (0.1, 10.0);
/// The e axis, in σ.
pub const E_MAX: f64 = 40.0;
/// The log axis starts here, in σ.
pub const E_MIN_LOG: f64 = 0.1;
/// Where the outlier may be dragged, in σ.
pub const OUTLIER_RANGE: (f64, f64) = (2.0, 38.0);
/// The location panel's estimate axis (and the start's range), in σ.
pub const X_RANGE: (f64, f64) = (-6.0, 42.0);
/// IRLS paths and GNC frames are cut at this many points.
pub const MAX_PATH: usize = 200;
/// One keyboard step of the e-marker, the start or the outlier, in σ.
pub const NUDGE: f64 = 0.5;
/// One keyboard step of the e-marker on the log axis, in decades.
pub const LOG_NUDGE_DECADES: f64 = 0.05;
/// Grid for finding the minima of C(x) over [`X_RANGE`] (0.01σ apart).
const MINIMA_SAMPLES: usize = 4801;

/// The whole state of the w15.4 figure. Build with [`KernelsView::new`]
/// (the chapter's defaults) and change it through the setters.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelsView {
    shown: [bool; 6],
    param: f64,
    e: f64,
    axis: Axis,
    outlier: f64,
    start: f64,
    gnc: Option<usize>,
    theme: Theme,
}

impl Default for KernelsView {
    fn default() -> Self {
        Self::new()
    }
}

fn clamp_or(v: f64, (lo, hi): (f64, f64), keep: f64) -> f64 {
    if v.is_finite() {
        v.clamp(lo, hi)
    } else {
        keep
    }
}

impl KernelsView {
    /// L2, Huber, Cauchy and Geman–McClure on (DCS and TLS off), k = c = 1,
    /// the marker at exercise 3's 30σ, linear axes, the outlier at 12σ and
    /// the start at 9σ — next to the outlier, in Geman–McClure's wrong
    /// basin. GNC not running.
    pub fn new() -> Self {
        KernelsView {
            shown: [true, true, true, true, false, false],
            param: 1.0,
            e: 30.0,
            axis: Axis::Linear,
            outlier: 12.0,
            start: 9.0,
            gnc: None,
            theme: Theme::Light,
        }
    }

    /// The palette it is drawn in.
    pub fn theme(&self) -> Theme {
        self.theme
    }

    pub fn set_theme(&mut self, theme: Theme) {
        self.theme = theme;
    }

    /// `kernel-<name>`: shows or hides one kernel.
    pub fn set_shown(&mut self, kernel: PlotKernel, on: bool) {
        self.shown[kernel.index()] = on;
    }

    /// Flips one kernel; returns whether it is now shown.
    pub fn toggle(&mut self, kernel: PlotKernel) -> bool {
        self.shown[kernel.index()] = !self.shown[kernel.index()];
        self.shown[kernel.index()]
    }

    pub fn is_shown(&self, kernel: PlotKernel) -> bool {
        self.shown[kernel.index()]
    }

    /// The shown kernels, in [`PlotKernel::ALL`] order.
    pub fn shown(&self) -> Vec<PlotKernel> {
        PlotKernel::ALL
            .into_iter()
            .filter(|k| self.is_shown(*k))
            .collect()
    }

    /// `param`: k = c (and √Φ) in σ, clamped to [`PARAM_RANGE`].
    pub fn set_param(&mut self, value: f64) -> f64 {
        self.param = clamp_or(value, PARAM_RANGE, self.param);
        self.param
    }

    pub fn param(&self) -> f64 {
        self.param
    }

    /// `e`: the marker, clamped to `[0, E_MAX]`.
    pub fn set_e(&mut self, value: f64) -> f64 {
        self.e = clamp_or(value, (0.0, E_MAX), self.e);
        self.e
    }

    pub fn e(&self) -> f64 {
        self.e
    }

    pub fn set_axis(&mut self, axis: Axis) {
        self.axis = axis;
    }

    pub fn axis(&self) -> Axis {
        self.axis
    }

    /// `outlier`: its distance in σ, clamped to [`OUTLIER_RANGE`].
    pub fn set_outlier(&mut self, value: f64) -> f64 {
        self.outlier = clamp_or(value, OUTLIER_RANGE, self.outlier);
        self.outlier
    }

    pub fn outlier(&self) -> f64 {
        self.outlier
    }

    /// `start`: IRLS's (and GNC's) initial guess, clamped to [`X_RANGE`].
    pub fn set_start(&mut self, value: f64) -> f64 {
        self.start = clamp_or(value, X_RANGE, self.start);
        self.start
    }

    pub fn start(&self) -> f64 {
        self.start
    }

    /// `gnc`: the GNC frame to show (`None`: GNC off). Clamped to the last
    /// frame; the frames follow the parameter, outlier and start, so the
    /// index is kept (and re-clamped) when they change.
    pub fn set_gnc(&mut self, stage: Option<usize>) -> Option<usize> {
        self.gnc = stage.map(|f| f.min(self.gnc_stage_count().saturating_sub(1)));
        self.gnc
    }

    /// The frame shown, clamped to the frames there are.
    pub fn gnc(&self) -> Option<usize> {
        self.gnc
            .map(|f| f.min(self.gnc_stage_count().saturating_sub(1)))
    }

    /// Advances the animation one frame (starting it if off). Returns false
    /// once the last frame is showing, so `while state.gnc_step() { … }`
    /// plays it through.
    pub fn gnc_step(&mut self) -> bool {
        let last = self.gnc_stage_count().saturating_sub(1);
        match self.gnc() {
            None => {
                self.gnc = Some(0);
                true
            }
            Some(f) if f < last => {
                self.gnc = Some(f + 1);
                true
            }
            Some(_) => false,
        }
    }

    /// The solver kernel drawn for `kernel` at the state's parameter.
    pub fn kernel(&self, kernel: PlotKernel) -> Kernel {
        let p = self.param;
        let built = match kernel {
            PlotKernel::L2 => Ok(Kernel::L2),
            PlotKernel::Huber => Kernel::huber(p),
            PlotKernel::Cauchy => Kernel::cauchy(p),
            PlotKernel::GemanMcClure => Kernel::geman_mcclure(p),
            PlotKernel::Dcs => Kernel::dcs(p * p),
            PlotKernel::Tls => Kernel::truncated_least_squares(p),
        };
        // The parameter is clamped to [0.1, 10], so this never falls back.
        built.unwrap_or(Kernel::L2)
    }

    /// ρ, ρ′ and w of every kernel (shown or not) at the marker.
    pub fn readouts(&self) -> Vec<Readout> {
        PlotKernel::ALL
            .into_iter()
            .map(|k| self.readout(k))
            .collect()
    }

    pub fn readout(&self, kernel: PlotKernel) -> Readout {
        let k = self.kernel(kernel);
        Readout {
            kernel,
            rho: k.rho(self.e),
            influence: k.influence(self.e),
            weight: k.weight(self.e),
        }
    }

    /// The location problem: the solver's demo inliers and the outlier.
    pub fn location(&self) -> Location {
        Location::demo(self.outlier).unwrap_or_default()
    }

    /// IRLS from the start under `kernel`: every iterate, the start first.
    pub fn irls_path(&self, kernel: PlotKernel) -> Vec<f64> {
        let cfg = IrlsConfig {
            max_iterations: MAX_PATH - 1,
            ..IrlsConfig::default()
        };
        self.location().irls(&self.kernel(kernel), self.start, &cfg)
    }

    /// GNC towards Geman–McClure(c = param) from the start: the start, the
    /// least-squares mean, then one frame per μ down to 1.
    pub fn gnc_stages(&self) -> Vec<GncStage> {
        let Ok(c) = Scale::new(self.param) else {
            return Vec::new();
        };
        let mut stages = self.location().gnc(
            GncFamily::GemanMcClure,
            c,
            self.start,
            &IrlsConfig::default(),
        );
        stages.truncate(MAX_PATH);
        stages
    }

    pub fn gnc_stage_count(&self) -> usize {
        self.gnc_stages().len()
    }

    /// The kernel the `estimate` readout follows: Geman–McClure if it is
    /// shown, else the last shown kernel (least squares if none).
    pub fn focus(&self) -> PlotKernel {
        if self.is_shown(PlotKernel::GemanMcClure) {
            PlotKernel::GemanMcClure
        } else {
            self.shown().last().copied().unwrap_or(PlotKernel::L2)
        }
    }

    /// The `estimate` readout: GNC's estimate at the frame shown when GNC is
    /// on; otherwise where IRLS from the start ends under [`Self::focus`].
    pub fn estimate(&self) -> f64 {
        if let Some(f) = self.gnc() {
            if let Some(stage) = self.gnc_stages().get(f) {
                return stage.estimate;
            }
        }
        self.irls_path(self.focus())
            .last()
            .copied()
            .unwrap_or(self.start)
    }

    /// The local minima of the location problem's total cost under
    /// `kernel` over the estimate axis, ascending (a 0.01σ grid, polished
    /// by IRLS): one for a convex kernel, two for Geman–McClure with the
    /// outlier far enough out.
    pub fn minima(&self, kernel: PlotKernel) -> Vec<f64> {
        self.location()
            .local_minima(&self.kernel(kernel), X_RANGE.0, X_RANGE.1, MINIMA_SAMPLES)
    }

    /// The keyboard: moves the e-marker, the start or the outlier by
    /// `steps` steps ([`NUDGE`]σ each; on the log axis e moves by
    /// [`LOG_NUDGE_DECADES`] of a decade instead), clamped like the setters.
    /// Returns the value kept; a legend entry is not nudged (NaN).
    pub fn nudge(&mut self, target: Target, steps: f64) -> f64 {
        if !steps.is_finite() {
            return f64::NAN;
        }
        match target {
            Target::E if self.axis == Axis::Log => {
                let from = self.e.max(E_MIN_LOG);
                self.set_e(from * libm::pow(10.0, LOG_NUDGE_DECADES * steps))
            }
            Target::E => self.set_e(self.e + NUDGE * steps),
            Target::Start => self.set_start(self.start + NUDGE * steps),
            Target::Outlier => self.set_outlier(self.outlier + NUDGE * steps),
            Target::Kernel(_) => f64::NAN,
        }
    }

    /// Applies a drag or click on `target` with the value the pointer
    /// points at ([`hit_test`](super::hit_test) / [`drag_value`](super::drag_value)).
    /// A legend click toggles its kernel (the value is ignored).
    pub fn set(&mut self, target: Target, value: f64) {
        match target {
            Target::E => {
                self.set_e(value);
            }
            Target::Start => {
                self.set_start(value);
            }
            Target::Outlier => {
                self.set_outlier(value);
            }
            Target::Kernel(k) => self.shown[k.index()] = !self.shown[k.index()],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn setters_clamp_and_ignore_garbage() {
        let mut s = KernelsView::new();
        assert_eq!(s.set_param(100.0), 10.0);
        assert_eq!(s.set_param(f64::NAN), 10.0);
        assert_eq!(s.set_e(-3.0), 0.0);
        assert_eq!(s.set_outlier(f64::INFINITY), 12.0);
        assert_eq!(s.set_start(1e9), X_RANGE.1);
        assert!(s.toggle(PlotKernel::Dcs));
        assert_eq!(s.set_gnc(Some(10_000)), Some(s.gnc_stage_count() - 1));
    }

    #[test]
    fn exercise_3_readouts() {
        let s = KernelsView::new();
        let w: Vec<f64> = s.readouts().iter().map(|r| r.weight).collect();
        assert_eq!(
            w[..4],
            [1.0, 1.0 / 30.0, 1.0 / 901.0, 1.0 / (901.0 * 901.0)]
        );
        for r in s.readouts() {
            assert!((r.influence - 30.0 * r.weight).abs() < 1e-12);
        }
        for k in PlotKernel::ALL {
            assert_eq!(PlotKernel::from_name(k.name()), Ok(k));
            assert_eq!(s.kernel(k).name(), k.name());
        }
    }

    #[test]
    fn minima_and_nudges() {
        let mut s = KernelsView::new();
        assert_eq!(s.minima(PlotKernel::GemanMcClure).len(), 2);
        assert_eq!(s.minima(PlotKernel::Huber).len(), 1);
        assert_eq!(s.focus(), PlotKernel::GemanMcClure);
        assert_eq!(s.nudge(Target::E, -2.0), 29.0);
        assert_eq!(s.nudge(Target::Start, 1.0), 9.5);
        assert_eq!(s.nudge(Target::Outlier, 1e6), OUTLIER_RANGE.1);
        assert!(s.nudge(Target::Kernel(PlotKernel::L2), 1.0).is_nan());
        s.set_axis(Axis::Log);
        s.set_e(2.0);
        assert!((s.nudge(Target::E, 20.0) - 20.0).abs() < 1e-9);
        s.set_shown(PlotKernel::GemanMcClure, false);
        assert_eq!(s.focus(), PlotKernel::Cauchy);
    }

    #[test]
    fn the_default_start_shows_the_price_and_gnc_pays_it() {
        let mut s = KernelsView::new();
        assert!(
            (s.estimate() - 12.0).abs() < 0.1,
            "GM from 9σ stays on the outlier"
        );
        while s.gnc_step() {}
        assert!(s.estimate().abs() < 0.5, "GNC: {}", s.estimate());
        assert_eq!(s.gnc(), Some(s.gnc_stage_count() - 1));
    }
}
