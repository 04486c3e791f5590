//! w15.2's figure: the [`SparsityView`] a reader changes through the
//! figure's controls, checked as a reader can get them wrong, plus what the
//! pointer and the keyboard do to it.
//!
//! Every setter refuses with a [`SparsityError`] that names the control,
//! its range and the value, and leaves the figure as it was; hovers and the
//! keyboard name a cell or a variable with the view's own sentences; the
//! readouts are written as the figure writes numbers.
//!
//! ```
//! use springs_widgets::sparsity::SparsityFigure;
//! let mut fig = SparsityFigure::new("hub")?;
//! fig.set_ordering("landmarks-first")?;
//! assert_eq!(fig.readout_text("nnz-l").as_deref(), Some("351"));
//! fig.select(8.0)?;                      // m₀, the hub
//! fig.move_last()?;                      // eliminated last: a custom order
//! assert_eq!(fig.view().readouts().nnz_l, 216);
//! assert!(fig.set_step(0.5).is_err());
//! let pixmap = fig.render(960, 420, 1.0)?;
//! assert_eq!(pixmap.width(), 960);
//! # Ok::<(), springs_widgets::sparsity::SparsityError>(())
//! ```

use tiny_skia::Pixmap;

use super::{hit_test_sparsity, render_sparsity, Hover, Preset, SparsityError, SparsityView};
use crate::canvas::Theme;
use crate::format::{count, flops, percent};
use crate::input::{in_range, CanvasSize};

/// w15.2: a factor graph, the block pattern of Ω and the pattern of L
/// under a chosen ordering, and the elimination game between them.
#[derive(Clone, Debug)]
pub struct SparsityFigure {
    view: SparsityView,
    /// The last render's size, for hit tests.
    drawn: CanvasSize,
}

impl SparsityFigure {
    /// A preset (`loop`, `hub`, `apartment`, `chain`) under minimum degree,
    /// the game finished.
    pub fn new(preset: &str) -> Result<SparsityFigure, SparsityError> {
        let preset: Preset = preset.parse()?;
        Ok(SparsityFigure {
            view: SparsityView::new(preset)?,
            drawn: CanvasSize::UNDRAWN,
        })
    }

    /// What is drawn.
    pub fn view(&self) -> &SparsityView {
        &self.view
    }

    /// `loop`, `hub`, `apartment` or `chain`; keeps the ordering's name.
    pub fn set_preset(&mut self, name: &str) -> Result<(), SparsityError> {
        self.view.set_preset(name)
    }

    /// `min-degree`, `chronological`, `poses-first`, `landmarks-first`,
    /// `amd`, `custom` (the current order, ready for moves) or
    /// `custom:<ids>`.
    pub fn set_ordering(&mut self, name: &str) -> Result<(), SparsityError> {
        self.view.set_ordering(name)
    }

    /// A reader's variable id: a whole number below the number of variables.
    fn variable(&self, id: f64) -> Result<usize, SparsityError> {
        let n = self.view.steps();
        if id.is_finite() && id.fract() == 0.0 && id >= 0.0 && id < n as f64 {
            Ok(id as usize)
        } else {
            Err(SparsityError::NotAVariable {
                id,
                num_variables: n,
            })
        }
    }

    /// Selects variable `id` (0-based) for a move; the figure rings it.
    pub fn select(&mut self, id: f64) -> Result<(), SparsityError> {
        self.view.selected = Some(self.variable(id)?);
        Ok(())
    }

    /// The selected variable's id.
    pub fn selected(&self) -> Option<usize> {
        self.view.selected
    }

    /// The selected variable's name (`x₇`, `m₃`).
    pub fn selected_name(&self) -> Option<&str> {
        let v = self.view.selected?;
        Some(self.view.model().variable(v)?.name.as_str())
    }

    fn selected_variable(&self) -> Result<usize, SparsityError> {
        self.view.selected.ok_or(SparsityError::NothingSelected)
    }

