//! w15.4, the kernel influence plot, as JavaScript sees it.
//!
//! ```text
//! const k = new Kernels();                      // the chapter's defaults: e = 30σ, k = c = 1
//! k.weight("gm");                               // 1/901², exercise 3
//! k.set_param(2); k.set_e(12); k.set_kernel("tls", true);
//! k.estimate;                                   // IRLS from the start, under Geman–McClure
//! while (k.gnc_step()) { k.render(w, h, dpr); … }   // GNC, one frame per tick
//! k.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, k.pixels_ptr(), k.pixels_len()), w, h);
//! ```
//!
//! A thin skin over [`springs_widgets::kernels::KernelsState`]: the state
//! clamps whatever it is given, but a reader's typo should be named, not
//! silently clamped, so every setter here checks its range first and refuses
//! with a message ("param must be between 0.1 and 10 σ, got 50"); a refused
//! value leaves the figure as it was. Pointer presses and drags go through
//! the widgets' hit test under the last render's size, and the keyboard's
//! nudges move by the figure's own steps, so JavaScript does no arithmetic
//! on the figure. Changing the parameter, the outlier or the start turns
//! GNC's frames off: the plot goes back to plain IRLS from the (new) start.

use springs_widgets::kernels::{
    drag_value, format_value, hit_test, render_kernels, Axis, Hit, KernelsState, PlotKernel,
    Target, E_MAX, OUTLIER_RANGE, PARAM_RANGE, X_RANGE,
};
use wasm_bindgen::prelude::*;

use crate::error::{in_range, js, js_string, FigureError, Text};
use crate::frame::{canvas_api, Frame, FrameSize};

/// Every kernel name the figure knows, in its order.
fn names() -> String {
    PlotKernel::ALL
        .iter()
        .map(|k| k.name())
        .collect::<Vec<_>>()
        .join(", ")
}

fn kernel_named(name: &str) -> Result<PlotKernel, FigureError> {
    PlotKernel::from_name(name)
        .map_err(|_| FigureError::new(format!("kernel must be one of {}, got '{name}'", names())))
}

/// What a press or a drag holds, as the page names it (`e`, `start`,
/// `outlier`, `kernel-<name>`): the control it stands for.
fn target_name(target: Target) -> String {
    match target {
        Target::E => "e".into(),
        Target::Start => "start".into(),
        Target::Outlier => "outlier".into(),
        Target::Kernel(k) => format!("kernel-{}", k.name()),
    }
}

/// w15.4: ρ, ρ′ and w of the robust kernels, and the price of redescending.
#[wasm_bindgen]
pub struct Kernels {
    state: KernelsState,
    /// The last render and its size, for hit tests.
    frame: Frame,
    /// What the pointer pressed and is dragging.
    grabbed: Option<Hit>,
}

canvas_api!(Kernels);

impl Default for Kernels {
    fn default() -> Self {
        Self::create()
    }
}

/// The plain-Rust API, tested natively.
impl Kernels {
    /// The chapter's defaults (see [`KernelsState::new`]).
    pub fn create() -> Kernels {
        crate::panic_hook::install();
        Kernels {
            state: KernelsState::new(),
            frame: Frame::default(),
            grabbed: None,
        }
    }

    pub fn state(&self) -> &KernelsState {
        &self.state
    }

    pub fn try_set_kernel(&mut self, name: &str, on: bool) -> Result<(), FigureError> {
        let k = kernel_named(name)?;
        Ok(self.state.set_shown(k.name(), on)?)
    }

    pub fn try_is_shown(&self, name: &str) -> Result<bool, FigureError> {
        Ok(self.state.is_shown(kernel_named(name)?))
    }

    pub fn try_set_param(&mut self, value: f64) -> Result<f64, FigureError> {
        let v = in_range("param", value, PARAM_RANGE.0, PARAM_RANGE.1, "σ")?;
        self.state.set_gnc(None);
        Ok(self.state.set_param(v))
    }

    pub fn try_set_e(&mut self, value: f64) -> Result<f64, FigureError> {
        let v = in_range("e", value, 0.0, E_MAX, "σ")?;
        Ok(self.state.set_e(v))
    }

    pub fn try_set_outlier(&mut self, value: f64) -> Result<f64, FigureError> {
        let v = in_range("outlier", value, OUTLIER_RANGE.0, OUTLIER_RANGE.1, "σ")?;
        self.state.set_gnc(None);
        Ok(self.state.set_outlier(v))
    }

