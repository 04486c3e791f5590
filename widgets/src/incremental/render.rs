//! `render_incremental`: the figure as a pure function of its state — the
//! map, the Bayes tree and the time trace.

use springs_solver::{FactorModel, Key};
use tiny_skia::Pixmap;

use super::tree::layout_tree;
use super::IncrementalFigure;
use crate::canvas::{
    circle_path, diamond, draw_text, ellipse_path, line_path, okabe_ito, polyline_path, pose_glyph,
    rect_path, Align, Area, Baseline, Bounds, Canvas, Covariance2, Dpr, Pen, TextStyle,
    ViewTransform,
};
use crate::format;

/// Below this CSS width the panels stack.
const STACK_BELOW: f32 = 640.0;

/// The three panels, CSS px.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Panels {
    pub map: Area,
    pub tree: Area,
    pub trace: Area,
}

/// Map left, tree and trace stacked on the right; all three stacked on a
/// narrow canvas. Each panel leaves 18 px on top for its title.
pub(crate) fn panels(width_px: u32, height_px: u32, dpr: f32) -> Panels {
    let d = Dpr::clamped(dpr).get();
    let (w, h) = (width_px as f32 / d, height_px as f32 / d);
    let title = 18.0;
    let pad = 8.0;
    if w >= STACK_BELOW {
        let left = 0.5 * w;
        let tree_h = 0.62 * h;
        Panels {
            map: Area::new(pad, title, left - 2.0 * pad, h - title - pad),
            tree: Area::new(
                left + pad,
                title + 4.0,
                w - left - 2.0 * pad,
                tree_h - title - 12.0,
            ),
            trace: Area::new(
                left + pad + 34.0,
                tree_h + title,
                w - left - 2.0 * pad - 34.0,
                h - tree_h - title - 24.0,
            ),
        }
    } else {
        let (a, b) = (0.45 * h, 0.75 * h);
        Panels {
            map: Area::new(pad, title, w - 2.0 * pad, a - title - pad),
            tree: Area::new(pad, a + title + 4.0, w - 2.0 * pad, b - a - title - 12.0),
            trace: Area::new(
                pad + 34.0,
                b + title,
                w - 2.0 * pad - 34.0,
                h - b - title - 24.0,
            ),
        }
    }
}

/// Renders the figure on a `width_px × height_px` device-pixel pixmap at
/// `dpr`. Never panics: sizes are clamped to `1..=4096` device pixels a
/// side and `dpr` to `[0.25, 8]`.
pub fn render_incremental(
    fig: &IncrementalFigure,
    width_px: u32,
    height_px: u32,
    dpr: f32,
) -> Pixmap {
    let dpr = Dpr::clamped(dpr);
    let p = panels(width_px, height_px, dpr.get());
    let mut canvas = Canvas::themed(width_px, height_px, dpr, fig.theme());
    let title = TextStyle::new(12.0).color(canvas.palette().text);
    draw_text(
        &mut canvas,
        "Map: the estimate so far",
        (p.map.x, 13.0),
        &title,
    );
    draw_text(
        &mut canvas,
        "Bayes tree (root on top; lit: re-eliminated this step)",
        (p.tree.x, p.tree.y - 8.0),
        &title,
    );
    draw_text(
        &mut canvas,
        "Time per step: incremental vs batch",
        (p.trace.x - 34.0, p.trace.y - 6.0),
        &title,
    );
    draw_map(&mut canvas, fig, p.map);
    draw_tree(&mut canvas, fig, width_px, height_px, dpr.get());
    draw_trace(&mut canvas, fig, p.trace);
    canvas.into_pixmap()
}

fn point(v: &springs_solver::Values, key: Key) -> Option<[f64; 2]> {
    match key {
        Key::Pose(i) => v.poses.get(i).map(|x| [x.x(), x.y()]),
        Key::Landmark(i) => v.landmarks.get(i).map(|m| [m.x, m.y]),
        Key::Scalar(_) => None,
    }
}

