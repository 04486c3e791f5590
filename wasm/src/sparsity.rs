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
//! A thin skin over [`SparsityState`]: every setter validates (names,
//! variable ids) and leaves the figure as it was when it refuses; the game
//! is a step counter; hovers and keyboard focus name a cell or a variable
//! with the state's own sentences.

use springs_widgets::sparsity::format::{count, flops, percent};
use springs_widgets::sparsity::{hit_test_sparsity, render_sparsity, Hover, Preset, SparsityState};
use wasm_bindgen::prelude::*;

use crate::error::{in_range, js, js_string, FigureError, Text};
use crate::frame::{canvas_api, Frame, FrameSize};

/// w15.2: a factor graph, the block pattern of Ω and the pattern of L
/// under a chosen ordering, and the elimination game between them.
#[wasm_bindgen]
pub struct Sparsity {
    state: SparsityState,
    /// The last render and its size, for hit tests.
    frame: Frame,
}

canvas_api!(Sparsity);

fn refused(e: impl std::fmt::Display) -> FigureError {
    FigureError::new(e.to_string())
}

/// The plain-Rust API, tested natively.
impl Sparsity {
    pub fn try_new(preset: &str) -> Result<Sparsity, FigureError> {
        crate::panic_hook::install();
        let preset: Preset = preset.parse().map_err(refused)?;
        Ok(Sparsity {
            state: SparsityState::new(preset).map_err(refused)?,
            frame: Frame::default(),
        })
    }

    pub fn state(&self) -> &SparsityState {
        &self.state
    }

    /// `loop`, `hub`, `apartment` or `chain`; keeps the ordering's name.
    pub fn try_set_preset(&mut self, name: &str) -> Result<(), FigureError> {
        self.state.set_preset(name).map_err(refused)
    }

    /// `min-degree`, `chronological`, `poses-first`, `landmarks-first`,
    /// `amd`, `custom` (the current order, ready for moves) or
    /// `custom:<ids>`.
    pub fn try_set_ordering(&mut self, name: &str) -> Result<(), FigureError> {
        self.state.set_ordering(name).map_err(refused)
    }

    fn variable(&self, id: f64) -> Result<usize, FigureError> {
        let n = self.state.steps();
        if id.is_finite() && id.fract() == 0.0 && id >= 0.0 && id < n as f64 {
            Ok(id as usize)
        } else {
            Err(FigureError::new(format!(
                "variable must be a whole number between 0 and {}, got {id}",
                n.saturating_sub(1)
            )))
        }
    }

    /// Selects variable `id` for a move; the figure rings it.
    pub fn try_select(&mut self, id: f64) -> Result<(), FigureError> {
        self.state.selected = Some(self.variable(id)?);
        Ok(())
    }

    fn selected_variable(&self) -> Result<usize, FigureError> {
        self.state.selected.ok_or_else(|| {
            FigureError::new(
                "no variable is selected: click one, or focus the figure and use the arrow keys",
            )
        })
    }

    /// Moves the selected variable to the front of the order (custom).
    pub fn try_move_first(&mut self) -> Result<(), FigureError> {
        let v = self.selected_variable()?;
        self.state.move_first(v).map_err(refused)
    }

    /// Moves the selected variable to the back of the order (custom).
    pub fn try_move_last(&mut self) -> Result<(), FigureError> {
        let v = self.selected_variable()?;
        self.state.move_last(v).map_err(refused)
    }

