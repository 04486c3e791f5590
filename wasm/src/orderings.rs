//! w15.3, the ordering comparer, as JavaScript sees it.
//!
//! ```text
//! const o = new Orderings("apartment");       // the four orderings' counts
//! for (let k = 0; k < o.count; k++) {          // the time is JavaScript's clock
//!   if (!o.prepare(k)) continue;               // false: too big to time live
//!   const n = o.timing_repeats(k);
//!   o.factorize(k, n);                         // warm-up: let the engine tier up
//!   for (let b = 0; b < o.timing_batches(k); b++) {
//!     const t0 = performance.now();
//!     o.factorize(k, n);                       // n numeric factorizations, nothing else
//!     o.record_time(k, performance.now() - t0, n);
//!   }
//! }
//! while (o.advance_agreement()) { … }          // one solve per task; then o.max_diff ≈ 1e-15
//! while (o.advance_series()) { … }             // one size of the sweep per frame
//! o.render(w, h, devicePixelRatio);
//! ```
//!
//! The figure (timing policy, keyboard focus, readouts) is
//! [`OrderingsFigure`] in springs-widgets; each method here forwards.
//! Indices arrive as JavaScript numbers and are checked to be whole
//! (a `u32` parameter would wrap 2³² to 0 silently).

use springs_widgets::orderings::{OrderingRow, OrderingsFigure, MAX_POSES, MIN_POSES};
use wasm_bindgen::prelude::*;

use crate::error::{index, js, text, whole, Text};
use crate::frame::{canvas_api, Frame};

/// w15.3: nnz(L), fill edges, flops and the factorization time of four
/// orderings on one problem, their solutions' agreement, and nnz(L) against
/// size on the synthetic loop.
#[wasm_bindgen]
pub struct Orderings {
    figure: OrderingsFigure,
    frame: Frame,
}

canvas_api!(Orderings);

const K: &str = "ordering index";

impl Orderings {
    /// Row `k` for an index from JavaScript: `None` unless a whole number
    /// in range.
    fn row(&self, k: f64) -> Option<&OrderingRow> {
        self.figure.row(whole(K, k).ok()? as usize)
    }
}