    pub fn try_set_start(&mut self, value: f64) -> Result<f64, FigureError> {
        let v = in_range("start", value, X_RANGE.0, X_RANGE.1, "σ")?;
        self.state.set_gnc(None);
        Ok(self.state.set_start(v))
    }

    pub fn try_set_axis(&mut self, name: &str) -> Result<(), FigureError> {
        let axis = Axis::from_name(name).ok_or_else(|| {
            FigureError::new(format!("axis must be 'linear' or 'log', got '{name}'"))
        })?;
        self.state.set_axis(axis);
        Ok(())
    }

    /// `(ρ, ρ′, w)` of kernel `name` at the marker.
    pub fn try_readout(&self, name: &str) -> Result<(f64, f64, f64), FigureError> {
        let r = self.state.readout(kernel_named(name)?);
        Ok((r.rho, r.influence, r.weight))
    }

    /// The local minima of the location problem's total cost under kernel
    /// `name`, ascending, over the estimate axis.
    pub fn try_minima(&self, name: &str) -> Result<Vec<f64>, FigureError> {
        Ok(self.state.minima(kernel_named(name)?))
    }

    /// Moves a slider-like target (`e`, `start`, `outlier`) by `steps`
    /// keyboard steps ([`KernelsState::nudge`]), clamped to its range;
    /// returns the new value.
    pub fn try_nudge(&mut self, target: &str, steps: f64) -> Result<f64, FigureError> {
        let steps = in_range("steps", steps, -1000.0, 1000.0, "")?;
        let target = match target {
            "e" => Target::E,
            "start" => Target::Start,
            "outlier" => Target::Outlier,
            other => {
                return Err(FigureError::new(format!(
                    "nudge target must be 'e', 'start' or 'outlier', got '{other}'"
                )))
            }
        };
        if target != Target::E {
            self.state.set_gnc(None);
        }
        Ok(self.state.nudge(target, steps))
    }

    /// Applies a grabbed target's value; GNC off if the problem changed.
    fn apply(&mut self, target: Target, value: f64) {
        if matches!(target, Target::Start | Target::Outlier) {
            self.state.set_gnc(None);
        }
        self.state.set(target, value);
    }

    /// A press at CSS pixel (x, y) of the last render: grabs and moves the
    /// e-marker, the start or the outlier, or toggles a legend entry.
    /// Returns what it took, as the page names it.
    pub fn press(&mut self, x: f64, y: f64) -> Option<String> {
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        let hit = hit_test(&self.state, w, h, dpr, x as f32, y as f32)?;
        self.apply(hit.target, hit.value);
        self.grabbed = match hit.target {
            Target::Kernel(_) => None,
            _ => Some(hit),
        };
        Some(target_name(hit.target))
    }

    /// While pressed: moves what the press took to pointer x. False when
    /// nothing is held.
    pub fn drag(&mut self, x: f64) -> bool {
        let Some(hit) = self.grabbed else {
            return false;
        };
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        match drag_value(&self.state, w, h, dpr, &hit, x as f32) {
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
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        hit_test(&self.state, w, h, dpr, x as f32, y as f32).map(|hit| target_name(hit.target))
    }

    /// The location problem in words, for the page's status line:
    /// "Geman–McClure: 2 minima of C(x), at 0.0667σ and 12σ · IRLS from 9σ ends at 12σ".
    pub fn describe(&self) -> String {
        let s = &self.state;
        let focus = s.focus();
        let minima = s.minima(focus);
        let at: Vec<String> = minima
            .iter()
            .map(|m| format!("{}σ", format_value(*m)))
            .collect();
        let count = match minima.len() {
            1 => "1 minimum".to_string(),
            n => format!("{n} minima"),
        };
        let what = match s.gnc() {
            Some(f) => format!(
                "GNC frame {} of {} ends at {}σ",
                f + 1,
                s.gnc_frame_count(),
                format_value(s.estimate())
            ),
            None => format!(
                "IRLS from {}σ ends at {}σ",
                format_value(s.start()),
                format_value(s.estimate())
            ),
        };
        format!(
            "{}: {count} of C(x), at {} · {what}",
            focus.label(),
            at.join(" and ")
        )
    }

    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        let size = FrameSize::new(width, height, dpr)?;
        let pixmap = render_kernels(&self.state, width, height, size.dpr);
        self.frame.store(pixmap, size.dpr);
        Ok(())
    }

    pub fn pixels(&self) -> &[u8] {
        self.frame.pixels()
    }
}