    /// Moves the selected variable to the front of the order (custom).
    pub fn move_first(&mut self) -> Result<(), SparsityError> {
        let v = self.selected_variable()?;
        self.view.move_first(v)
    }

    /// Moves the selected variable to the back of the order (custom).
    pub fn move_last(&mut self) -> Result<(), SparsityError> {
        let v = self.selected_variable()?;
        self.view.move_last(v)
    }

    /// Eliminates one more variable; false (and no change) at the end.
    pub fn step_forward(&mut self) -> bool {
        self.view.step_forward()
    }

    /// Un-eliminates the last variable; false at the start.
    pub fn step_back(&mut self) -> bool {
        self.view.step_back()
    }

    /// Back to step 0: Ω, nothing eliminated.
    pub fn reset(&mut self) {
        self.view.reset()
    }

    /// Moves the game to step `k` (a whole number, `0..=steps`).
    pub fn set_step(&mut self, k: f64) -> Result<(), SparsityError> {
        let steps = self.view.steps();
        let k = in_range("step", k, 0.0, steps as f64, "").map_err(SparsityError::Step)?;
        if k.fract() != 0.0 {
            return Err(SparsityError::StepNotWhole { step: k, steps });
        }
        self.view.set_step(k as usize);
        Ok(())
    }

    /// The palette the figure is drawn in (a reader's colour scheme).
    pub fn set_theme(&mut self, theme: Theme) {
        self.view.theme = theme;
    }

    /// The figure, `width × height` device pixels at `dpr`, remembered for
    /// the hit tests that follow.
    pub fn render(&mut self, width: u32, height: u32, dpr: f64) -> Result<Pixmap, SparsityError> {
        let size = CanvasSize::new(width, height, dpr)?;
        let pixmap = render_sparsity(&self.view, width, height, size.dpr);
        self.drawn = size;
        Ok(pixmap)
    }

    fn hit(&self, x: f64, y: f64) -> Option<Hover> {
        let CanvasSize { width, height, dpr } = self.drawn;
        hit_test_sparsity(&self.view, width, height, dpr, x as f32, y as f32)
    }