    /// Moves the game to step `k` (whole number, `0..=steps`).
    pub fn try_set_step(&mut self, k: f64) -> Result<(), FigureError> {
        let steps = self.state.steps();
        let k = in_range("step", k, 0.0, steps as f64, "")?;
        if k.fract() != 0.0 {
            return Err(FigureError::new(format!(
                "step must be a whole number between 0 and {steps}, got {k}"
            )));
        }
        self.state.set_step(k as usize);
        Ok(())
    }

    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        let size = FrameSize::new(width, height, dpr)?;
        let pixmap = render_sparsity(&self.state, width, height, size.dpr);
        self.frame.store(pixmap, size.dpr);
        Ok(())
    }

    pub fn pixels(&self) -> &[u8] {
        self.frame.pixels()
    }

    /// Highlights what is under the CSS-pixel point (x, y) of the last
    /// render and names it, or clears the highlight.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        self.state.hover = hit_test_sparsity(&self.state, w, h, dpr, x as f32, y as f32);
        self.state.hover.and_then(|h| self.state.describe(&h))
    }

    /// A click: selects the variable under (x, y) — on the graph, or a
    /// matrix axis or diagonal block — and names it; `None` (selection
    /// kept) anywhere else.
    pub fn click(&mut self, x: f64, y: f64) -> Option<String> {
        let FrameSize {
            width: w,
            height: h,
            dpr,
        } = self.frame.size();
        let id = match hit_test_sparsity(&self.state, w, h, dpr, x as f32, y as f32)? {
            Hover::Variable { id } => id,
            Hover::Cell { row, col, .. } if row == col => row,
            Hover::Cell { .. } => return None,
        };
        self.state.selected = Some(id);
        self.state.hover = Some(Hover::Variable { id });
        self.state.describe(&Hover::Variable { id })
    }

    /// Keyboard: selects the variable `delta` places on in elimination
    /// order (the first, or with a negative delta the last, when none is
    /// selected), and names it.
    pub fn focus_variable(&mut self, delta: i32) -> Option<String> {
        let order = self.state.order();
        let n = order.len() as i64;
        if n == 0 {
            return None;
        }
        let next = match self.state.selected.and_then(|v| self.state.position(v)) {
            Some(at) => (at as i64 + delta as i64).rem_euclid(n),
            None if delta < 0 => n - 1,
            None => 0,
        };
        let id = order[next as usize];
        self.state.selected = Some(id);
        self.state.hover = Some(Hover::Variable { id });
        self.state.describe(&Hover::Variable { id })
    }

    /// Clears the hover highlight (pointer left); the selection stays.
    pub fn clear_hover(&mut self) {
        self.state.hover = None;
    }

    /// Readout `id` (the DOM's test id: `nnz-omega`, `nnz-l`, `density`,
    /// `fill`, `flops`, `eliminated`, `written`, `fill-so-far`) written as
    /// the figure writes numbers; `None` for an unknown id.
    pub fn readout_text(&self, id: &str) -> Option<String> {
        let r = self.state.readouts();
        Some(match id {
            "nnz-omega" => count(r.nnz_omega as u64),
            "nnz-l" => count(r.nnz_l as u64),
            "density" => percent(r.density),
            "fill" => count(r.fill_edges as u64),
            "flops" => flops(r.flops),
            "eliminated" => format!("{} / {}", r.step, r.steps),
            "written" => count(r.nnz_l_written as u64),
            "fill-so-far" => count(r.fill_so_far as u64),
            _ => return None,
        })
    }

    /// Clears the selection and the highlight (Escape).
    pub fn clear_selection(&mut self) {
        self.state.selected = None;
        self.state.hover = None;
    }
}

