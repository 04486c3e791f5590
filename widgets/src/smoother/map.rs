//! The map: truth, dead reckoning, ellipses, springs, poses and landmarks,
//! back to front, and a scale bar.

use springs_solver::sort::sort_indices_by;
use tiny_skia::ColorU8;

use crate::canvas::{
    circle_path, diamond, diamond_points, draw_text, ellipse_path, polyline_path,
    pose_glyph_points, residual_width, with_opacity, Align, Baseline, Canvas, Covariance2, Palette,
    Pen, Segment, TextStyle, ViewTransform,
};

use super::layout::SmootherLayout;
use super::view::drawable;
use super::{Pose, SmootherView, Spring, SpringKind};

/// Pose glyph length in CSS pixels.
const GLYPH: f32 = 9.0;
/// Radius of the ring that draws a prior.
pub(crate) const PRIOR_RING: f32 = 7.0;

/// What does not move while the estimate does: the floor plan, ground
/// truth and dead reckoning, drawn first (and cached between frames, see
/// `layers.rs`). Reads only [`BackdropKey`]'s fields of the state.
pub(crate) fn draw_backdrop(canvas: &mut Canvas, state: &SmootherView, lay: &SmootherLayout) {
    let pal = canvas.palette();
    let view = &lay.view;
    if state.layers.walls {
        draw_walls(canvas, state, view);
    }
    if state.layers.truth {
        draw_truth(canvas, state, view);
    }
    if state.layers.dead_reckoning {
        draw_trajectory_line(canvas, &state.dead_reckoning, view, dead_reckoning_pen(pal));
        for p in &state.dead_reckoning {
            dot(canvas, view.to_css(p.position), 1.6, pal.dead_reckoning);
        }
    }
}

/// The backdrop's inputs: equal keys draw equal backdrops.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BackdropKey {
    walls: Option<Vec<[[f64; 2]; 2]>>,
    truth: Option<(Vec<Pose>, Vec<[f64; 2]>)>,
    dead_reckoning: Option<Vec<Pose>>,
}

impl BackdropKey {
    pub(crate) fn of(state: &SmootherView) -> BackdropKey {
        let l = state.layers;
        BackdropKey {
            walls: l.walls.then(|| state.walls.clone()),
            truth: l
                .truth
                .then(|| (state.truth.clone(), state.landmarks_truth.clone())),
            dead_reckoning: l.dead_reckoning.then(|| state.dead_reckoning.clone()),
        }
    }
}

/// Everything on the map that moves with the estimate, over the backdrop.
pub(crate) fn draw_map(canvas: &mut Canvas, state: &SmootherView, lay: &SmootherLayout) {
    let pal = canvas.palette();
    let view = &lay.view;
    if state.layers.ellipses {
        draw_ellipses(canvas, state, view);
    }
    let n_sightings = state
        .springs
        .iter()
        .filter(|s| s.kind == SpringKind::Sighting)
        .count();
    let quiet = sighting_opacity(n_sightings);
    // Runs of plain springs (capsules) go to the canvas as one batch, drawn
    // band by band; a spring of another shape ends the run, so the order,
    // and with it every pixel, is the one-by-one order's.
    let mut run = Vec::new();
    for i in spring_order(state) {
        let s = &state.springs[i];
        match plain_capsule(canvas.palette(), s, view, quiet) {
            Some(c) => run.push(c),
            None => {
                canvas.segments(run.drain(..));
                draw_spring(canvas, s, view, quiet, false);
            }
        }
    }
    canvas.segments(run);
    if let Some(s) = state.hovered.and_then(|i| state.springs.get(i)) {
        if drawable(s) {
            draw_spring(canvas, s, view, quiet, true);
        }
    }
    for p in &state.estimate {
        draw_pose(canvas, p, view);
    }
    for &m in &state.landmarks {
        let d = diamond_points(view.to_css(m), 4.6);
        canvas.outlined_polygon(&d, pal.landmark, pal.halo, 1.0);
    }
    draw_scale_bar(canvas, lay);
}

pub(crate) fn dead_reckoning_pen(pal: &Palette) -> Pen {
    Pen::new(pal.dead_reckoning, 1.3).dashed(4.0, 3.0)
}

pub(crate) fn truth_pen(pal: &Palette) -> Pen {
    Pen::new(pal.truth, 1.1)
}

pub(crate) fn wall_pen(pal: &Palette) -> Pen {
    Pen::new(pal.wall, 3.0).with_cap(tiny_skia::LineCap::Square)
}