    /// Highlights what is under the CSS-pixel point (x, y) of the last
    /// render and names it, or clears the highlight.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.view.hover = self.hit(x, y);
        self.view.hover.and_then(|h| self.view.describe(&h))
    }

    /// A click: selects the variable under (x, y) — on the graph, or a
    /// matrix axis or diagonal block — and names it; `None` (selection
    /// kept) anywhere else.
    pub fn click(&mut self, x: f64, y: f64) -> Option<String> {
        let id = match self.hit(x, y)? {
            Hover::Variable { id } => id,
            Hover::Cell { row, col, .. } if row == col => row,
            Hover::Cell { .. } => return None,
        };
        self.pick(id)
    }

    /// Keyboard: selects the variable `delta` places on in elimination
    /// order (the first, or with a negative delta the last, when none is
    /// selected), and names it.
    pub fn focus_variable(&mut self, delta: i32) -> Option<String> {
        let order = self.view.order();
        let n = order.len() as i64;
        if n == 0 {
            return None;
        }
        let next = match self.view.selected.and_then(|v| self.view.position(v)) {
            Some(at) => (at as i64 + i64::from(delta)).rem_euclid(n),
            None if delta < 0 => n - 1,
            None => 0,
        };
        let id = order[next as usize];
        self.pick(id)
    }

    fn pick(&mut self, id: usize) -> Option<String> {
        self.view.selected = Some(id);
        self.view.hover = Some(Hover::Variable { id });
        self.view.describe(&Hover::Variable { id })
    }

    /// Clears the hover highlight (pointer left); the selection stays.
    pub fn clear_hover(&mut self) {
        self.view.hover = None;
    }

    /// Clears the selection and the highlight (Escape).
    pub fn clear_selection(&mut self) {
        self.view.selected = None;
        self.view.hover = None;
    }

    /// Readout `id` (the DOM's test id: `nnz-omega`, `nnz-l`, `density`,
    /// `fill`, `flops`, `eliminated`, `written`, `fill-so-far`) written as
    /// the figure writes numbers; `None` for an unknown id.
    pub fn readout_text(&self, id: &str) -> Option<String> {
        let r = self.view.readouts();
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hub_orderings_and_the_game() {
        let mut s = SparsityFigure::new("hub").unwrap();
        s.set_ordering("landmarks-first").unwrap();
        let r = s.view().readouts();
        assert_eq!((r.nnz_l, r.fill_edges, r.nnz_omega), (351, 20, 171));
        s.set_ordering("poses-first").unwrap();
        let r = s.view().readouts();
        assert_eq!((r.nnz_l, r.fill_edges), (216, 5));
        s.reset();
        assert_eq!(s.view().readouts().nnz_l_written, 0);
        let mut n = 0;
        while s.step_forward() {
            n += 1;
        }
        let r = s.view().readouts();
        assert_eq!(n, r.steps);
        assert_eq!((r.nnz_l_written, r.fill_so_far), (r.nnz_l, r.fill_edges));
        assert_eq!(s.readout_text("nnz-l").as_deref(), Some("216"));
        assert_eq!(s.readout_text("eliminated").as_deref(), Some("9 / 9"));
        assert_eq!(s.readout_text("nope"), None);
        assert!(s.step_back());
        assert_eq!(s.view().step(), r.steps - 1);
    }

    #[test]
    fn moves_make_a_custom_order() {
        let mut s = SparsityFigure::new("hub").unwrap();
        assert!(s
            .move_first()
            .unwrap_err()
            .to_string()
            .contains("no variable is selected"));
        s.select(8.0).unwrap();
        assert_eq!(s.selected_name(), Some("m₀"));
        s.move_first().unwrap();
        assert_eq!(s.view().ordering_name(), "custom");
        assert_eq!(s.view().readouts().nnz_l, 351);
        s.move_last().unwrap();
        assert_eq!(s.view().readouts().nnz_l, 216);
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
        let mut s = SparsityFigure::new("loop").unwrap();
        let before = s.view().readouts();
        let e = s.set_preset("metis").unwrap_err();
        assert!(e.to_string().contains("unknown preset \"metis\""), "{e}");
        assert!(s.set_ordering("random").is_err());
        assert!(s.set_ordering("custom:0,0,1").is_err());
        for bad in [-1.0, 1.5, f64::NAN] {
            assert!(s.select(bad).is_err(), "{bad}");
        }
        assert_eq!(
            s.select(30.0).unwrap_err().to_string(),
            "variable must be a whole number between 0 and 29, got 30"
        );
        assert_eq!(
            s.set_step(31.0).unwrap_err().to_string(),
            "step must be between 0 and 30, got 31"
        );
        assert_eq!(
            s.set_step(0.5).unwrap_err().to_string(),
            "step must be a whole number between 0 and 30, got 0.5"
        );
        assert!(s.render(0, 10, 1.0).is_err());
        assert!(s.render(10, 10, f64::NAN).is_err());
        assert!(SparsityFigure::new("office").is_err());
        assert_eq!(s.view().readouts(), before);
        assert_eq!(s.view().preset(), Some(Preset::Loop));
        s.set_step(3.0).unwrap();
        assert_eq!(s.view().step(), 3);
    }

    #[test]
    fn renders_and_names_what_is_under_the_pointer() {
        let mut s = SparsityFigure::new("hub").unwrap();
        let pixmap = s.render(960, 420, 1.0).unwrap();
        assert!(pixmap.pixels().iter().all(|p| p.alpha() == 255));
        assert_eq!(s.hover(-5.0, -5.0), None);
        // Sweep until something is named: the figure is not blank to the pointer.
        let named = (0..420)
            .step_by(6)
            .flat_map(|y| (0..960).step_by(6).map(move |x| (x, y)))
            .find_map(|(x, y)| s.hover(f64::from(x), f64::from(y)));
        assert!(named.is_some());
        s.clear_hover();
        assert_eq!(s.click(-5.0, -5.0), None);
    }
}
