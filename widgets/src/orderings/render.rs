//! `render_orderings`: the w15.3 figure as a pure function of its state.

use tiny_skia::{ColorU8, Pixmap};

use crate::canvas::{Canvas, Dpr, Palette, TextStyle};
use crate::format::count;

use super::bars::draw_bars;
use super::layout::{layout, OrderingsLayout};
use super::loglog::draw_loglog;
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
/// `dpr` to `[0.25, 8]` (non-finite → 1).
pub fn render_orderings(state: &OrderingsView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    let lay = layout(state, width_px, height_px, dpr);
    let mut canvas = Canvas::themed(width_px, height_px, Dpr::clamped(dpr), state.theme());
    draw_title(&mut canvas, state, &lay);
    draw_bars(&mut canvas, state, &lay);
    draw_loglog(&mut canvas, state, &lay);
    canvas.into_pixmap()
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