fn draw_walls(canvas: &mut Canvas, state: &SmootherView, view: &ViewTransform) {
    let pal = canvas.palette();
    let mut pb = tiny_skia::PathBuilder::new();
    for [a, b] in &state.walls {
        let (a, b) = (view.to_css(*a), view.to_css(*b));
        if [a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
            pb.move_to(a.0, a.1);
            pb.line_to(b.0, b.1);
        }
    }
    if let Some(p) = pb.finish() {
        canvas.stroke(&p, &wall_pen(pal));
    }
}

fn draw_truth(canvas: &mut Canvas, state: &SmootherView, view: &ViewTransform) {
    let pal = canvas.palette();
    draw_trajectory_line(canvas, &state.truth, view, truth_pen(pal));
    for p in &state.truth {
        dot(canvas, view.to_css(p.position), 1.5, pal.truth);
    }
    for &m in &state.landmarks_truth {
        if let Some(d) = diamond(view.to_css(m), 4.6) {
            canvas.stroke(&d, &Pen::new(pal.landmark_truth, 1.0));
        }
    }
}

fn draw_trajectory_line(canvas: &mut Canvas, poses: &[Pose], view: &ViewTransform, pen: Pen) {
    if let Some(path) = polyline_path(poses.iter().map(|p| view.to_css(p.position))) {
        canvas.stroke(&path, &pen);
    }
}

fn dot(canvas: &mut Canvas, at: (f32, f32), r: f32, color: ColorU8) {
    if let Some(c) = circle_path(at, r) {
        canvas.fill(&c, color);
    }
}

fn draw_ellipses(canvas: &mut Canvas, state: &SmootherView, view: &ViewTransform) {
    let pal = canvas.palette();
    let k = state.ellipse_sigma;
    let pairs = state
        .estimate
        .iter()
        .map(|p| p.position)
        .zip(&state.pose_covariances)
        .map(|(p, c)| (p, c, pal.estimate))
        .chain(
            state
                .landmarks
                .iter()
                .copied()
                .zip(&state.landmark_covariances)
                .map(|(p, c)| (p, c, pal.landmark)),
        );
    for (center, cov, color) in pairs {
        let Some(cov) = cov.and_then(Covariance2::new) else {
            continue;
        };
        if let Some(path) = ellipse_path(view, center, &cov, k, 1.5) {
            canvas.fill(&path, with_opacity(color, 0.07));
            canvas.stroke(&path, &Pen::new(with_opacity(color, 0.55), 0.8));
        }
    }
}

/// Drawing order: many thin sightings first, then odometry, loop closures,
/// priors, false closures; within a kind, calm before tense so the alarming
/// springs end on top.
fn spring_order(state: &SmootherView) -> Vec<usize> {
    let rank = |k: SpringKind| match k {
        SpringKind::Sighting => 0,
        SpringKind::Odometry => 1,
        SpringKind::LoopClosure => 2,
        SpringKind::Prior => 3,
        SpringKind::FalseClosure => 4,
    };
    let mut order: Vec<usize> = (0..state.springs.len())
        .filter(|&i| {
            let s = &state.springs[i];
            drawable(s) && (state.layers.sightings || s.kind != SpringKind::Sighting)
        })
        .collect();
    let key = |i: usize| {
        let s = &state.springs[i];
        let e = if s.e.is_nan() {
            f64::INFINITY
        } else {
            s.e.abs()
        };
        (rank(s.kind), e)
    };
    sort_indices_by(&mut order, &mut |a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1)).then(a.cmp(&b))
    });
    order
}

/// A calm sighting's opacity: the more sightings, the quieter each one, so
/// 176 of them read as a web and not as a wall (0.45 for ten, 0.3 for the
/// Apartment's 176, never below 0.22).
fn sighting_opacity(n: usize) -> f32 {
    (4.0 / (n.max(1) as f32).sqrt()).clamp(0.22, 0.45)
}

/// Opacity for a spring: sightings recede, gaining up to 60% more as they
/// tense to 3σ; a robust kernel's down-weighting fades any spring towards
/// 30%.
fn spring_opacity(s: &Spring, quiet: f32) -> f32 {
    let e = if s.e.is_nan() { 5.0 } else { s.e.abs() };
    let base = match s.kind {
        SpringKind::Sighting => quiet * (1.0 + 0.6 * ((e - 1.0) / 2.0).clamp(0.0, 1.0) as f32),
        _ => 1.0,
    };
    let w = if s.weight.is_finite() {
        s.weight.clamp(0.0, 1.0)
    } else {
        1.0
    };
    base * (0.3 + 0.7 * w as f32)
}

