//! `render_smoother`: the w15.1 figure as a pure function of its state.

use tiny_skia::Pixmap;

use crate::canvas::{Area, Canvas, Dpr};

use super::callouts::draw_callouts;
use super::inset::draw_inset;
use super::layout::layout;
use super::legend::draw_legend;
use super::map::draw_map;
use super::SmootherView;

/// Renders the loop-closure smoother figure on a `width_px × height_px`
/// device-pixel pixmap at `dpr` device pixels per CSS pixel.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side, `dpr`
/// to `[0.25, 8]` (non-finite → 1), and anything non-finite in `state` is
/// left out of the drawing.
pub fn render_smoother(state: &SmootherView, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    let lay = layout(state, width_px, height_px, dpr);
    let mut canvas = Canvas::themed(width_px, height_px, Dpr::clamped(dpr), state.theme);
    let pal = canvas.palette();
    draw_map(&mut canvas, state, &lay);
    draw_callouts(&mut canvas, state, &lay);
    // The side panel is painted over anything of the map that spilled into it.
    let panel = panel_area(&lay);
    if let Some(p) = panel {
        canvas.fill_rect(p, pal.background);
    }
    if let Some(f) = lay.inset {
        draw_inset(&mut canvas, state, f);
    }
    if let Some(f) = lay.legend {
        draw_legend(&mut canvas, state, f);
    }
    canvas.into_pixmap()
}

/// Everything outside the map, if the map does not fill the figure.
fn panel_area(lay: &super::layout::SmootherLayout) -> Option<Area> {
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