/// The JavaScript API. Methods taking input return `Result`, so a bad value
/// becomes an exception with the message of [`FigureError`].
#[wasm_bindgen]
impl Kernels {
    /// `new Kernels()`: L2, Huber, Cauchy, Geman–McClure; k = c = 1; e = 30σ.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Kernels {
        Kernels::create()
    }

    /// `kernel-<name>`: show (true) or hide one of l2, huber, cauchy, gm, dcs, tls.
    pub fn set_kernel(&mut self, name: Text, on: bool) -> Result<(), JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_set_kernel(name, on).map_err(js)
    }

    pub fn is_shown(&self, name: Text) -> Result<bool, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_is_shown(name).map_err(js)
    }

    /// `param`: Huber's k = the others' c (DCS: Φ = param²), 0.1–10σ.
    pub fn set_param(&mut self, value: f64) -> Result<f64, JsError> {
        self.try_set_param(value).map_err(js)
    }

    /// `e`: the marker, 0–40σ.
    pub fn set_e(&mut self, value: f64) -> Result<f64, JsError> {
        self.try_set_e(value).map_err(js)
    }

    /// `outlier`: where the outlier sits, 2–38σ.
    pub fn set_outlier(&mut self, value: f64) -> Result<f64, JsError> {
        self.try_set_outlier(value).map_err(js)
    }

    /// `start`: IRLS's and GNC's initial guess, −6–42σ.
    pub fn set_start(&mut self, value: f64) -> Result<f64, JsError> {
        self.try_set_start(value).map_err(js)
    }

    /// `linear` or `log`.
    pub fn set_axis(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("axis", &name).map_err(js)?;
        self.try_set_axis(name).map_err(js)
    }

    /// Keyboard: `e`, `start` or `outlier` moved by `steps` steps.
    pub fn nudge(&mut self, target: Text, steps: f64) -> Result<f64, JsError> {
        let target = &js_string("target", &target).map_err(js)?;
        self.try_nudge(target, steps).map_err(js)
    }

    /// ρ(e) of kernel `name` at the marker.
    pub fn rho(&self, name: Text) -> Result<f64, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_readout(name).map(|r| r.0).map_err(js)
    }

    /// ρ′(e) at the marker.
    pub fn influence(&self, name: Text) -> Result<f64, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_readout(name).map(|r| r.1).map_err(js)
    }

    /// w(e) = ρ′(e)/e at the marker.
    pub fn weight(&self, name: Text) -> Result<f64, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_readout(name).map(|r| r.2).map_err(js)
    }

    /// The minima of C(x) under kernel `name`, ascending.
    pub fn minima(&self, name: Text) -> Result<Vec<f64>, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_minima(name).map_err(js)
    }

    /// A number as the figure writes it ("1.23×10⁻⁶").
    pub fn format(value: f64) -> String {
        format_value(value)
    }

    /// One GNC frame forward (starting it if off); false once the last
    /// frame is showing.
    pub fn gnc_step(&mut self) -> bool {
        self.state.gnc_step()
    }

    /// Straight to GNC's last frame (reduced motion).
    pub fn gnc_finish(&mut self) {
        self.state.set_gnc(Some(usize::MAX));
    }

    /// Back to plain IRLS.
    pub fn gnc_off(&mut self) {
        self.state.set_gnc(None);
    }

    /// The GNC frame showing (0-based), `undefined` when GNC is off.
    #[wasm_bindgen(getter)]
    pub fn gnc_frame(&self) -> Option<u32> {
        self.state.gnc().map(|f| f as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn gnc_frames(&self) -> u32 {
        self.state.gnc_frame_count() as u32
    }

    /// GNC's estimate at the frame shown, else IRLS's from the start.
    #[wasm_bindgen(getter)]
    pub fn estimate(&self) -> f64 {
        self.state.estimate()
    }

    #[wasm_bindgen(getter)]
    pub fn param(&self) -> f64 {
        self.state.param()
    }

    #[wasm_bindgen(getter)]
    pub fn e(&self) -> f64 {
        self.state.e()
    }

    #[wasm_bindgen(getter)]
    pub fn outlier(&self) -> f64 {
        self.state.outlier()
    }

    #[wasm_bindgen(getter)]
    pub fn start(&self) -> f64 {
        self.state.start()
    }

    #[wasm_bindgen(getter)]
    pub fn axis(&self) -> String {
        self.state.axis().name().to_string()
    }

    /// Every kernel name, in the figure's order.
    pub fn kernel_names() -> Vec<String> {
        PlotKernel::ALL
            .iter()
            .map(|k| k.name().to_string())
            .collect()
    }

    /// The name the figure prints ("Geman–McClure").
    pub fn kernel_label(name: Text) -> Result<String, JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        kernel_named(name)
            .map(|k| k.label().to_string())
            .map_err(js)
    }

    /// Pointer down at CSS px (x, y): `e`, `start`, `outlier`, `kernel-<name>` or `undefined`.
    #[wasm_bindgen(js_name = press)]
    pub fn js_press(&mut self, x: f64, y: f64) -> Option<String> {
        self.press(x, y)
    }

    #[wasm_bindgen(js_name = drag)]
    pub fn js_drag(&mut self, x: f64) -> bool {
        self.drag(x)
    }

    #[wasm_bindgen(js_name = release)]
    pub fn js_release(&mut self) {
        self.release()
    }

    #[wasm_bindgen(js_name = hover)]
    pub fn js_hover(&self, x: f64, y: f64) -> Option<String> {
        self.hover(x, y)
    }

    #[wasm_bindgen(js_name = describe)]
    pub fn js_describe(&self) -> String {
        self.describe()
    }
}

