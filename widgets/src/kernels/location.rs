//! The price of redescending: the 1-D location problem's total cost over
//! the estimate for every shown kernel, IRLS from the dragged start, and
//! GNC's annealing when it runs.
//!
//! Each curve is scaled to its own range over the window (the costs differ
//! by orders of magnitude; what matters is where their minima are).

use crate::canvas::{
    circle_path, diamond, draw_outlined, draw_text, line_path, mix, polygon_path, polyline_path,
    text_width, with_opacity, Align, Area, Baseline, Canvas, Pen, TextStyle,
};

use super::axes::AxisMap;
use super::layout::KernelsLayout;
use super::panels::{clip_y, draw_axes, TICK, TITLE};
use crate::format;
use springs_solver::kernels::{GncStage, Kernel, Location};

use super::style;
use super::view::{KernelsView, PlotKernel};

/// A cost curve scaled to `[0, 1]` over the window and mapped into the plot.
struct Scaled {
    lo: f64,
    hi: f64,
    top: f32,
    bottom: f32,
}

impl Scaled {
    fn new(problem: &Location, kernel: &Kernel, xs: &[f64], plot: Area) -> Scaled {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &x in xs {
            let c = problem.cost(kernel, x);
            if c.is_finite() {
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
        Scaled {
            lo,
            hi,
            top: plot.y + 0.1 * plot.h,
            bottom: plot.bottom() - 0.06 * plot.h,
        }
    }

    fn y(&self, cost: f64) -> f32 {
        let span = self.hi - self.lo;
        let t = if span > 0.0 && span.is_finite() {
            ((cost - self.lo) / span).clamp(-0.2, 1.2)
        } else {
            0.5
        };
        self.bottom - (self.bottom - self.top) * t as f32
    }
}

pub(crate) fn draw_location(canvas: &mut Canvas, state: &KernelsView, lay: &KernelsLayout) {
    let pal = canvas.palette();
    let area = lay.location;
    let plot = lay.location_plot;
    let estimate = format!("estimate $x̂$ = {}", format::value(state.estimate()));
    let est_w = text_width(&estimate, TITLE);
    // The longest title that fits beside the estimate.
    let title = [
        "the price of redescending: total cost $C$($x$) = Σᵢ ρ($x$ − $z$ᵢ)",
        "total cost $C$($x$) = Σᵢ ρ($x$ − $z$ᵢ)",
        "total cost $C$($x$)",
    ]
    .into_iter()
    .find(|t| text_width(t, TITLE) + est_w + 16.0 <= area.w)
    .unwrap_or("");
    let top = TextStyle::new(TITLE).baseline(Baseline::Top);
    draw_text(canvas, title, (area.x, area.y + 2.0), &top);
    draw_text(
        canvas,
        &estimate,
        (area.right(), area.y + 2.0),
        &top.align(Align::Right),
    );
    if plot.w < 20.0 || plot.h < 20.0 {
        return;
    }
    draw_axes(canvas, plot, &lay.lx, None, "estimate $x$ (σ)");

    let problem = state.location();
    let n = ((plot.w * canvas.dpr().get()) as usize).clamp(60, 3200);
    let xs = lay.lx.samples(n);
    let gnc = state.gnc().and_then(|f| {
        let stages = state.gnc_stages();
        stages.get(f).cloned().map(|stage| (f, stage, stages))
    });
    let fade = if gnc.is_some() { 0.28 } else { 1.0 };
    if gnc.is_none() {
        let note =
            "each curve scaled to its own range; dots: IRLS from the start, ringed where it stops";
        let s = TextStyle::new(TICK)
            .color(pal.text_muted)
            .baseline(Baseline::Top);
        if text_width(note, TICK) <= area.w {
            draw_text(canvas, note, (area.x, area.y + 20.0), &s);
        } else {
            draw_text(
                canvas,
                "each curve scaled to its own range",
                (area.x, area.y + 20.0),
                &s,
            );
        }
    }

    for k in PlotKernel::ALL {
        if !state.is_shown(k) {
            continue;
        }
        let kernel = state.kernel(k);
        let scaled = Scaled::new(&problem, &kernel, &xs, plot);
        let pts: Vec<(f32, f32)> = xs
            .iter()
            .map(|&x| (lay.lx.px(x), scaled.y(problem.cost(&kernel, x))))
            .collect();
        for piece in clip_y(&pts, plot.y, plot.bottom()) {
            if let Some(p) = polyline_path(piece) {
                canvas.stroke(&p, &style::pen(pal, k, fade));
            }
        }
        if gnc.is_none() {
            draw_irls(canvas, state, k, &problem, &scaled, &lay.lx);
        }
    }

    draw_start(canvas, state, &lay.lx, plot);
    match &gnc {
        Some((index, f, stages)) => {
            draw_gnc(canvas, &problem, *index, f, stages, &xs, &lay.lx, plot);
            draw_gnc_status(canvas, *index, f, stages.len(), area);
        }
        None => draw_observations(canvas, &problem, None, &lay.lx, plot),
    }
}

/// IRLS iterates as dots on the kernel's curve, the last one ringed.
fn draw_irls(
    canvas: &mut Canvas,
    state: &KernelsView,
    k: PlotKernel,
    problem: &Location,
    scaled: &Scaled,
    lx: &AxisMap,
) {
    let pal = canvas.palette();
    let kernel = state.kernel(k);
    let path = state.irls_path(k);
    let color = style::color(pal, k);
    let at = |x: f64| (lx.px(x), scaled.y(problem.cost(&kernel, x)));
    for &x in path.iter().take(path.len().saturating_sub(1)) {
        if let Some(c) = circle_path(at(x), 2.4) {
            draw_outlined(canvas, &c, color, pal.halo, 0.9);
        }
    }
    if let Some(&x) = path.last() {
        if let Some(c) = circle_path(at(x), 5.0) {
            canvas.stroke(&c, &Pen::new(pal.halo, 3.6));
            canvas.stroke(&c, &Pen::new(color, 1.8));
        }
    }
}

/// The start: a dotted rule up through the curves and a handle on the axis.
fn draw_start(canvas: &mut Canvas, state: &KernelsView, lx: &AxisMap, plot: Area) {
    let pal = canvas.palette();
    let x = lx.px(state.start());
    if !x.is_finite() {
        return;
    }
    let y0 = plot.bottom().round() + 0.5;
    let ink = pal.text;
    if let Some(l) = line_path((x, plot.y + 14.0), (x, y0)) {
        canvas.stroke(&l, &Pen::new(with_opacity(ink, 0.55), 1.0).dashed(1.5, 2.5));
    }
    // A downward wedge resting on the axis, clear of the tick labels.
    if let Some(tri) = polygon_path(&[(x, y0 - 0.5), (x - 5.0, y0 - 9.5), (x + 5.0, y0 - 9.5)]) {
        draw_outlined(canvas, &tri, ink, pal.halo, 1.0);
    }
    let s = TextStyle::new(TICK + 0.5)
        .color(ink)
        .align(Align::Center)
        .baseline(Baseline::Alphabetic)
        .halo(2.5);
    draw_text(canvas, "start", (x, plot.y + 11.0), &s);
}

/// Inliers as dots on the axis and the outlier as a diamond; with GNC
/// weights, each sized and faded by its weight.
fn draw_observations(
    canvas: &mut Canvas,
    problem: &Location,
    weights: Option<&[f64]>,
    lx: &AxisMap,
    plot: Area,
) {
    let pal = canvas.palette();
    let y0 = plot.bottom().round() + 0.5;
    let points = problem.points();
    let last = points.len().saturating_sub(1);
    for (i, &z) in points.iter().enumerate() {
        let w = weights
            .and_then(|w| w.get(i).copied())
            .filter(|w| w.is_finite())
            .map_or(1.0, |w| w.clamp(0.0, 1.0)) as f32;
        let at = (lx.px(z), y0);
        if i == last {
            let c = mix(pal.background, pal.hue.vermillion, 0.25 + 0.75 * w);
            if let Some(d) = diamond(at, 6.0) {
                draw_outlined(canvas, &d, c, pal.halo, 1.2);
                if w < 0.5 {
                    canvas.stroke(&d, &Pen::new(pal.hue.vermillion, 1.0));
                }
            }
            let s = TextStyle::new(TICK + 0.5)
                .color(pal.spring_bad)
                .align(Align::Center)
                .baseline(Baseline::Alphabetic)
                .halo(2.5);
            draw_text(canvas, "outlier", (at.0, y0 - 10.0), &s);
        } else {
            let c = mix(pal.background, pal.sample, 0.3 + 0.7 * w);
            if let Some(d) = circle_path(at, 3.2) {
                draw_outlined(canvas, &d, c, pal.halo, 1.0);
            }
        }
    }
}

/// GNC's frame: the surrogate's scaled cost, the estimates so far along the
/// axis, the current one on the curve, μ, and the weights on the data.
#[allow(clippy::too_many_arguments)]
fn draw_gnc(
    canvas: &mut Canvas,
    problem: &Location,
    index: usize,
    stage: &GncStage,
    stages: &[GncStage],
    xs: &[f64],
    lx: &AxisMap,
    plot: Area,
) {
    let pal = canvas.palette();
    let scaled = Scaled::new(problem, &stage.kernel, xs, plot);
    let pts: Vec<(f32, f32)> = xs
        .iter()
        .map(|&x| (lx.px(x), scaled.y(problem.cost(&stage.kernel, x))))
        .collect();
    for piece in clip_y(&pts, plot.y, plot.bottom()) {
        if let Some(p) = polyline_path(piece) {
            canvas.stroke(&p, &Pen::new(pal.halo, 5.5));
            canvas.stroke(&p, &style::surrogate_pen(pal, 2.6));
        }
    }
    draw_observations(canvas, problem, Some(&stage.weights), lx, plot);
    // The trail: where the estimate stood after each frame so far.
    let y_trail = plot.bottom() - 9.0;
    for f in stages.iter().take(index) {
        if let Some(c) = circle_path((lx.px(f.estimate), y_trail), 1.8) {
            canvas.fill(&c, with_opacity(pal.surrogate, 0.55));
        }
    }
    let x = stage.estimate;
    let at = (lx.px(x), scaled.y(problem.cost(&stage.kernel, x)));
    if let Some(l) = line_path(at, (at.0, plot.bottom())) {
        canvas.stroke(
            &l,
            &Pen::new(with_opacity(pal.surrogate, 0.6), 1.0).dashed(3.0, 2.5),
        );
    }
    if let Some(c) = circle_path(at, 4.6) {
        draw_outlined(canvas, &c, pal.surrogate, pal.halo, 1.5);
    }
}

/// GNC's state on the panel's second title line.
fn draw_gnc_status(canvas: &mut Canvas, index: usize, stage: &GncStage, count: usize, panel: Area) {
    let pal = canvas.palette();
    let what = match stage.mu {
        None if index == 0 => "GNC: the start, under least squares".to_string(),
        None => "GNC: least squares (μ = ∞) — wherever it started".to_string(),
        Some(mu) if mu <= 1.0 => "GNC: μ = 1, Geman–McClure itself".to_string(),
        Some(mu) => format!("GNC: Geman–McClure surrogate at μ = {}", format::value(mu)),
    };
    let s = TextStyle::new(TICK + 0.5)
        .color(pal.surrogate)
        .baseline(Baseline::Top);
    // A swatch of the surrogate's line, as drawn in every panel.
    let mid = panel.y
        + 20.0
        + 0.5 * crate::canvas::Font::embedded().map_or(7.0, |f| f.cap_height(TICK + 0.5));
    if let Some(l) = line_path((panel.x, mid), (panel.x + 18.0, mid)) {
        canvas.stroke(&l, &style::surrogate_pen(pal, 2.4));
    }
    let at = (panel.x + 24.0, panel.y + 20.0);
    if let Some((x0, _, w, _)) = draw_text(canvas, &what, at, &s) {
        let step = format!("   frame {} of {}", index + 1, count);
        draw_text(canvas, &step, (x0 + w, at.1), &s.color(pal.text_muted));
    }
}
