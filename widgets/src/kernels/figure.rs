//! w15.4's figure: the [`KernelsView`] a reader changes, checked as a
//! reader can get it wrong, plus the pointer's grab and the status sentence.
//!
//! The view clamps whatever it is given, but a reader's typo should be
//! named, not silently clamped, so every setter here checks its range first
//! and refuses with a message ("param must be between 0.1 and 10 σ, got
//! 50"); a refused value leaves the figure as it was. Presses and drags go
//! through the hit test under the last render's size, and the keyboard's
//! nudges move by the view's own steps, so the caller does no arithmetic on
//! the figure. Changing the parameter, the outlier or the start changes the
//! location problem, so GNC's frames (of the old one) are turned off: the
//! plot goes back to plain IRLS from the (new) start.
//!
//! ```
//! use springs_widgets::kernels::KernelsFigure;
//! let mut fig = KernelsFigure::new();
//! assert_eq!(fig.readout("gm")?.weight, 1.0 / (901.0 * 901.0)); // exercise 3
//! while fig.gnc_step() {}
//! assert!(fig.view().estimate().abs() < 0.5);  // GNC lands among the inliers
//! fig.set_start(1.0)?;                         // a new problem: GNC off
//! assert_eq!(fig.view().gnc(), None);
//! assert_eq!(
//!     fig.set_param(50.0).unwrap_err().to_string(),
//!     "param must be between 0.1 and 10 σ, got 50"
//! );
//! # Ok::<(), springs_widgets::kernels::KernelsError>(())
//! ```

use std::fmt;

use tiny_skia::Pixmap;

use super::{
    drag_value, hit_test, Axis, Hit, KernelsFrames, KernelsView, PlotKernel, Readout, Target,
    E_MAX, OUTLIER_RANGE, PARAM_RANGE, X_RANGE,
};
use crate::canvas::Theme;
use crate::format;
use crate::input::{in_range, CanvasError, CanvasSize, OutOfRange};

/// Why w15.4 refused a request.
#[derive(Clone, Debug, PartialEq)]
pub enum KernelsError {
    /// Not one of [`PlotKernel::ALL`]'s names.
    UnknownKernel {
        name: String,
    },
    UnknownAxis {
        name: String,
    },
    /// Not something the keyboard moves.
    UnknownNudge {
        name: String,
    },
    OutOfRange(OutOfRange),
    Canvas(CanvasError),
}

