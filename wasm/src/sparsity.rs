//! w15.2, the Sparsity Scope, as JavaScript sees it.
//!
//! ```text
//! const s = new Sparsity("hub");             // minimum degree, game finished
//! s.set_ordering("landmarks-first");         // s.nnz_l === 351, s.fill_edges === 20
//! s.reset(); while (s.step_forward()) { … }  // the elimination game, one variable a step
//! s.select(8); s.move_first();               // a custom order: m₀ eliminated first
//! s.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()), w, h);
//! ```
//!
//! The figure (validation, the game, hovers, keyboard focus, readouts) is
//! [`SparsityFigure`] in springs-widgets; each method here forwards.

use springs_widgets::sparsity::{Preset, Readouts, SparsityFigure};
use wasm_bindgen::prelude::*;

use crate::error::{js, text, Text};
use crate::frame::{canvas_api, Frame};

/// w15.2: a factor graph, the block pattern of Ω and the pattern of L
/// under a chosen ordering, and the elimination game between them.
#[wasm_bindgen]
pub struct Sparsity {
    figure: SparsityFigure,
    frame: Frame,
}

canvas_api!(Sparsity);

impl Sparsity {
    fn readouts(&self) -> Readouts {
        self.figure.view().readouts()
    }
}

#[wasm_bindgen]
impl Sparsity {
    /// `new Sparsity("hub")`: the preset under minimum degree, game finished.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: Text) -> Result<Sparsity, JsError> {
        crate::panic_hook::install();
        let figure = SparsityFigure::new(&text("preset", &preset)?).map_err(js)?;
        Ok(Sparsity {
            figure,
            frame: Frame::default(),
        })
    }

    pub fn set_preset(&mut self, name: Text) -> Result<(), JsError> {
        let name = text("preset", &name)?;
        self.figure.set_preset(&name).map_err(js)
    }

    pub fn set_ordering(&mut self, name: Text) -> Result<(), JsError> {
        let name = text("ordering", &name)?;
        self.figure.set_ordering(&name).map_err(js)
    }

    /// Selects variable `id` (0-based) for "move first / last".
    pub fn select(&mut self, id: f64) -> Result<(), JsError> {
        self.figure.select(id).map_err(js)
    }

    pub fn move_first(&mut self) -> Result<(), JsError> {
        self.figure.move_first().map_err(js)
    }

    pub fn move_last(&mut self) -> Result<(), JsError> {
        self.figure.move_last().map_err(js)
    }

    /// Eliminates one more variable; false (and no change) at the end.
    pub fn step_forward(&mut self) -> bool {
        self.figure.step_forward()
    }

    /// Un-eliminates the last variable; false at the start.
    pub fn step_back(&mut self) -> bool {
        self.figure.step_back()
    }

    /// Back to step 0: Ω, nothing eliminated.
    pub fn reset(&mut self) {
        self.figure.reset()
    }

    pub fn set_step(&mut self, k: f64) -> Result<(), JsError> {
        self.figure.set_step(k).map_err(js)
    }

    /// Names the cell or variable under (x, y), CSS px from the canvas's top left.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    pub fn click(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.click(x, y)
    }

    pub fn focus_variable(&mut self, delta: i32) -> Option<String> {
        self.figure.focus_variable(delta)
    }

    pub fn clear_hover(&mut self) {
        self.figure.clear_hover()
    }

    /// A readout as the figure writes it (`10 440`, `61.5 %`, `740 k`).
    pub fn readout_text(&self, id: Text) -> Option<String> {
        self.figure.readout_text(&text("readout", &id).ok()?)
    }

    pub fn clear_selection(&mut self) {
        self.figure.clear_selection()
    }

    /// What the current step did, or where the game is.
    pub fn status(&self) -> String {
        self.figure.view().status()
    }

    /// The selected variable's id, `undefined` when none is.
    #[wasm_bindgen(getter)]
    pub fn selected(&self) -> Option<u32> {
        self.figure.selected().map(|v| v as u32)
    }

    /// The selected variable's name (`x₇`, `m₃`).
    #[wasm_bindgen(getter)]
    pub fn selected_name(&self) -> Option<String> {
        self.figure.selected_name().map(str::to_string)
    }

    #[wasm_bindgen(getter)]
    pub fn preset(&self) -> String {
        self.figure
            .view()
            .preset()
            .map_or("", Preset::name)
            .to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn title(&self) -> String {
        self.figure.view().model().title.clone()
    }

    /// The ordering's stable name; `custom` after a move.
    #[wasm_bindgen(getter)]
    pub fn ordering(&self) -> String {
        self.figure.view().ordering_name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn step(&self) -> u32 {
        self.figure.view().step() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.figure.view().steps() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.figure.view().step() >= self.figure.view().steps()
    }

    #[wasm_bindgen(getter)]
    pub fn nnz_omega(&self) -> f64 {
        self.readouts().nnz_omega as f64
    }

    /// nnz(L) under the ordering (the finished factor).
    #[wasm_bindgen(getter)]
    pub fn nnz_l(&self) -> f64 {
        self.readouts().nnz_l as f64
    }

    /// nnz(L) over a dense lower triangle, a fraction.
    #[wasm_bindgen(getter)]
    pub fn density(&self) -> f64 {
        self.readouts().density
    }

    #[wasm_bindgen(getter)]
    pub fn fill_edges(&self) -> f64 {
        self.readouts().fill_edges as f64
    }

    #[wasm_bindgen(getter)]
    pub fn flops(&self) -> f64 {
        self.readouts().flops as f64
    }

    /// Nonzeros of the columns of L written by the game so far.
    #[wasm_bindgen(getter)]
    pub fn nnz_l_written(&self) -> f64 {
        self.readouts().nnz_l_written as f64
    }

    /// Fill edges created by the game so far.
    #[wasm_bindgen(getter)]
    pub fn fill_so_far(&self) -> f64 {
        self.readouts().fill_so_far as f64
    }
}
