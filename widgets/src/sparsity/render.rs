//! `render_sparsity`: the w15.2 figure as a pure function of its state.

use tiny_skia::Pixmap;

use crate::canvas::{Canvas, Dpr};

use super::graph::draw_graph;
use super::layout::layout;
use super::legend::{draw_legend, draw_status, draw_titles};
use super::matrix::{draw_axes, draw_l, draw_omega};
use super::SparsityView;

/// Renders the Sparsity Scope on a `width_px × height_px` device-pixel
/// pixmap at `dpr` device pixels per CSS pixel: the graph, Ω and L side by
/// side (stacked below 640 CSS px), the legend and the status line.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side,
/// `dpr` to `[0.25, 8]` (non-finite → 1), and hover or selection ids out of
/// range are ignored.
pub fn render_sparsity(state: &SparsityView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    let lay = layout(state, width_px, height_px, dpr);
    let mut canvas = Canvas::themed(width_px, height_px, Dpr::clamped(dpr), state.theme);
    let pal = canvas.palette();
    draw_graph(&mut canvas, state, &lay);
    // The matrices are painted over anything of the graph that spilled.
    canvas.fill_rect(
        crate::canvas::Area::new(lay.graph.right(), 0.0, lay.width, lay.height),
        pal.background,
    );
    draw_titles(&mut canvas, state, &lay);
    draw_omega(&mut canvas, state, &lay);
    draw_axes(&mut canvas, state, &lay.omega, lay.axis_labels);
    draw_l(&mut canvas, state, &lay);
    draw_axes(&mut canvas, state, &lay.l, lay.axis_labels);
    draw_legend(&mut canvas, state, lay.legend);
    draw_status(&mut canvas, state, lay.status);
    canvas.into_pixmap()
}