pub(crate) fn spring_width(s: &Spring) -> f32 {
    let w = residual_width(s.e);
    match s.kind {
        SpringKind::Sighting => 0.6 * w,
        _ => w,
    }
}

/// A plain spring's capsule `(a, b, width, color)`, as [`draw_spring`]
/// draws it unhovered; `None` for a prior's ring, the false closure, or
/// ends that are not finite (which `draw_spring` handles).
fn plain_capsule(pal: &Palette, s: &Spring, view: &ViewTransform, quiet: f32) -> Option<Segment> {
    if matches!(s.kind, SpringKind::Prior | SpringKind::FalseClosure) {
        return None;
    }
    let (a, b) = (view.to_css(s.from), view.to_css(s.to));
    if ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    let color = with_opacity(pal.residual(s.e), spring_opacity(s, quiet));
    Some((a, b, spring_width(s), color))
}

fn draw_spring(canvas: &mut Canvas, s: &Spring, view: &ViewTransform, quiet: f32, hovered: bool) {
    let pal = canvas.palette();
    let color = with_opacity(
        pal.residual(s.e),
        if hovered {
            1.0
        } else {
            spring_opacity(s, quiet)
        },
    );
    let width = spring_width(s) + if hovered { 1.0 } else { 0.0 };
    let (a, b) = (view.to_css(s.from), view.to_css(s.to));
    if s.kind == SpringKind::Prior {
        if let Some(ring) = circle_path(a, PRIOR_RING) {
            if hovered {
                canvas.stroke(&ring, &Pen::new(with_opacity(pal.text, 0.14), width + 6.0));
            }
            canvas.stroke(&ring, &Pen::new(color, width.min(1.6)));
        }
        return;
    }
    if ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return;
    }
    // Solid springs are capsules (Canvas::segment: a few hundred a frame,
    // many times faster than tiny-skia's stroke); the dashed one is stroked.
    if hovered {
        canvas.segment(a, b, width + 7.0, with_opacity(pal.text, 0.14));
    }
    if s.kind == SpringKind::FalseClosure {
        let halo = with_opacity(pal.false_closure, 0.16 * spring_opacity(s, quiet));
        canvas.segment(a, b, width + 7.0, halo);
        canvas.dashed_segment((a, b), width, (7.0, 4.0), color);
        for end in [a, b] {
            dot(canvas, end, 0.5 * width + 1.2, color);
        }
    } else {
        canvas.segment(a, b, width, color);
    }
}

fn draw_pose(canvas: &mut Canvas, p: &Pose, view: &ViewTransform) {
    let pal = canvas.palette();
    let at = view.to_css(p.position);
    let dir = view.heading_to_css(p.heading);
    if let Some(g) = pose_glyph_points(at, dir, GLYPH) {
        canvas.outlined_polygon(&g, pal.estimate, pal.halo, 1.0);
    }
}

/// A "1 m"-style bar, 1, 2 or 5 × 10ⁿ metres long, about 70 CSS px.
fn draw_scale_bar(canvas: &mut Canvas, lay: &SmootherLayout) {
    let pal = canvas.palette();
    let scale = lay.view.scale();
    let target = 70.0 / scale;
    if !(target.is_finite() && target > 0.0) {
        return;
    }
    let decade = libm::pow(10.0, libm::floor(libm::log10(target)));
    let metres = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .rfind(|m| m * scale <= 110.0)
        .unwrap_or(decade);
    let len = (metres * scale) as f32;
    // Under the content's lower-left corner, inside the map.
    let x = lay.content.x.max(lay.map.x + 12.0);
    let y = (lay.content.bottom() + 22.0).min(lay.map.bottom() - 10.0);
    let pen = Pen::new(pal.text_muted, 1.2).with_cap(tiny_skia::LineCap::Butt);
    let mut pb = tiny_skia::PathBuilder::new();
    pb.move_to(x, y - 3.5);
    pb.line_to(x, y);
    pb.line_to(x + len, y);
    pb.line_to(x + len, y - 3.5);
    if let Some(p) = pb.finish() {
        canvas.stroke(&p, &pen);
    }
    let label = if metres >= 1.0 {
        format!("{} m", metres as i64)
    } else {
        format!("{} cm", (metres * 100.0).round() as i64)
    };
    let style = TextStyle::new(12.0)
        .color(pal.text_muted)
        .align(Align::Center)
        .baseline(Baseline::Alphabetic);
    draw_text(canvas, &label, (x + 0.5 * len, y - 5.0), &style);
}
