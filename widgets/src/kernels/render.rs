//! `render_kernels`: the w15.4 figure as a pure function of its state.

use tiny_skia::Pixmap;

use crate::canvas::{Canvas, Dpr};

use super::layout::layout;
use super::legend::draw_legend;
use super::location::draw_location;
use super::panels::draw_panels;
use super::KernelsView;

/// Renders the kernel influence plot on a `width_px × height_px`
/// device-pixel pixmap at `dpr` device pixels per CSS pixel.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side and
/// `dpr` to `[0.25, 8]` (non-finite → 1); the state only holds validated
/// values.
pub fn render_kernels(state: &KernelsView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    let lay = layout(state, width_px, height_px, dpr);
    let mut canvas = Canvas::themed(width_px, height_px, Dpr::clamped(dpr), state.theme());
    draw_panels(&mut canvas, state, &lay);
    draw_legend(&mut canvas, state, &lay);
    draw_location(&mut canvas, state, &lay);
    canvas.into_pixmap()
}
