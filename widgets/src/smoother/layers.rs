//! w15.1 frame after frame: what does not change between frames is drawn
//! once and kept as a layer. A frame is composed back to front as
//!
//! ```text
//! layer  = background → floor plan, truth, dead reckoning → panel (background, legend)
//! frame  = copy of layer → springs, poses, landmarks, scale bar → callouts
//!          → the panel's pixels copied back from the layer → J inset
//! ```
//!
//! and [`render_smoother`](super::render_smoother) composes every frame
//! the same way from a fresh layer, so a cached frame is the full render's
//! pixels by construction; the layer is redrawn whenever its inputs (the
//! surface's sizes and theme; a `LayerKey`'s layout, backdrop and legend
//! inputs) differ.
//! While a reader drags the lie slider only the estimate moves, so a frame
//! skips the walls, truth, dead reckoning and legend (the golden test
//! `cached_frames_equal_full_renders` checks the pixels over a drag).
//!
//! ```
//! use springs_widgets::smoother::{demo, render_smoother, SmootherFrames};
//! let mut frames = SmootherFrames::default();
//! let mut state = demo::small_loop();
//! let first = frames.render(&state, 360, 240, 1.0);
//! state.hovered = Some(3);
//! let second = frames.render(&state, 360, 240, 1.0); // the layer is reused
//! assert_eq!(first, render_smoother(&demo::small_loop(), 360, 240, 1.0));
//! assert_eq!(second, render_smoother(&state, 360, 240, 1.0));
//! ```

use tiny_skia::Pixmap;

use crate::canvas::{fill_rect_px, Area, Canvas, Dpr, Layer, Surface};

use super::callouts::draw_callouts;
use super::inset::draw_inset;
use super::layout::{layout, SmootherLayout};
use super::legend::{draw_legend, legend_items, Item};
use super::map::{draw_backdrop, draw_map, BackdropKey};
use super::SmootherView;

/// The frames of one figure: its kept layer.
#[derive(Default)]
pub struct SmootherFrames {
    layer: Layer<LayerKey>,
}

/// Beside the surface, everything the layer is drawn from.
#[derive(Clone, Debug, PartialEq)]
struct LayerKey {
    layout: SmootherLayout,
    backdrop: BackdropKey,
    legend: (Vec<Item>, u64),
}

impl LayerKey {
    fn of(state: &SmootherView, lay: &SmootherLayout) -> LayerKey {
        LayerKey {
            layout: *lay,
            backdrop: BackdropKey::of(state),
            legend: (legend_items(state), state.ellipse_sigma.to_bits()),
        }
    }
}

impl SmootherFrames {
    /// [`render_smoother`](super::render_smoother)'s pixels, redrawing the
    /// layer only when its inputs changed since the last frame.
    pub fn render(
        &mut self,
        state: &SmootherView,
        width_px: u32,
        height_px: u32,
        dpr: f32,
    ) -> Pixmap {
        let lay = layout(state, width_px, height_px, dpr);
        let dpr = Dpr::clamped(dpr);
        let surface = Surface::new(width_px, height_px, dpr, state.theme);
        let draw = || draw_layer(state, &lay, (width_px, height_px), dpr);
        let layer = self.layer.get(surface, LayerKey::of(state, &lay), draw);
        let mut canvas = Canvas::on(layer.clone(), dpr, state.theme);
        draw_map(&mut canvas, state, &lay);
        draw_callouts(&mut canvas, state, &lay);
        // The panel is restored over anything of the map that spilled into it.
        if let Some(p) = panel_px(&lay, dpr, layer) {
            copy_rect(layer, canvas.pixmap_mut(), p);
        }
        if let Some(f) = lay.inset {
            draw_inset(&mut canvas, state, f);
        }
        canvas.into_pixmap()
    }
}

/// The layer: background, backdrop, and the panel with its legend.
fn draw_layer(state: &SmootherView, lay: &SmootherLayout, (w, h): (u32, u32), dpr: Dpr) -> Pixmap {
    let mut canvas = Canvas::themed(w, h, dpr, state.theme);
    draw_backdrop(&mut canvas, state, lay);
    let background = canvas.palette().background;
    if let Some(p) = panel_px(lay, dpr, canvas.pixmap()) {
        let corners = (p.x0 as f32, p.y0 as f32, p.x1 as f32, p.y1 as f32);
        fill_rect_px(canvas.pixmap_mut(), corners, background);
    }
    if let Some(f) = lay.legend {
        draw_legend(&mut canvas, state, f);
    }
    canvas.into_pixmap()
}

/// A rectangle of whole device pixels, `[x0, x1) × [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PxRect {
    x0: usize,
    y0: usize,
    x1: usize,
    y1: usize,
}

/// Everything outside the map, if the map does not fill the figure, in
/// whole device pixels (its edge rounded to the nearest pixel boundary).
fn panel_px(lay: &SmootherLayout, dpr: Dpr, pixmap: &Pixmap) -> Option<PxRect> {
    let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
    let px = |v: f32, max: usize| ((v * dpr.get()).round().max(0.0) as usize).min(max);
    let area = panel_area(lay)?;
    let r = PxRect {
        x0: px(area.x, w),
        y0: px(area.y, h),
        x1: w,
        y1: h,
    };
    (r.x0 < r.x1 && r.y0 < r.y1).then_some(r)
}

/// Everything outside the map, if the map does not fill the figure (CSS px).
fn panel_area(lay: &SmootherLayout) -> Option<Area> {
    if lay.map.right() < lay.width - 0.5 {
        Some(Area::new(
            lay.map.right(),
            0.0,
            lay.width - lay.map.right(),
            lay.height,
        ))
    } else if lay.map.bottom() < lay.height - 0.5 {
        Some(Area::new(
            0.0,
            lay.map.bottom(),
            lay.width,
            lay.height - lay.map.bottom(),
        ))
    } else {
        None
    }
}

fn copy_rect(from: &Pixmap, to: &mut Pixmap, r: PxRect) {
    let stride = from.width() as usize * 4;
    let src = from.data();
    let dst = to.data_mut();
    for y in r.y0..r.y1 {
        let (a, b) = (y * stride + r.x0 * 4, y * stride + r.x1 * 4);
        dst[a..b].copy_from_slice(&src[a..b]);
    }
}
