//! w15.1, the loop-closure smoother, as JavaScript sees it.
//!
//! ```text
//! const s = new Smoother("apartment", 42);   // solved, from dead reckoning and the bad start
//! // or Smoother.deferred("apartment", 42): the bad start's row (bad_*) waits
//! // for s.solve_bad_row(), so the first frame is drawn sooner
//! s.set_inject(true); s.set_kernel("gm");    // every change re-solves
//! s.reset(); while (s.step()) { … }          // or replay it one LM trial at a time
//! s.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()), w, h);
//! ```
//!
//! The figure's state (settings, the solve and its replay, readouts, the
//! view) is [`SmootherFigure`] in springs-widgets; this is its skin: each
//! method forwards, and a refusal becomes a `JsError` with the message of
//! [`FigureError`].

use springs_widgets::smoother::{Readouts, SmootherFigure};
use wasm_bindgen::prelude::*;

use crate::error::{js, js_string, FigureError, Text};
use crate::frame::{canvas_api, Frame};

/// w15.1: the Apartment loop, smoothed by Levenberg–Marquardt, with a false
/// loop closure to inject and a robust kernel to defend against it.
#[wasm_bindgen]
pub struct Smoother {
    figure: SmootherFigure,
    /// The last render (the figure keeps its own size for hit tests).
    frame: Frame,
}

canvas_api!(Smoother);

/// The plain-Rust API, tested natively and inside wasm
/// (tests/node_selfcheck.rs).
impl Smoother {
    pub fn try_new(scene: &str, seed: f64) -> Result<Smoother, FigureError> {
        crate::panic_hook::install();
        Ok(Smoother {
            figure: SmootherFigure::try_new(scene, seed)?,
            frame: Frame::default(),
        })
    }

    /// [`try_new`](Self::try_new) with the bad-start row left for
    /// [`try_solve_bad_row`](Self::try_solve_bad_row).
    pub fn try_new_deferred(scene: &str, seed: f64) -> Result<Smoother, FigureError> {
        crate::panic_hook::install();
        Ok(Smoother {
            figure: SmootherFigure::try_new_deferred(scene, seed)?,
            frame: Frame::default(),
        })
    }

    pub fn try_solve_bad_row(&mut self) -> Result<(), FigureError> {
        Ok(self.figure.try_solve_bad_row()?)
    }

    /// The book's scene and seed.
    pub fn apartment() -> Result<Smoother, FigureError> {
        crate::panic_hook::install();
        Ok(Smoother {
            figure: SmootherFigure::apartment()?,
            frame: Frame::default(),
        })
    }

    /// The figure state behind the skin.
    pub fn figure(&self) -> &SmootherFigure {
        &self.figure
    }

    pub fn readouts(&self) -> &Readouts {
        self.figure.readouts()
    }

    /// `None` while a deferred bad-start row waits.
    pub fn bad_row(&self) -> Option<&Readouts> {
        self.figure.bad_row()
    }

    pub fn try_set_inject(&mut self, on: bool) -> Result<(), FigureError> {
        Ok(self.figure.try_set_inject(on)?)
    }

    pub fn try_set_lie(&mut self, metres: f64) -> Result<(), FigureError> {
        Ok(self.figure.try_set_lie(metres)?)
    }

    pub fn try_set_kernel(&mut self, name: &str) -> Result<(), FigureError> {
        Ok(self.figure.try_set_kernel(name)?)
    }

    pub fn try_set_kernel_param(&mut self, value: f64) -> Result<(), FigureError> {
        Ok(self.figure.try_set_kernel_param(value)?)
    }

    pub fn try_set_init(&mut self, name: &str) -> Result<(), FigureError> {
        Ok(self.figure.try_set_init(name)?)
    }

    pub fn try_step(&mut self) -> Result<bool, FigureError> {
        Ok(self.figure.try_step()?)
    }

    pub fn try_run_to_end(&mut self) -> Result<(), FigureError> {
        Ok(self.figure.try_run_to_end()?)
    }

    pub fn try_reset(&mut self) -> Result<(), FigureError> {
        Ok(self.figure.try_reset()?)
    }

    /// Renders into the straight-alpha pixel buffer.
    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        // The figure checks the size and the ratio (the same limits).
        let pixmap = self.figure.render(width, height, dpr)?;
        self.frame.store(pixmap, dpr as f32);
        Ok(())
    }

    pub fn pixels(&self) -> &[u8] {
        self.frame.pixels()
    }

    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    pub fn focus_spring(&mut self, delta: i32) -> Option<String> {
        self.figure.focus_spring(delta)
    }

    pub fn clear_focus(&mut self) {
        self.figure.clear_focus()
    }

    pub fn worst(&self) -> String {
        self.figure.worst()
    }

    pub fn status(&self) -> String {
        self.figure.status()
    }

    pub fn done(&self) -> bool {
        self.figure.done()
    }
}

/// The JavaScript API. Methods taking input return `Result`, so a bad value
/// becomes an exception with the message of [`FigureError`].
#[wasm_bindgen]
impl Smoother {
    /// `new Smoother("apartment", 42)`: the scene, solved from dead
    /// reckoning (the figure) and from the bad start (the second row).
    #[wasm_bindgen(constructor)]
    pub fn new(scene: Text, seed: f64) -> Result<Smoother, JsError> {
        let scene = &js_string("scene", &scene).map_err(js)?;
        Smoother::try_new(scene, seed).map_err(js)
    }

    /// `Smoother.deferred("apartment", 42)`: as `new`, but the bad-start
    /// row is not solved yet (`bad_pending`; its getters are `undefined`)
    /// — nothing drawn depends on it, so a page draws its first frame
    /// first and calls `solve_bad_row()` after. Any setting change solves
    /// it too.
    pub fn deferred(scene: Text, seed: f64) -> Result<Smoother, JsError> {
        let scene = &js_string("scene", &scene).map_err(js)?;
        Smoother::try_new_deferred(scene, seed).map_err(js)
    }