#[wasm_bindgen]
impl Orderings {
    /// `new Orderings("hub")`: the four orderings' counts on a preset.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: Text) -> Result<Orderings, JsError> {
        crate::panic_hook::install();
        let figure = OrderingsFigure::new(&text("preset", &preset)?).map_err(js)?;
        Ok(Orderings {
            figure,
            frame: Frame::default(),
        })
    }

    /// `loop`, `hub`, `apartment`, `chain`, `synthetic` (at the size
    /// control's value) or `synthetic:<poses>`.
    pub fn set_preset(&mut self, name: Text) -> Result<(), JsError> {
        let name = text("preset", &name)?;
        self.figure.set_problem(&name).map_err(js)
    }

    /// The size control: the synthetic loop with this many poses.
    pub fn set_size(&mut self, poses: f64) -> Result<(), JsError> {
        self.figure.set_size(poses).map_err(js)
    }

    /// Prepares ordering `k` for timing; false when too costly to time live.
    pub fn prepare(&mut self, k: f64) -> Result<bool, JsError> {
        self.figure.prepare(index(K, k)? as usize).map_err(js)
    }

    pub fn timing_repeats(&self, k: f64) -> Result<u32, JsError> {
        self.figure
            .timing_repeats(index(K, k)? as usize)
            .map_err(js)
    }

    pub fn timing_batches(&self, k: f64) -> Result<u32, JsError> {
        self.figure
            .timing_batches(index(K, k)? as usize)
            .map_err(js)
    }

    /// Exactly `repeats` numeric factorizations of prepared ordering `k`.
    pub fn factorize(&mut self, k: f64, repeats: f64) -> Result<(), JsError> {
        let (k, repeats) = (index(K, k)?, index("repeats", repeats)?);
        self.figure.factorize(k as usize, repeats).map_err(js)
    }

    /// The page's measurement of `repeats` factorizations of ordering `k`.
    pub fn record_time(&mut self, k: f64, elapsed_ms: f64, repeats: f64) -> Result<(), JsError> {
        let (k, repeats) = (index(K, k)?, index("repeats", repeats)?);
        self.figure
            .record_time(k as usize, elapsed_ms, repeats)
            .map_err(js)
    }

    /// Frees ordering `k`'s prepared factorization (its L).
    pub fn release(&mut self, k: f64) {
        if let Ok(k) = whole(K, k) {
            self.figure.release(k as usize)
        }
    }

    /// Solves in every ordering within budget; the largest difference.
    pub fn compute_agreement(&mut self) -> Result<f64, JsError> {
        self.figure.compute_agreement().map_err(js)
    }

    /// The agreement check one solve per call (the page yields between
    /// calls); false once the comparison is in.
    pub fn advance_agreement(&mut self) -> Result<bool, JsError> {
        self.figure.advance_agreement().map_err(js)
    }

    /// Computes the next size of the sweep; false once complete.
    pub fn advance_series(&mut self) -> Result<bool, JsError> {
        self.figure.advance_series().map_err(js)
    }

    /// Names the ordering row or the plot under (x, y) of the last render.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    /// Keyboard: the next (+1) or previous (−1) ordering's row, then the plot.
    pub fn focus_row(&mut self, delta: i32) -> Option<String> {
        self.figure.focus_row(delta)
    }

    /// Readout `metric` (`nnz-l`, `fill`, `flops`, `ms`, `exponent`, `max-diff`) of
    /// ordering `k`, as the figure writes it.
    pub fn readout_text(&self, metric: Text, k: f64) -> Option<String> {
        let metric = text("metric", &metric).ok()?;
        self.figure
            .readout_text(&metric, whole(K, k).ok()? as usize)
    }

    pub fn clear_focus(&mut self) {
        self.figure.clear_focus()
    }

    /// The best-against-worst sentence and the agreement sentence.
    pub fn status(&self) -> String {
        self.figure.status()
    }

    /// `hub`, …, or `synthetic`.
    #[wasm_bindgen(getter)]
    pub fn preset(&self) -> String {
        self.figure.view().problem().name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn title(&self) -> String {
        self.figure.view().problem().title()
    }

    /// The size control's value, in poses.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> u32 {
        self.figure.view().size() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn min_size(&self) -> u32 {
        MIN_POSES as u32
    }

    #[wasm_bindgen(getter)]
    pub fn max_size(&self) -> u32 {
        MAX_POSES as u32
    }

    #[wasm_bindgen(getter)]
    pub fn generation(&self) -> u32 {
        self.figure.generation()
    }

    /// How many orderings are compared (4).
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.figure.view().rows().len() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn nnz_omega(&self) -> f64 {
        self.figure
            .row(0)
            .map_or(0.0, |r| r.counts.nnz_omega as f64)
    }

    /// Ordering `k`'s stable name (`min-degree`, …).
    pub fn ordering_name(&self, k: f64) -> Option<String> {
        Some(self.row(k)?.ordering.name().to_string())
    }

    pub fn nnz_l(&self, k: f64) -> Option<f64> {
        Some(self.row(k)?.counts.nnz_l as f64)
    }

    pub fn density(&self, k: f64) -> Option<f64> {
        Some(self.row(k)?.counts.density())
    }

    pub fn fill_edges(&self, k: f64) -> Option<f64> {
        Some(self.row(k)?.counts.fill_edges as f64)
    }

    pub fn flops(&self, k: f64) -> Option<f64> {
        Some(self.row(k)?.counts.flops as f64)
    }

    /// The time of one factorization (fastest batch), ms; `undefined` until measured.
    pub fn ms(&self, k: f64) -> Option<f64> {
        self.row(k)?.time_ms
    }

    /// Whether ordering `k` is cheap enough to time live.
    pub fn timeable(&self, k: f64) -> bool {
        self.row(k).is_some_and(OrderingRow::timeable)
    }

    /// The largest difference between the solutions; `undefined` until computed.
    #[wasm_bindgen(getter)]
    pub fn max_diff(&self) -> Option<f64> {
        self.figure.view().max_diff()
    }

    /// How many orderings the agreement check solved.
    #[wasm_bindgen(getter)]
    pub fn solved(&self) -> u32 {
        self.figure
            .view()
            .agreement()
            .map_or(0, |a| a.num_solved() as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn series_complete(&self) -> bool {
        self.figure.view().series().is_complete()
    }

    #[wasm_bindgen(getter)]
    pub fn series_points(&self) -> u32 {
        self.figure.view().series().points().len() as u32
    }

    /// The fitted exponent of nnz(L) ∝ nᵖ for ordering `k`, once two sizes are in.
    pub fn exponent(&self, k: f64) -> Option<f64> {
        let k = whole(K, k).ok()?;
        self.figure.view().series().exponent(k as usize)
    }
}