impl fmt::Display for KernelsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KernelsError::UnknownKernel { name } => {
                let names: Vec<&str> = PlotKernel::ALL.iter().map(|k| k.name()).collect();
                write!(
                    f,
                    "kernel must be one of {}, got '{name}'",
                    names.join(", ")
                )
            }
            KernelsError::UnknownAxis { name } => {
                write!(f, "axis must be 'linear' or 'log', got '{name}'")
            }
            KernelsError::UnknownNudge { name } => write!(
                f,
                "nudge target must be 'e', 'start' or 'outlier', got '{name}'"
            ),
            KernelsError::OutOfRange(e) => e.fmt(f),
            KernelsError::Canvas(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for KernelsError {}

impl From<OutOfRange> for KernelsError {
    fn from(e: OutOfRange) -> Self {
        KernelsError::OutOfRange(e)
    }
}

impl From<CanvasError> for KernelsError {
    fn from(e: CanvasError) -> Self {
        KernelsError::Canvas(e)
    }
}

/// A kernel by the name the page uses (`l2`, …, `tls`).
pub fn kernel_named(name: &str) -> Result<PlotKernel, KernelsError> {
    PlotKernel::from_name(name).map_err(|_| KernelsError::UnknownKernel {
        name: name.to_string(),
    })
}

impl Target {
    /// What a press or a drag holds, as the page names it (`e`, `start`,
    /// `outlier`, `kernel-<name>`): the control it stands for.
    pub fn control_name(self) -> String {
        match self {
            Target::E => "e".into(),
            Target::Start => "start".into(),
            Target::Outlier => "outlier".into(),
            Target::Kernel(k) => format!("kernel-{}", k.name()),
        }
    }
}

/// w15.4: ρ, ρ′ and w of the robust kernels, and the price of redescending.
#[derive(Clone, Debug, Default)]
pub struct KernelsFigure {
    view: KernelsView,
    /// What the pointer pressed and is dragging.
    grabbed: Option<Hit>,
    /// The last render's size, for hit tests.
    drawn: CanvasSize,
    /// The cached layer that a marker drag draws over.
    frames: KernelsFrames,
}

impl KernelsFigure {
    /// The chapter's defaults (see [`KernelsView::new`]).
    pub fn new() -> KernelsFigure {
        KernelsFigure::default()
    }

    /// What is drawn.
    pub fn view(&self) -> &KernelsView {
        &self.view
    }

    /// The location problem changed: GNC's frames were of the old one.
    fn problem_changed(&mut self) {
        self.view.set_gnc(None);
    }

    /// `kernel-<name>`: show or hide a kernel.
    pub fn set_kernel(&mut self, name: &str, on: bool) -> Result<(), KernelsError> {
        let k = kernel_named(name)?;
        self.view.set_shown(k, on);
        Ok(())
    }

    pub fn is_shown(&self, name: &str) -> Result<bool, KernelsError> {
        Ok(self.view.is_shown(kernel_named(name)?))
    }

    /// Huber's k = the others' c (DCS: Φ = param²), in σ; the value kept.
    pub fn set_param(&mut self, value: f64) -> Result<f64, KernelsError> {
        let v = in_range("param", value, PARAM_RANGE.0, PARAM_RANGE.1, "σ")?;
        self.problem_changed();
        Ok(self.view.set_param(v))
    }

    /// The e-marker, 0–40σ.
    pub fn set_e(&mut self, value: f64) -> Result<f64, KernelsError> {
        let v = in_range("e", value, 0.0, E_MAX, "σ")?;
        Ok(self.view.set_e(v))
    }

    pub fn set_outlier(&mut self, value: f64) -> Result<f64, KernelsError> {
        let v = in_range("outlier", value, OUTLIER_RANGE.0, OUTLIER_RANGE.1, "σ")?;
        self.problem_changed();
        Ok(self.view.set_outlier(v))
    }

    /// IRLS's and GNC's initial guess.
    pub fn set_start(&mut self, value: f64) -> Result<f64, KernelsError> {
        let v = in_range("start", value, X_RANGE.0, X_RANGE.1, "σ")?;
        self.problem_changed();
        Ok(self.view.set_start(v))
    }

    /// `linear` or `log`.
    pub fn set_axis(&mut self, name: &str) -> Result<(), KernelsError> {
        let axis = Axis::from_name(name).ok_or_else(|| KernelsError::UnknownAxis {
            name: name.to_string(),
        })?;
        self.view.set_axis(axis);
        Ok(())
    }

    /// ρ, ρ′ and w of kernel `name` at the marker.
    pub fn readout(&self, name: &str) -> Result<Readout, KernelsError> {
        Ok(self.view.readout(kernel_named(name)?))
    }

    /// The local minima of the location problem's total cost under kernel
    /// `name`, ascending, over the estimate axis.
    pub fn minima(&self, name: &str) -> Result<Vec<f64>, KernelsError> {
        Ok(self.view.minima(kernel_named(name)?))
    }

    /// Moves `e`, `start` or `outlier` by `steps` keyboard steps
    /// ([`KernelsView::nudge`]), clamped to its range; the new value.
    pub fn nudge(&mut self, target: &str, steps: f64) -> Result<f64, KernelsError> {
        let steps = in_range("steps", steps, -1000.0, 1000.0, "")?;
        let target = match target {
            "e" => Target::E,
            "start" => Target::Start,
            "outlier" => Target::Outlier,
            other => {
                return Err(KernelsError::UnknownNudge {
                    name: other.to_string(),
                })
            }
        };
        if target != Target::E {
            self.problem_changed();
        }
        Ok(self.view.nudge(target, steps))
    }

    /// Applies a grabbed target's value.
    fn apply(&mut self, target: Target, value: f64) {
        if matches!(target, Target::Start | Target::Outlier) {
            self.problem_changed();
        }
        self.view.set(target, value);
    }

    /// A press at CSS pixel (x, y) of the last render: grabs and moves the
    /// e-marker, the start or the outlier, or toggles a legend entry.
    /// Returns what it took, as the page names it.
    pub fn press(&mut self, x: f64, y: f64) -> Option<String> {
        let CanvasSize { width, height, dpr } = self.drawn;
        let hit = hit_test(&self.view, width, height, dpr, x as f32, y as f32)?;
        self.apply(hit.target, hit.value);
        self.grabbed = match hit.target {
            Target::Kernel(_) => None,
            _ => Some(hit),
        };
        Some(hit.target.control_name())
    }

    /// While pressed: moves what the press took to pointer x. False when
    /// nothing is held.
    pub fn drag(&mut self, x: f64) -> bool {
        let Some(hit) = self.grabbed else {
            return false;
        };
        let CanvasSize { width, height, dpr } = self.drawn;
        match drag_value(&self.view, width, height, dpr, &hit, x as f32) {
            Some(v) => {
                self.apply(hit.target, v);
                true
            }
            None => false,
        }
    }

    pub fn release(&mut self) {
        self.grabbed = None;
    }

    /// What a press at (x, y) would take, without taking it (for the cursor).
    pub fn hover(&self, x: f64, y: f64) -> Option<String> {
        let CanvasSize { width, height, dpr } = self.drawn;
        hit_test(&self.view, width, height, dpr, x as f32, y as f32)
            .map(|hit| hit.target.control_name())
    }

    /// One GNC frame forward (starting it if off); false once the last
    /// frame is showing.
    pub fn gnc_step(&mut self) -> bool {
        self.view.gnc_step()
    }

    /// Straight to GNC's last frame (reduced motion).
    pub fn gnc_finish(&mut self) {
        self.view.set_gnc(Some(usize::MAX));
    }

    /// Back to plain IRLS.
    pub fn gnc_off(&mut self) {
        self.view.set_gnc(None);
    }

    /// The location problem in words, for the page's status line:
    /// "Geman–McClure: 2 minima of C(x), at 0.0667σ and 12σ · IRLS from 9σ ends at 12σ".
    pub fn describe(&self) -> String {
        let s = &self.view;
        let focus = s.focus();
        let minima = s.minima(focus);
        let at: Vec<String> = minima
            .iter()
            .map(|m| format!("{}σ", format::value(*m)))
            .collect();
        let count = match minima.len() {
            1 => "1 minimum".to_string(),
            n => format!("{n} minima"),
        };
        let what = match s.gnc() {
            Some(f) => format!(
                "GNC frame {} of {} ends at {}σ",
                f + 1,
                s.gnc_stage_count(),
                format::value(s.estimate())
            ),
            None => format!(
                "IRLS from {}σ ends at {}σ",
                format::value(s.start()),
                format::value(s.estimate())
            ),
        };
        format!(
            "{}: {count} of C(x), at {} · {what}",
            focus.label(),
            at.join(" and ")
        )
    }

    /// The palette the figure is drawn in (a reader's colour scheme).
    pub fn set_theme(&mut self, theme: Theme) {
        self.view.set_theme(theme);
    }

    /// The figure, `width × height` device pixels at `dpr`, remembered for
    /// the hit tests that follow.
    pub fn render(&mut self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, KernelsError> {
        let size = CanvasSize::new(width, height, dpr)?;
        let pixmap = self.frames.render(&self.view, width, height, size.dpr);
        self.drawn = size;
        Ok(pixmap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exercise_3_at_30_sigma() {
        let k = KernelsFigure::new();
        let w = |name| k.readout(name).unwrap().weight;
        assert_eq!(w("l2"), 1.0);
        assert_eq!(w("huber"), 1.0 / 30.0);
        assert_eq!(w("cauchy"), 1.0 / 901.0);
        assert_eq!(w("gm"), 1.0 / (901.0 * 901.0));
    }

    #[test]
    fn bad_input_is_refused_and_leaves_the_figure() {
        let mut k = KernelsFigure::new();
        let before = k.view().clone();
        let e = k.set_param(50.0).unwrap_err();
        assert_eq!(e.to_string(), "param must be between 0.1 and 10 σ, got 50");
        assert!(k.set_param(f64::NAN).is_err());
        assert_eq!(
            k.set_e(-1.0).unwrap_err().to_string(),
            "e must be between 0 and 40 σ, got -1"
        );
        assert!(k.set_outlier(1.0).is_err());
        assert!(k.set_start(100.0).is_err());
        assert_eq!(
            k.set_kernel("tukey", true).unwrap_err().to_string(),
            "kernel must be one of l2, huber, cauchy, gm, dcs, tls, got 'tukey'"
        );
        assert_eq!(
            k.set_axis("semilog").unwrap_err().to_string(),
            "axis must be 'linear' or 'log', got 'semilog'"
        );
        assert_eq!(
            k.nudge("param", 1.0).unwrap_err().to_string(),
            "nudge target must be 'e', 'start' or 'outlier', got 'param'"
        );
        assert!(k.render(0, 10, 1.0).is_err());
        assert!(k.render(10, 10, f64::NAN).is_err());
        assert_eq!(k.view(), &before);
    }

    #[test]
    fn two_minima_under_gm_and_gnc_finds_the_inliers() {
        let mut k = KernelsFigure::new();
        assert_eq!(k.minima("gm").unwrap().len(), 2);
        for convex in ["l2", "huber"] {
            assert_eq!(k.minima(convex).unwrap().len(), 1, "{convex}");
        }
        // Cauchy is not convex either: a shallow second minimum near 11.4σ.
        assert_eq!(k.minima("cauchy").unwrap().len(), 2);
        assert!((k.view().estimate() - 12.0).abs() < 0.1);
        let mut stages = 0;
        while k.gnc_step() {
            stages += 1;
        }
        assert!(stages > 2);
        assert!(k.view().estimate().abs() < 0.5, "{}", k.view().estimate());
        // Moving the start turns GNC off: back to IRLS from there.
        k.set_start(1.0).unwrap();
        assert_eq!(k.view().gnc(), None);
        assert!(k.describe().contains("IRLS from 1σ"), "{}", k.describe());
        // So does a nudge of the outlier, but not one of the marker.
        k.gnc_finish();
        k.nudge("e", 1.0).unwrap();
        assert!(k.view().gnc().is_some());
        k.nudge("outlier", 1.0).unwrap();
        assert_eq!(k.view().gnc(), None);
    }

    #[test]
    fn press_drag_and_nudge_move_the_marker() {
        let mut k = KernelsFigure::new();
        let pixmap = k.render(880, 440, 1.0).unwrap();
        assert_eq!((pixmap.width(), pixmap.height()), (880, 440));
        // The weight panel's plot sits top right; press in it.
        assert_eq!(k.press(700.0, 100.0).as_deref(), Some("e"));
        let e0 = k.view().e();
        assert!(k.drag(800.0));
        assert!(k.view().e() > e0);
        k.release();
        assert!(!k.drag(600.0));
        let e1 = k.view().e();
        assert_eq!(k.nudge("e", -2.0).unwrap(), e1 - 1.0);
        k.set_axis("log").unwrap();
        k.set_e(2.0).unwrap();
        assert!((k.nudge("e", 20.0).unwrap() - 20.0).abs() < 1e-9);
        assert_eq!(k.nudge("e", 1000.0).unwrap(), E_MAX);
        assert!(k.press(-50.0, -50.0).is_none());
    }
}
