//! `render_orderings`: the w15.3 figure as a pure function of its state,
//! and [`OrderingsFrames`], the same pixels frame after frame while the
//! size slider is dragged. A frame is composed back to front as
//!
//! ```text
//! layer  = background → log–log plot (grid, ticks, the series' lines, legend)
//! frame  = copy of layer → problem title → bar table → size marker
//! ```
//!
//! The size control changes the problem compared (the title and the bars)
//! and the marker, never the series, whose sizes are fixed: so a drag
//! redraws the table over a copy of the plot instead of its dozens of tick
//! labels and haloed legend entries (half of a frame). The layer is
//! redrawn whenever its inputs (the surface: sizes and theme; a `LayerKey`:
//! layout, the series) differ; [`render_orderings`] composes a frame the
//! same way from a fresh layer, so a cached frame is the full render's pixels by
//! construction (`cached_frames_equal_full_renders`).

use tiny_skia::{ColorU8, Pixmap};

use crate::canvas::{Canvas, Dpr, Layer, Palette, Surface, TextStyle};
use crate::format::count;

use super::bars::draw_bars;
use super::layout::{layout, OrderingsLayout};
use super::loglog::{draw_loglog, draw_size_marker};
use super::series::ScalingSeries;
use super::OrderingsView;

/// The colour of ordering `k` in [`COMPARED`](super::COMPARED) order:
/// min-degree blue, chronological orange, poses-first reddish purple,
/// landmarks-first bluish green (Okabe–Ito, as `pal` draws them; the
/// neutral past the fourth).
pub fn ordering_color(pal: &Palette, k: usize) -> ColorU8 {
    let h = pal.hue;
    match k {
        0 => h.blue,
        1 => h.orange,
        2 => h.reddish_purple,
        3 => h.bluish_green,
        _ => pal.nonzero,
    }
}

/// Renders the ordering comparer on a `width_px × height_px` device-pixel
/// pixmap at `dpr` device pixels per CSS pixel: the bar table and the
/// log–log plot side by side (stacked below 640 CSS px), the problem above.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side,
/// `dpr` to `[0.25, 8]` (non-finite → 1). A figure that draws frame after
/// frame keeps an [`OrderingsFrames`], which gives the same pixels and
/// redraws only what changed.
pub fn render_orderings(state: &OrderingsView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    OrderingsFrames::default().render(state, width_px, height_px, dpr)
}

/// The frames of one figure: its kept layer.
#[derive(Clone, Debug, Default)]
pub struct OrderingsFrames {
    layer: Layer<LayerKey>,
}

/// Everything the layer is drawn from.
#[derive(Clone, Debug, PartialEq)]
struct LayerKey {
    layout: OrderingsLayout,
    series: ScalingSeries,
}

impl OrderingsFrames {
    /// [`render_orderings`]'s pixels, redrawing the layer only when its
    /// inputs changed since the last frame.
    pub fn render(
        &mut self,
        state: &OrderingsView,
        width_px: u32,
        height_px: u32,
        dpr: f32,
    ) -> Pixmap {
        let lay = layout(state, width_px, height_px, dpr);
        let dpr = Dpr::clamped(dpr);
        let surface = Surface::new(width_px, height_px, dpr, state.theme());
        let key = LayerKey {
            layout: lay.clone(),
            series: state.series().clone(),
        };
        let layer = self.layer.get(surface, key, || {
            let mut canvas = Canvas::themed(width_px, height_px, dpr, state.theme());
            draw_loglog(&mut canvas, state, &lay);
            canvas.into_pixmap()
        });
        let mut canvas = Canvas::on(layer.clone(), dpr, state.theme());
        draw_title(&mut canvas, state, &lay);
        draw_bars(&mut canvas, state, &lay);
        draw_size_marker(&mut canvas, state, &lay);
        canvas.into_pixmap()
    }
}

fn draw_title(canvas: &mut Canvas, state: &OrderingsView, lay: &OrderingsLayout) {
    let s = state.structure();
    let nnz_omega = state.rows().first().map_or(0, |r| r.counts.nnz_omega);
    let (name, nnz) = (state.problem().title(), count(nnz_omega as u64));
    let vars = count(s.num_variables() as u64);
    // Longest first; a narrow figure drops the unknowns, then the variables.
    let text = [
        format!(
            "{name}: {vars} variables, {} unknowns · nnz(Ω) = {nnz}",
            count(s.total_dim() as u64)
        ),
        format!("{name}: {vars} variables · nnz(Ω) = {nnz}"),
        format!("{name} · nnz(Ω) = {nnz}"),
    ]
    .into_iter()
    .find(|t| crate::canvas::text_width(t, 12.0) <= lay.title.w)
    .unwrap_or_else(|| format!("{name} · nnz(Ω) = {nnz}"));
    crate::sparsity::fit_text(
        canvas,
        &text,
        (lay.title.x, lay.title.y + 14.0),
        lay.title.w,
        &TextStyle::new(12.0),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cached_frames_equal_full_renders() {
        let mut frames = OrderingsFrames::default();
        let mut state =
            OrderingsView::new(crate::orderings::Problem::Synthetic { poses: 120 }).unwrap();
        for (i, size) in [120, 60, 400, 75, 900].into_iter().enumerate() {
            state.set_size(size).unwrap();
            if i == 2 {
                state.advance_series().unwrap(); // the layer is redrawn mid-drag
            }
            let cached = frames.render(&state, 700, 420, 1.5);
            assert!(
                cached == render_orderings(&state, 700, 420, 1.5),
                "frame {i} (size {size}) differs from its full render"
            );
        }
    }
}