/// The JavaScript API. Methods taking input return `Result`, so a bad value
/// becomes an exception with the message of [`FigureError`].
#[wasm_bindgen]
impl Sparsity {
    /// `new Sparsity("hub")`: the preset under minimum degree, game finished.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: Text) -> Result<Sparsity, JsError> {
        let preset = &js_string("preset", &preset).map_err(js)?;
        Sparsity::try_new(preset).map_err(js)
    }

    pub fn set_preset(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("preset", &name).map_err(js)?;
        self.try_set_preset(name).map_err(js)
    }

    pub fn set_ordering(&mut self, name: Text) -> Result<(), JsError> {
        let name = &js_string("ordering", &name).map_err(js)?;
        self.try_set_ordering(name).map_err(js)
    }

    /// Selects variable `id` (0-based) for "move first / last".
    pub fn select(&mut self, id: f64) -> Result<(), JsError> {
        self.try_select(id).map_err(js)
    }

    pub fn move_first(&mut self) -> Result<(), JsError> {
        self.try_move_first().map_err(js)
    }

    pub fn move_last(&mut self) -> Result<(), JsError> {
        self.try_move_last().map_err(js)
    }

    /// Eliminates one more variable; false (and no change) at the end.
    pub fn step_forward(&mut self) -> bool {
        self.state.step_forward()
    }

    /// Un-eliminates the last variable; false at the start.
    pub fn step_back(&mut self) -> bool {
        self.state.step_back()
    }

    /// Back to step 0: Ω, nothing eliminated.
    pub fn reset(&mut self) {
        self.state.reset()
    }

    pub fn set_step(&mut self, k: f64) -> Result<(), JsError> {
        self.try_set_step(k).map_err(js)
    }

    /// Names the cell or variable under (x, y), CSS px from the canvas's top left.
    #[wasm_bindgen(js_name = hover)]
    pub fn js_hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.hover(x, y)
    }

    #[wasm_bindgen(js_name = click)]
    pub fn js_click(&mut self, x: f64, y: f64) -> Option<String> {
        self.click(x, y)
    }

    #[wasm_bindgen(js_name = focus_variable)]
    pub fn js_focus_variable(&mut self, delta: i32) -> Option<String> {
        self.focus_variable(delta)
    }

    #[wasm_bindgen(js_name = clear_hover)]
    pub fn js_clear_hover(&mut self) {
        self.clear_hover()
    }

    /// A readout as the figure writes it (`10 440`, `61.5 %`, `740 k`).
    #[wasm_bindgen(js_name = readout_text)]
    pub fn js_readout_text(&self, id: Text) -> Option<String> {
        let id = &js_string("readout", &id).ok()?;
        self.readout_text(id)
    }

    #[wasm_bindgen(js_name = clear_selection)]
    pub fn js_clear_selection(&mut self) {
        self.clear_selection()
    }

    /// What the current step did, or where the game is.
    pub fn status(&self) -> String {
        self.state.status()
    }

    /// The selected variable's id, `undefined` when none is.
    #[wasm_bindgen(getter)]
    pub fn selected(&self) -> Option<u32> {
        self.state.selected.map(|v| v as u32)
    }

    /// The selected variable's name (`x₇`, `m₃`).
    #[wasm_bindgen(getter)]
    pub fn selected_name(&self) -> Option<String> {
        let v = self.state.selected?;
        Some(self.state.model().variable(v)?.name.clone())
    }

    #[wasm_bindgen(getter)]
    pub fn preset(&self) -> String {
        self.state.preset().map_or("", Preset::name).to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn title(&self) -> String {
        self.state.model().title.clone()
    }

    /// The ordering's stable name; `custom` after a move.
    #[wasm_bindgen(getter)]
    pub fn ordering(&self) -> String {
        self.state.ordering_name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn step(&self) -> u32 {
        self.state.step() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.state.steps() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.state.step() >= self.state.steps()
    }

    #[wasm_bindgen(getter)]
    pub fn nnz_omega(&self) -> f64 {
        self.state.readouts().nnz_omega as f64
    }

    /// nnz(L) under the ordering (the finished factor).
    #[wasm_bindgen(getter)]
    pub fn nnz_l(&self) -> f64 {
        self.state.readouts().nnz_l as f64
    }

    /// nnz(L) over a dense lower triangle, a fraction.
    #[wasm_bindgen(getter)]
    pub fn density(&self) -> f64 {
        self.state.readouts().density
    }

    #[wasm_bindgen(getter)]
    pub fn fill_edges(&self) -> f64 {
        self.state.readouts().fill_edges as f64
    }

    #[wasm_bindgen(getter)]
    pub fn flops(&self) -> f64 {
        self.state.readouts().flops as f64
    }

    /// Nonzeros of the columns of L written by the game so far.
    #[wasm_bindgen(getter)]
    pub fn nnz_l_written(&self) -> f64 {
        self.state.readouts().nnz_l_written as f64
    }

    /// Fill edges created by the game so far.
    #[wasm_bindgen(getter)]
    pub fn fill_so_far(&self) -> f64 {
        self.state.readouts().fill_so_far as f64
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn hub_orderings_and_the_game() {
        let mut s = Sparsity::try_new("hub").unwrap();
        s.try_set_ordering("landmarks-first").unwrap();
        assert_eq!(
            (s.nnz_l(), s.fill_edges(), s.nnz_omega()),
            (351.0, 20.0, 171.0)
        );
        s.try_set_ordering("poses-first").unwrap();
        assert_eq!((s.nnz_l(), s.fill_edges()), (216.0, 5.0));
        s.reset();
        assert_eq!((s.step(), s.nnz_l_written()), (0, 0.0));
        let mut n = 0;
        while s.step_forward() {
            n += 1;
        }
        assert_eq!(n, s.steps());
        assert_eq!(s.nnz_l_written(), s.nnz_l());
        assert_eq!(s.fill_so_far(), s.fill_edges());
        assert!(s.is_done());
        assert_eq!(s.readout_text("nnz-l").as_deref(), Some("216"));
        assert_eq!(s.readout_text("eliminated").as_deref(), Some("9 / 9"));
        assert_eq!(s.readout_text("nope"), None);
        assert!(s.step_back());
        assert_eq!(s.step(), s.steps() - 1);
    }

    #[test]
    fn moves_make_a_custom_order() {
        let mut s = Sparsity::try_new("hub").unwrap();
        assert!(s
            .try_move_first()
            .unwrap_err()
            .message()
            .contains("no variable is selected"));
        s.try_select(8.0).unwrap();
        assert_eq!(s.selected_name().as_deref(), Some("m₀"));
        s.try_move_first().unwrap();
        assert_eq!((s.ordering().as_str(), s.nnz_l()), ("custom", 351.0));
        s.try_move_last().unwrap();
        assert_eq!(s.nnz_l(), 216.0);
        // The keyboard walks the elimination order.
        s.clear_selection();
        let first = s.focus_variable(1).unwrap();
        assert!(first.contains("step 1 of 9"), "{first}");
        let last = s.focus_variable(-1).unwrap();
        assert!(last.contains("step 9 of 9"), "{last}");
        assert_eq!(s.selected(), Some(8));
    }

    #[test]
    fn bad_input_is_refused_and_changes_nothing() {
        let mut s = Sparsity::try_new("loop").unwrap();
        let before = s.nnz_l();
        let e = s.try_set_preset("metis").unwrap_err();
        assert!(e.message().contains("unknown preset \"metis\""), "{e}");
        assert!(s.try_set_ordering("random").is_err());
        assert!(s.try_set_ordering("custom:0,0,1").is_err());
        assert!(s.try_select(-1.0).is_err());
        assert!(s.try_select(1.5).is_err());
        assert!(s.try_select(f64::NAN).is_err());
        assert!(s
            .try_select(30.0)
            .unwrap_err()
            .message()
            .contains("between 0 and 29"));
        assert!(s.try_set_step(31.0).is_err());
        assert!(s.try_set_step(0.5).is_err());
        assert!(s.try_render(0, 10, 1.0).is_err());
        assert!(s.try_render(10, 10, f64::NAN).is_err());
        assert!(Sparsity::try_new("office").is_err());
        assert_eq!((s.nnz_l(), s.preset().as_str()), (before, "loop"));
        s.try_set_step(3.0).unwrap();
        assert_eq!(s.step(), 3);
    }

    #[test]
    fn renders_and_names_what_is_under_the_pointer() {
        let mut s = Sparsity::try_new("hub").unwrap();
        s.try_render(960, 420, 1.0).unwrap();
        assert_eq!(s.pixels().len(), 960 * 420 * 4);
        assert!(s.pixels().chunks(4).all(|p| p[3] == 255));
        assert_eq!(s.hover(-5.0, -5.0), None);
        // Sweep until something is named: the figure is not blank to the pointer.
        let mut named = None;
        'sweep: for y in (0..420).step_by(6) {
            for x in (0..960).step_by(6) {
                if let Some(t) = s.hover(f64::from(x), f64::from(y)) {
                    named = Some(t);
                    break 'sweep;
                }
            }
        }
        assert!(named.is_some());
        s.clear_hover();
        assert_eq!(s.click(-5.0, -5.0), None);
    }
}