// Natively; the Node test (tests/node/kernels.test.mjs) runs the same API in wasm.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn exercise_3_at_30_sigma() {
        let k = Kernels::create();
        assert_eq!(k.try_readout("l2").unwrap().2, 1.0);
        assert_eq!(k.try_readout("huber").unwrap().2, 1.0 / 30.0);
        assert_eq!(k.try_readout("cauchy").unwrap().2, 1.0 / 901.0);
        assert_eq!(k.try_readout("gm").unwrap().2, 1.0 / (901.0 * 901.0));
    }

    #[test]
    fn bad_input_is_refused_and_leaves_the_figure() {
        let mut k = Kernels::create();
        let before = k.state().clone();
        let e = k.try_set_param(50.0).unwrap_err();
        assert_eq!(e.message(), "param must be between 0.1 and 10 σ, got 50");
        assert!(k.try_set_param(f64::NAN).is_err());
        assert_eq!(
            k.try_set_e(-1.0).unwrap_err().message(),
            "e must be between 0 and 40 σ, got -1"
        );
        assert!(k.try_set_outlier(1.0).is_err());
        assert!(k.try_set_start(100.0).is_err());
        assert_eq!(
            k.try_set_kernel("tukey", true).unwrap_err().message(),
            "kernel must be one of l2, huber, cauchy, gm, dcs, tls, got 'tukey'"
        );
        assert!(k.try_set_axis("semilog").is_err());
        assert!(k.try_nudge("param", 1.0).is_err());
        assert!(k.try_render(0, 10, 1.0).is_err());
        assert!(k.try_render(10, 10, f64::NAN).is_err());
        assert_eq!(k.state(), &before);
    }

    #[test]
    fn two_minima_under_gm_and_gnc_finds_the_inliers() {
        let mut k = Kernels::create();
        assert_eq!(k.try_minima("gm").unwrap().len(), 2);
        for convex in ["l2", "huber"] {
            assert_eq!(k.try_minima(convex).unwrap().len(), 1, "{convex}");
        }
        // Cauchy is not convex either: a shallow second minimum near 11.4σ.
        assert_eq!(k.try_minima("cauchy").unwrap().len(), 2);
        assert!((k.state().estimate() - 12.0).abs() < 0.1);
        let mut frames = 0;
        while k.gnc_step() {
            frames += 1;
        }
        assert!(frames > 2);
        assert!(k.state().estimate().abs() < 0.5, "{}", k.state().estimate());
        // Moving the start turns GNC off: back to IRLS from there.
        k.try_set_start(1.0).unwrap();
        assert_eq!(k.state().gnc(), None);
        assert!(k.describe().contains("IRLS from 1σ"), "{}", k.describe());
    }

    #[test]
    fn press_drag_and_nudge_move_the_marker() {
        let mut k = Kernels::create();
        k.try_render(880, 440, 1.0).unwrap();
        assert_eq!(k.pixels().len(), 880 * 440 * 4);
        // The weight panel's plot sits top right; press in it.
        assert_eq!(k.press(700.0, 100.0).as_deref(), Some("e"));
        let e0 = k.state().e();
        assert!(k.drag(800.0));
        assert!(k.state().e() > e0);
        k.release();
        assert!(!k.drag(600.0));
        let e1 = k.state().e();
        assert_eq!(k.try_nudge("e", -2.0).unwrap(), e1 - 1.0);
        k.try_set_axis("log").unwrap();
        k.try_set_e(2.0).unwrap();
        assert!((k.try_nudge("e", 20.0).unwrap() - 20.0).abs() < 1e-9);
        assert_eq!(k.try_nudge("e", 1000.0).unwrap(), E_MAX);
        assert!(k.press(-50.0, -50.0).is_none());
    }
}