fn draw_map(canvas: &mut Canvas, fig: &IncrementalFigure, area: Area) {
    let pal = canvas.palette();
    let world = Bounds::from_points(fig.walls.iter().flatten().copied())
        .or_else(|| Bounds::new([-1.0, -1.0], [1.0, 1.0]))
        .map(|b| b.padded(0.6));
    let Some(world) = world else { return };
    let view = ViewTransform::fit(world, area, 4.0);
    // Walls and springs are round-capped lines: capsules, in one batch
    // each (Canvas::segments), many times faster than tiny-skia's strokes
    // for the drive's hundreds of thin springs.
    canvas.segments(
        fig.walls
            .iter()
            .map(|&[a, b]| (view.to_css(a), view.to_css(b), 3.0, pal.wall)),
    );
    let isam = fig.drive().smoother();
    let estimate = isam.estimate();
    let thin = (pal.spring_calm, 1.0);
    let sighting = (crate::canvas::with_opacity(pal.landmark, 0.25), 0.75);
    let closure = (okabe_ito::ORANGE, 1.6);
    let mut springs = Vec::new();
    for f in isam.factors() {
        let keys = f.keys();
        let (Some(a), Some(b)) = (
            keys.first().and_then(|&k| point(&estimate, k)),
            keys.get(1).and_then(|&k| point(&estimate, k)),
        ) else {
            continue;
        };
        let (color, width) = match (&f.model, keys[1]) {
            (FactorModel::Between(bf), _) => {
                let (i, j) = bf.poses();
                if i.abs_diff(j) == 1 {
                    thin
                } else {
                    closure
                }
            }
            (_, Key::Landmark(_)) => sighting,
            _ => thin,
        };
        springs.push((view.to_css(a), view.to_css(b), width, color));
    }
    canvas.segments(springs);
    for (i, m) in estimate.landmarks.iter().enumerate() {
        if isam.contains(Key::Landmark(i)) {
            if let Some(path) = diamond(view.to_css([m.x, m.y]), 3.5) {
                canvas.fill(&path, pal.landmark);
            }
        }
    }
    let poses = fig.estimate_poses();
    for x in &poses {
        let at = view.to_css([x.x(), x.y()]);
        if let Some(path) = pose_glyph(at, view.heading_to_css(x.theta()), 7.0) {
            canvas.fill(&path, pal.estimate);
        }
    }
    if let Some((x, cov)) = fig.newest {
        let at = [x.x(), x.y()];
        if let Some(path) =
            Covariance2::new(cov).and_then(|c| ellipse_path(&view, at, &c, 3.0, 3.0))
        {
            canvas.stroke(&path, &Pen::new(okabe_ito::VERMILLION, 1.4));
        }
        if let Some(path) = circle_path(view.to_css(at), 4.5) {
            canvas.fill(&path, okabe_ito::VERMILLION);
        }
    }
    if poses.is_empty() {
        let style = TextStyle::new(13.0)
            .color(pal.text_muted)
            .align(Align::Center)
            .baseline(Baseline::Middle);
        let c = (area.x + 0.5 * area.w, area.y + 0.5 * area.h);
        draw_text(canvas, "Press Play or Step to start the drive", c, &style);
    }
}

fn draw_tree(
    canvas: &mut Canvas,
    fig: &IncrementalFigure,
    width_px: u32,
    height_px: u32,
    dpr: f32,
) {
    let pal = canvas.palette();
    let boxes = layout_tree(fig, width_px, height_px, dpr);
    let edge = Pen::new(pal.rule, 0.8);
    for b in &boxes {
        if let Some((px, py)) = b.parent {
            if let Some(path) = line_path((b.x + 0.5 * b.w, b.y), (px, py)) {
                canvas.stroke(&path, &edge);
            }
        }
    }
    let lit = okabe_ito::VERMILLION;
    let calm = crate::canvas::with_opacity(okabe_ito::SKY_BLUE, 0.55);
    for b in &boxes {
        let area = Area::new(b.x, b.y, b.w, b.h);
        canvas.fill_rect(area, if b.lit { lit } else { calm });
        if fig.hovered == Some(b.id) {
            if let Some(path) = rect_path(area.inset(-2.0)) {
                canvas.stroke(&path, &Pen::new(pal.text, 1.5));
            }
        }
    }
    if let Some(b) = boxes.iter().find(|b| b.parent.is_none()) {
        let style = TextStyle::new(12.0)
            .color(pal.text_muted)
            .baseline(Baseline::Middle);
        let label = format!("root: {} variables", b.frontals);
        draw_text(canvas, &label, (b.x + b.w + 6.0, b.y + 0.5 * b.h), &style);
    }
}

fn draw_trace(canvas: &mut Canvas, fig: &IncrementalFigure, area: Area) {
    let pal = canvas.palette();
    if area.w < 10.0 || area.h < 10.0 {
        return;
    }
    let axis = Pen::new(pal.rule, 1.0);
    if let Some(path) = polyline_path([
        (area.x, area.y),
        (area.x, area.bottom()),
        (area.right(), area.bottom()),
    ]) {
        canvas.stroke(&path, &axis);
    }
    let history = fig.history();
    let top = history
        .iter()
        .flat_map(|r| [r.ms_step, r.ms_batch])
        .filter(|t| t.is_finite())
        .fold(0.0f64, f64::max);
    let scale_max = if top > 0.0 { top * 1.1 } else { 1.0 };
    let muted = TextStyle::new(12.0)
        .color(pal.text_muted)
        .align(Align::Right)
        .baseline(Baseline::Middle);
    // The scale's top inside the plot, right of the axis: the margin left
    // of it holds "0", not "924 µs".
    let inside = muted.align(Align::Left).baseline(Baseline::Top);
    draw_text(
        canvas,
        &format::millis(scale_max),
        (area.x + 4.0, area.y + 2.0),
        &inside,
    );
    draw_text(canvas, "0", (area.x - 4.0, area.bottom()), &muted);
    let n = fig.steps().max(2);
    let x_of = |k: usize| area.x + area.w * k as f32 / (n - 1) as f32;
    let y_of = |t: f64| area.bottom() - area.h * (t / scale_max) as f32;
    let series = [
        (okabe_ito::BLUE, "incremental", true),
        (okabe_ito::ORANGE, "batch re-solve", false),
    ];
    for (i, (color, name, step)) in series.into_iter().enumerate() {
        let points = history.iter().enumerate().filter_map(|(k, r)| {
            let t = if step { r.ms_step } else { r.ms_batch };
            t.is_finite().then(|| (x_of(k), y_of(t)))
        });
        if let Some(path) = polyline_path(points) {
            canvas.stroke(&path, &Pen::new(color, 1.5));
        }
        let style = TextStyle::new(12.0).color(color);
        draw_text(
            canvas,
            name,
            (area.x + 8.0 + 90.0 * i as f32, area.bottom() + 14.0),
            &style,
        );
    }
}
