//! `render_kernels`: the w15.4 figure as a pure function of its state, and
//! [`KernelsFrames`], the same pixels frame after frame while the marker is
//! dragged. A frame is composed back to front as
//!
//! ```text
//! layer  = background → panels (titles, axes, curves) → legend → location problem
//! frame  = copy of layer → e-markers → the legend's readouts at the marker
//! ```
//!
//! Only the marker's e is not in the layer, so a drag redraws the markers
//! and the readouts over a copy of it instead of every curve, tick and
//! glyph (the curves were most of a frame: tiny-skia strokes of a sample
//! per device pixel). [`render_kernels`] composes a frame the same way from
//! a fresh layer, so a cached frame is the full render's pixels by
//! construction (the test `cached_frames_equal_full_renders` drags the
//! marker over one figure to check it).

use tiny_skia::Pixmap;

use crate::canvas::{Canvas, Dpr, Layer, Surface};

use super::layout::{layout, KernelsLayout};
use super::legend::{draw_legend, draw_readouts};
use super::location::draw_location;
use super::panels::{draw_markers, draw_panels};
use super::KernelsView;

/// Renders the kernel influence plot on a `width_px × height_px`
/// device-pixel pixmap at `dpr` device pixels per CSS pixel.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side and
/// `dpr` to `[0.25, 8]` (non-finite → 1); the state only holds validated
/// values. A figure that draws frame after frame keeps a [`KernelsFrames`],
/// which gives the same pixels and redraws only what the marker moved.
pub fn render_kernels(state: &KernelsView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    KernelsFrames::default().render(state, width_px, height_px, dpr)
}

/// The frames of one figure: its kept layer.
#[derive(Clone, Debug, Default)]
pub struct KernelsFrames {
    layer: Layer<LayerKey>,
}

/// Beside the surface, what the layer is drawn from: the state with the
/// marker at 0 (the one input the layer does not read).
#[derive(Clone, Debug, PartialEq)]
struct LayerKey {
    state: KernelsView,
}

impl LayerKey {
    fn of(state: &KernelsView) -> LayerKey {
        let mut state = state.clone();
        state.set_e(0.0);
        LayerKey { state }
    }
}

impl KernelsFrames {
    /// [`render_kernels`]'s pixels, redrawing the layer only when its
    /// inputs changed since the last frame.
    pub fn render(
        &mut self,
        state: &KernelsView,
        width_px: u32,
        height_px: u32,
        dpr: f32,
    ) -> Pixmap {
        let lay = layout(state, width_px, height_px, dpr);
        let dpr = Dpr::clamped(dpr);
        let surface = Surface::new(width_px, height_px, dpr, state.theme());
        let draw = || draw_layer(state, &lay, (width_px, height_px), dpr);
        let layer = self.layer.get(surface, LayerKey::of(state), draw);
        let mut canvas = Canvas::on(layer.clone(), dpr, state.theme());
        draw_markers(&mut canvas, state, &lay);
        draw_readouts(&mut canvas, state, &lay);
        canvas.into_pixmap()
    }
}

/// The layer: everything the marker's position does not change.
fn draw_layer(state: &KernelsView, lay: &KernelsLayout, (w, h): (u32, u32), dpr: Dpr) -> Pixmap {
    let mut canvas = Canvas::themed(w, h, dpr, state.theme());
    draw_panels(&mut canvas, state, lay);
    draw_legend(&mut canvas, state, lay);
    draw_location(&mut canvas, state, lay);
    canvas.into_pixmap()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cached_frames_equal_full_renders() {
        let mut frames = KernelsFrames::default();
        let mut state = KernelsView::new();
        for (i, e) in [0.0, 0.7, 3.0, 12.5, 30.0, 39.0].into_iter().enumerate() {
            state.set_e(e);
            if i == 3 {
                state.set_param(2.0); // the layer is redrawn mid-drag
            }
            let cached = frames.render(&state, 500, 420, 1.5);
            assert!(
                cached == render_kernels(&state, 500, 420, 1.5),
                "frame {i} (e = {e}) differs from its full render"
            );
        }
    }
}
