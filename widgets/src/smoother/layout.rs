//! Where things go, shared by rendering and hit testing so the two can never
//! disagree about the view transform.
//!
//! Wide figures (≥ 520 CSS px) put the map on the left and a side panel on
//! the right: the J-per-trial inset above the legend. Narrow ones stack: the
//! map above, a strip below with the inset and the legend side by side.

use crate::canvas::{Bounds, Dpr, Frame, ViewTransform, MAX_SIDE_PX};

use super::SmootherView;

/// CSS pixels kept clear around the map's content for glyphs and labels.
pub const MAP_MARGIN: f32 = 26.0;
const PAD: f32 = 14.0;
const WIDE: f32 = 520.0;

/// The figure's regions in CSS pixels, and the world → screen transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmootherLayout {
    /// Figure size in CSS pixels.
    pub width: f32,
    pub height: f32,
    pub map: Frame,
    pub inset: Option<Frame>,
    pub legend: Option<Frame>,
    /// The world bounds the view was fitted to, on screen.
    pub content: Frame,
    pub view: ViewTransform,
}

/// Lays the figure out on a `width_px × height_px` device-pixel surface.
/// Sizes are clamped as [`Canvas::new`](crate::canvas::Canvas::new) clamps
/// them and `dpr` as [`Dpr::clamped`] does.
pub fn layout(state: &SmootherView, width_px: u32, height_px: u32, dpr: f32) -> SmootherLayout {
    let dpr = Dpr::clamped(dpr);
    let w = width_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let h = height_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let side = state.layers.inset || state.layers.legend;

    let (map, panel_a, panel_b) = if !side {
        (Frame::new(0.0, 0.0, w, h), None, None)
    } else if w >= WIDE {
        let p = (0.3 * w).clamp(180.0, 240.0);
        let map = Frame::new(0.0, 0.0, w - p, h);
        let x = w - p;
        let inner_w = p - PAD;
        let inset_h = (0.42 * h).clamp(120.0, 190.0);
        let inset = Frame::new(x, PAD, inner_w, inset_h);
        let ly = inset.bottom() + PAD;
        let legend = Frame::new(x, ly, inner_w, h - ly - PAD);
        (map, Some(inset), Some(legend))
    } else {
        let strip = (0.36 * h).clamp(112.0, 160.0);
        let map = Frame::new(0.0, 0.0, w, h - strip);
        let y = h - strip;
        let half = 0.5 * (w - 3.0 * PAD);
        let a = Frame::new(PAD, y, half, strip - PAD);
        let b = Frame::new(2.0 * PAD + half, y, half, strip - PAD);
        (map, Some(a), Some(b))
    };
    let (inset, legend) = match (state.layers.inset, state.layers.legend) {
        (true, true) => (panel_a, panel_b),
        (true, false) => (panel_a, None),
        (false, true) => (None, panel_a),
        (false, false) => (None, None),
    };
    // A lone legend in the side panel needs no more than the inset's place.
    let legend = match (state.layers.inset, legend) {
        (false, Some(l)) if w >= WIDE => Some(Frame::new(l.x, l.y, l.w, h - l.y - PAD)),
        (_, l) => l,
    };

    let world = world_bounds(state);
    let view = ViewTransform::fit(world, map, MAP_MARGIN).with_dpr(dpr);
    let (x0, y1) = view.to_css(world.min());
    let (x1, y0) = view.to_css(world.max());
    SmootherLayout {
        width: w,
        height: h,
        map,
        inset,
        legend,
        content: Frame::new(x0, y0, x1 - x0, y1 - y0),
        view,
    }
}

/// The pinned world bounds if valid, else everything the map may draw
/// (whatever the layer toggles, so toggling a layer never moves the map).
fn world_bounds(state: &SmootherView) -> Bounds {
    if let Some([min, max]) = state.world {
        if let Some(b) = Bounds::new(min, max) {
            return b;
        }
    }
    let poses = state
        .truth
        .iter()
        .chain(&state.dead_reckoning)
        .chain(&state.estimate)
        .map(|p| p.position);
    let walls = state.walls.iter().flatten().copied();
    let points = poses
        .chain(walls)
        .chain(state.landmarks.iter().copied())
        .chain(state.landmarks_truth.iter().copied());
    Bounds::from_points(points).unwrap_or_else(unit_square)
}

fn unit_square() -> Bounds {
    match Bounds::new([-1.0, -1.0], [1.0, 1.0]) {
        Some(b) => b,
        None => unreachable!("finite, ordered corners"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::smoother::{demo, Layers};

    #[test]
    fn wide_and_narrow_layouts_keep_regions_apart() {
        let s = demo::small_loop();
        let wide = layout(&s, 720, 440, 1.0);
        let (inset, legend) = (wide.inset.unwrap(), wide.legend.unwrap());
        assert!(wide.map.right() <= inset.x && inset.bottom() <= legend.y);
        let narrow = layout(&s, 360, 420, 1.0);
        let (inset, legend) = (narrow.inset.unwrap(), narrow.legend.unwrap());
        assert!(narrow.map.bottom() <= inset.y && inset.right() <= legend.x);
    }

    #[test]
    fn dpr_scales_pixels_not_layout() {
        let s = demo::small_loop();
        let one = layout(&s, 720, 440, 1.0);
        let two = layout(&s, 1440, 880, 2.0);
        assert_eq!(one.map, two.map);
        assert_eq!(one.view.to_css([1.0, 1.0]), two.view.to_css([1.0, 1.0]));
    }

    #[test]
    fn empty_state_and_hostile_sizes_still_lay_out() {
        let s = SmootherView {
            world: Some([[f64::NAN, 0.0], [1.0, 1.0]]),
            layers: Layers {
                inset: false,
                legend: false,
                ..Layers::default()
            },
            ..SmootherView::default()
        };
        let l = layout(&s, 0, u32::MAX, f32::NAN);
        assert!(l.view.scale().is_finite());
        assert_eq!(l.map, Frame::new(0.0, 0.0, 1.0, MAX_SIDE_PX as f32));
    }
}
