//! Which spring is under the cursor: the nearest drawn spring within a few
//! CSS pixels, measured under exactly the transform the renderer used.

use super::layout::layout;
use super::map::{spring_width, PRIOR_RING};
use super::view::drawable;
use super::{SmootherView, SpringKind};

/// How far from a spring's centre line a pointer still names it, in CSS
/// pixels, beyond half the spring's drawn width.
pub const HIT_SLOP: f32 = 5.0;

/// The index into `state.springs` of the spring under the pointer, if any.
///
/// `width_px`, `height_px` and `dpr` are what [`render_smoother`] was given;
/// `(x_css, y_css)` is the pointer in CSS pixels from the canvas' top-left
/// corner, as a `PointerEvent`'s `offsetX`/`offsetY` give it. Springs hidden by a
/// layer toggle are not hit, nor is anything outside the map. When two
/// springs are about equally near, the rarer kind wins (a false closure over
/// odometry over the many sightings), so the interesting one can be named.
///
/// [`render_smoother`]: super::render_smoother
pub fn hit_test(
    state: &SmootherView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    x_css: f32,
    y_css: f32,
) -> Option<usize> {
    if !(x_css.is_finite() && y_css.is_finite()) {
        return None;
    }
    let lay = layout(state, width_px, height_px, dpr);
    let p = (x_css, y_css);
    if !lay.map.contains(p.0, p.1) {
        return None;
    }
    let mut best: Option<(usize, f32)> = None;
    for (i, s) in state.springs.iter().enumerate() {
        if !drawable(s) || (s.kind == SpringKind::Sighting && !state.layers.sightings) {
            continue;
        }
        let a = lay.view.to_css(s.from);
        let dist = if s.kind == SpringKind::Prior {
            (distance(p, a, a) - PRIOR_RING).abs()
        } else {
            distance(p, a, lay.view.to_css(s.to))
        };
        if dist.is_nan() || dist > HIT_SLOP + 0.5 * spring_width(s) {
            continue;
        }
        let score = dist + penalty(s.kind);
        if best.is_none_or(|(_, b)| score < b) {
            best = Some((i, score));
        }
    }
    best.map(|(i, _)| i)
}

/// Handicap in CSS pixels: among near-equal candidates, prefer rarer kinds.
fn penalty(kind: SpringKind) -> f32 {
    match kind {
        SpringKind::FalseClosure => 0.0,
        SpringKind::LoopClosure => 0.5,
        SpringKind::Prior => 1.0,
        SpringKind::Odometry => 1.0,
        SpringKind::Sighting => 2.0,
    }
}

/// Distance from `p` to the segment `a`–`b`.
fn distance(p: (f32, f32), a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (cx, cy) = (a.0 + t * dx, a.1 + t * dy);
    ((p.0 - cx) * (p.0 - cx) + (p.1 - cy) * (p.1 - cy)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::smoother::{demo, layout::layout};

    #[test]
    fn the_false_closure_is_named_at_its_midpoint_at_any_dpr() {
        let s = demo::small_loop();
        let lay = layout(&s, 720, 440, 1.0);
        let fc = s
            .springs
            .iter()
            .position(|k| k.kind == SpringKind::FalseClosure)
            .unwrap();
        let (a, b) = (
            lay.view.to_css(s.springs[fc].from),
            lay.view.to_css(s.springs[fc].to),
        );
        let mid = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        assert_eq!(hit_test(&s, 720, 440, 1.0, mid.0, mid.1), Some(fc));
        // At dpr 2 the pointer is in the same CSS pixels.
        assert_eq!(hit_test(&s, 1440, 880, 2.0, mid.0, mid.1), Some(fc));
    }

    #[test]
    fn empty_space_and_garbage_hit_nothing() {
        let s = demo::small_loop();
        assert_eq!(hit_test(&s, 720, 440, 1.0, 2.0, 2.0), None);
        assert_eq!(hit_test(&s, 720, 440, 1.0, f32::NAN, 10.0), None);
        assert_eq!(hit_test(&s, 0, 0, f32::INFINITY, 0.0, 0.0), None);
        assert_eq!(
            hit_test(&SmootherView::default(), 720, 440, 1.0, 100.0, 100.0),
            None
        );
    }

    #[test]
    fn segment_distance() {
        assert_eq!(distance((0.0, 1.0), (-1.0, 0.0), (1.0, 0.0)), 1.0);
        assert_eq!(distance((3.0, 0.0), (-1.0, 0.0), (1.0, 0.0)), 2.0);
        assert_eq!(distance((0.0, 2.0), (0.0, 0.0), (0.0, 0.0)), 2.0);
    }
}