    /// Solves the bad-start row if it is still pending; nothing otherwise.
    pub fn solve_bad_row(&mut self) -> Result<(), JsError> {
        self.try_solve_bad_row().map_err(js)
    }

    /// Whether the bad-start row waits for `solve_bad_row()`.
    #[wasm_bindgen(getter)]
    pub fn bad_pending(&self) -> bool {
        self.figure.bad_row().is_none()
    }

    pub fn set_inject(&mut self, on: bool) -> Result<(), JsError> {
        self.try_set_inject(on).map_err(js)
    }

    /// The false closure's error, 0–5 m.
    pub fn set_lie(&mut self, metres: f64) -> Result<(), JsError> {
        self.try_set_lie(metres).map_err(js)
    }

    /// `l2`, `huber`, `cauchy`, `gm`, `dcs` or `gnc-gm` (graduated
    /// non-convexity towards Geman–McClure), on both loop closures.
    pub fn set_kernel(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("kernel", &name).map_err(js)?;
        self.try_set_kernel(name).map_err(js)
    }

    /// Huber's k or the others' c, in σ; DCS's Φ, in σ².
    pub fn set_kernel_param(&mut self, value: f64) -> Result<(), JsError> {
        self.try_set_kernel_param(value).map_err(js)
    }

    /// `odometry` or `bad`.
    pub fn set_init(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("init", &name).map_err(js)?;
        self.try_set_init(name).map_err(js)
    }

    /// Draw the 95 % covariance ellipses from the marginals.
    pub fn set_ellipses(&mut self, on: bool) {
        self.figure.set_ellipses(on);
    }

    /// One LM trial (for `gnc-gm`, one GNC stage: an LM solve at the next
    /// μ); false once the solve has stopped.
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
        self.figure.settings().inject
    }

    #[wasm_bindgen(getter)]
    pub fn lie(&self) -> f64 {
        self.figure.settings().lie
    }

    #[wasm_bindgen(getter)]
    pub fn kernel(&self) -> String {
        self.figure.settings().kernel.to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn kernel_param(&self) -> f64 {
        self.figure.settings().kernel_param
    }

    #[wasm_bindgen(getter)]
    pub fn init(&self) -> String {
        self.figure.settings().start.name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn ellipses(&self) -> bool {
        self.figure.ellipses()
    }

    #[wasm_bindgen(getter)]
    pub fn rmse(&self) -> f64 {
        self.figure.readouts().rmse
    }

    #[wasm_bindgen(getter)]
    pub fn landmark_rmse(&self) -> f64 {
        self.figure.readouts().landmark_rmse
    }

    #[wasm_bindgen(getter)]
    pub fn drift(&self) -> f64 {
        self.figure.readouts().drift
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.figure.readouts().cost
    }

    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.figure.readouts().iterations as u32
    }

    /// `undefined` when no false closure is injected.
    #[wasm_bindgen(getter)]
    pub fn false_weight(&self) -> Option<f64> {
        self.figure.readouts().false_weight
    }

    #[wasm_bindgen(getter)]
    pub fn false_sigma(&self) -> Option<f64> {
        self.figure.readouts().false_sigma
    }

    /// The bad-start row's readouts: `undefined` while `bad_pending`.
    #[wasm_bindgen(getter)]
    pub fn bad_rmse(&self) -> Option<f64> {
        self.figure.bad_row().map(|r| r.rmse)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_landmark_rmse(&self) -> Option<f64> {
        self.figure.bad_row().map(|r| r.landmark_rmse)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_drift(&self) -> Option<f64> {
        self.figure.bad_row().map(|r| r.drift)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_cost(&self) -> Option<f64> {
        self.figure.bad_row().map(|r| r.cost)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_iterations(&self) -> Option<u32> {
        self.figure.bad_row().map(|r| r.iterations as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_weight(&self) -> Option<f64> {
        self.figure.bad_row().and_then(|r| r.false_weight)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_sigma(&self) -> Option<f64> {
        self.figure.bad_row().and_then(|r| r.false_sigma)
    }
}

// The figure's own tests live beside it in springs-widgets; here only the
// forwarding, natively (inside wasm: tests/node_selfcheck.rs).
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn forwards_settings_and_refusals() {
        let mut s = Smoother::apartment().expect("the book's scene builds");
        let clean = s.readouts().rmse;
        s.try_set_inject(true).unwrap();
        assert!(s.readouts().rmse > clean);
        assert_eq!(
            s.try_set_lie(12.0).unwrap_err().message(),
            "lie must be between 0 and 5 m, got 12"
        );
        assert!(Smoother::try_new("office", 42.0).is_err());
        s.try_render(60, 30, 2.0).unwrap();
        assert_eq!(s.pixels().len(), 60 * 30 * 4);
        assert!(s.focus_spring(1).unwrap().starts_with("false loop closure"));
    }

    #[test]
    fn a_deferred_bad_row_is_pending_until_solved() {
        let mut s = Smoother::try_new_deferred("apartment", 42.0).unwrap();
        assert!(s.bad_pending() && s.bad_rmse().is_none() && s.bad_false_weight().is_none());
        assert!(s.rmse().is_finite());
        s.try_solve_bad_row().unwrap();
        let full = Smoother::apartment().unwrap();
        assert!(!s.bad_pending());
        assert_eq!(s.bad_rmse(), Some(full.bad_row().unwrap().rmse));
        assert_eq!(s.bad_iterations(), full.bad_iterations());
        assert!(Smoother::try_new_deferred("office", 42.0).is_err());
    }
}
