//! `render_smoother`: the w15.1 figure as a pure function of its state.

use tiny_skia::Pixmap;

use super::layers::SmootherFrames;
use super::SmootherView;

/// Renders the loop-closure smoother figure on a `width_px × height_px`
/// device-pixel pixmap at `dpr` device pixels per CSS pixel.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side, `dpr`
/// to `[0.25, 8]` (non-finite → 1), and anything non-finite in `state` is
/// left out of the drawing. A figure that draws frame after frame keeps a
/// [`SmootherFrames`], which gives the same pixels and redraws only what
/// changed.
pub fn render_smoother(state: &SmootherView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    SmootherFrames::default().render(state, width_px, height_px, dpr)
}
