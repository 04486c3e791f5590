//! Where things go, shared by rendering and hit testing so the two can never
//! disagree about the view transform.
//!
//! Wide figures (≥ 520 CSS px) put the map on the left and a side panel on
//! the right: the J-per-trial inset above the legend. Narrow ones stack: the
//! map above, a strip below with the inset and the legend side by side.

use crate::canvas::{Area, Bounds, Dpr, ViewTransform, MAX_SIDE_PX};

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
    pub map: Area,
    pub inset: Option<Area>,
    pub legend: Option<Area>,
    /// The world bounds the view was fitted to, on screen.
    pub content: Area,
    pub view: ViewTransform,
}

/// Lays the figure out on a `width_px × height_px` device-pixel surface.
/// Sizes are clamped as [`Canvas::new`](crate::canvas::Canvas::new) clamps
/// them and `dpr` as [`Dpr::clamped`] does.
///
/// A wide figure takes whichever of the side panel and the bottom strip
/// draws the map larger, preferring the side panel unless the strip wins by
/// 15% (a long corridor wants the strip, a square room the panel).
pub fn layout(state: &SmootherView, width_px: u32, height_px: u32, dpr: f32) -> SmootherLayout {
    let dpr = Dpr::clamped(dpr);
    let w = width_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let h = height_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let world = world_bounds(state);
    let panel = if !(state.layers.inset || state.layers.legend) {
        Panel::None
    } else if w < WIDE {
        Panel::Strip
    } else {
        let scale = |p: Panel| {
            let (map, _, _) = regions(w, h, p);
            ViewTransform::fit(world, map, MAP_MARGIN).scale()
        };
        if scale(Panel::Strip) > 1.15 * scale(Panel::Side) {
            Panel::Strip
        } else {
            Panel::Side
        }
    };
    let (map, a, b) = regions(w, h, panel);
    let (inset, legend) = match (state.layers.inset, state.layers.legend) {
        (true, true) => (a, b),
        (true, false) => (a, None),
        // A lone legend takes the inset's place, and in the side panel the
        // height below it too.
        (false, true) => match (panel, a, b) {
            (Panel::Side, Some(a), Some(b)) => {
                (None, Some(Area::new(a.x, a.y, a.w, b.bottom() - a.y)))
            }
            _ => (None, a),
        },
        (false, false) => (None, None),
    };

    let view = ViewTransform::fit(world, map, MAP_MARGIN).with_dpr(dpr);
    let (x0, y1) = view.to_css(world.min());
    let (x1, y0) = view.to_css(world.max());
    SmootherLayout {
        width: w,
        height: h,
        map,
        inset,
        legend,
        content: Area::new(x0, y0, x1 - x0, y1 - y0),
        view,
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Panel {
    None,
    Side,
    Strip,
}

/// The map, then the inset's and the legend's places.
fn regions(w: f32, h: f32, panel: Panel) -> (Area, Option<Area>, Option<Area>) {
    match panel {
        Panel::None => (Area::new(0.0, 0.0, w, h), None, None),
        Panel::Side => {
            let p = (0.3 * w).clamp(180.0, 240.0);
            let (x, inner_w) = (w - p, p - PAD);
            let inset = Area::new(x, PAD, inner_w, (0.42 * h).clamp(120.0, 190.0));
            let ly = inset.bottom() + PAD;
            let legend = Area::new(x, ly, inner_w, h - ly - PAD);
            (Area::new(0.0, 0.0, w - p, h), Some(inset), Some(legend))
        }
        Panel::Strip => {
            let strip = (0.36 * h).clamp(112.0, 160.0);
            let y = h - strip;
            let inset_w = if w < WIDE {
                0.5 * (w - 3.0 * PAD)
            } else {
                (0.36 * w).clamp(200.0, 300.0)
            };
            let inset = Area::new(PAD, y, inset_w, strip - PAD);
            let lx = inset.right() + 2.0 * PAD;
            let legend = Area::new(lx, y, w - lx - PAD, strip - PAD);
            (Area::new(0.0, 0.0, w, y), Some(inset), Some(legend))
        }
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
        assert_eq!(l.map, Area::new(0.0, 0.0, 1.0, MAX_SIDE_PX as f32));
    }
}
