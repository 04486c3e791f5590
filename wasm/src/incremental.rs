//! Beyond the chapter: incremental smoothing on a Bayes tree, as JavaScript
//! sees it.
//!
//! ```text
//! const f = new Incremental();                 // the Apartment, nothing driven
//! const t0 = performance.now(); f.step();      // one pose in, one iSAM2 update
//! const t1 = performance.now(); f.solve_batch();
//! f.record_times(t1 - t0, performance.now() - t1);
//! f.render(w, h, devicePixelRatio);
//! ```
//!
//! There is no clock in wasm32 (`Instant` panics): the page measures and
//! hands the times in. The figure is [`IncrementalFigure`] in
//! springs-widgets; each method here forwards.

use springs_widgets::incremental::IncrementalFigure;
use wasm_bindgen::prelude::*;

use crate::error::{js, text, Text};
use crate::frame::{canvas_api, Frame};

/// Rusty drives the Apartment one pose per step through iSAM2.
#[wasm_bindgen]
pub struct Incremental {
    figure: IncrementalFigure,
    frame: Frame,
}

canvas_api!(Incremental);

#[wasm_bindgen]
impl Incremental {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<Incremental, JsError> {
        crate::panic_hook::install();
        Ok(Incremental {
            figure: IncrementalFigure::apartment().map_err(js)?,
            frame: Frame::default(),
        })
    }

    /// The next pose and its factors in one update; false at the end.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.figure.step().map_err(js)
    }

    /// Every remaining pose.
    pub fn run_to_end(&mut self) -> Result<(), JsError> {
        self.figure.run_to_end().map_err(js)
    }

    /// A batch re-solve of the graph so far (for the page to time); its J.
    pub fn solve_batch(&mut self) -> Result<f64, JsError> {
        self.figure.solve_batch().map_err(js)
    }

    /// The page's measurement of the last step, ms.
    pub fn record_times(&mut self, ms_step: f64, ms_batch: f64) -> Result<(), JsError> {
        self.figure.record_times(ms_step, ms_batch).map_err(js)
    }

    /// One final relinearization of everything.
    pub fn relinearize_all(&mut self) -> Result<(), JsError> {
        self.figure.relinearize_all().map_err(js)
    }

    pub fn reset(&mut self) {
        self.figure.reset()
    }

    /// Names the clique under (x, y), CSS px from the canvas's top left.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    pub fn clear_hover(&mut self) {
        self.figure.clear_hover()
    }

    /// Moves the keyboard focus along the tree's cliques; names the one reached.
    pub fn focus_clique(&mut self, delta: i32) -> Option<String> {
        self.figure.focus_clique(delta)
    }

    /// A readout as the figure writes it (`12 / 55`, `0.21 ms`).
    pub fn readout_text(&self, id: Text) -> Option<String> {
        self.figure.readout_text(&text("readout", &id).ok()?)
    }

    pub fn status(&self) -> String {
        self.figure.status()
    }

    /// The estimate of every pose so far as `[x₀, y₀, θ₀, x₁, …]`.
    pub fn poses_xyt(&self) -> Vec<f64> {
        self.figure
            .estimate_poses()
            .iter()
            .flat_map(|x| [x.x(), x.y(), x.theta()])
            .collect()
    }

    #[wasm_bindgen(getter)]
    pub fn step_index(&self) -> u32 {
        self.figure.step_index() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.figure.steps() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.figure.is_done()
    }

    #[wasm_bindgen(getter)]
    pub fn poses(&self) -> u32 {
        self.figure.poses() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn reeliminated(&self) -> u32 {
        self.figure.reeliminated() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn ms_step(&self) -> f64 {
        self.figure.ms_step()
    }

    #[wasm_bindgen(getter)]
    pub fn ms_batch(&self) -> f64 {
        self.figure.ms_batch()
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.figure.cost()
    }

    /// Cliques the last step re-eliminated.
    #[wasm_bindgen(getter)]
    pub fn lit(&self) -> u32 {
        self.figure.lit().len() as u32
    }

    /// Cliques in the tree.
    #[wasm_bindgen(getter)]
    pub fn cliques(&self) -> u32 {
        self.figure.drive().smoother().tree().len() as u32
    }
}
