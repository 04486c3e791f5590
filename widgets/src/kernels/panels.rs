//! The three kernel panels: ρ(e), the influence ρ′(e) and the weight
//! w(e) = ρ′(e)/e of every shown kernel ([`draw_panels`]), and over them
//! the e-marker with each curve's value at it ([`draw_markers`], the only
//! part that follows the marker's drag).

use tiny_skia::LineCap;

use crate::canvas::{
    circle_path, draw_outlined, draw_text, line_path, polyline_path, Align, Area, Baseline, Canvas,
    Pen, TextStyle,
};

use super::axes::{nice_step, AxisMap};
use super::layout::{KernelsLayout, Panel, Quantity};
use super::style;
use super::view::{Axis, KernelsView, PlotKernel, E_MIN_LOG};

pub(crate) const TITLE: f32 = 12.0;
pub(crate) const TICK: f32 = 12.0;

/// The value of `quantity` for `kernel` at `e`.
pub(crate) fn value(state: &KernelsView, kernel: PlotKernel, quantity: Quantity, e: f64) -> f64 {
    let k = state.kernel(kernel);
    match quantity {
        Quantity::Rho => k.rho(e),
        Quantity::Influence => k.influence(e),
        Quantity::Weight => k.weight(e),
    }
}

/// The value axis of a panel, fitted to the shown curves.
pub(crate) fn value_axis(state: &KernelsView, panel: &Panel) -> AxisMap {
    let (a, b) = (panel.plot.bottom(), panel.plot.y);
    let shown = state.shown();
    let es = panel.x.samples(160);
    let sup = |kernels: &[PlotKernel]| -> f64 {
        kernels
            .iter()
            .flat_map(|&k| es.iter().map(move |&e| (k, e)))
            .map(|(k, e)| value(state, k, panel.quantity, e))
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
    };
    match state.axis() {
        Axis::Linear => {
            let top = match panel.quantity {
                Quantity::Weight => return AxisMap::new(0.0, 1.05, false, a, b),
                Quantity::Rho => {
                    // The redescending curves decide; the convex ones leave
                    // through the top.
                    let bounded: Vec<PlotKernel> = shown
                        .iter()
                        .copied()
                        .filter(|k| state.kernel(*k).is_redescending())
                        .collect();
                    let huber: Vec<PlotKernel> = shown
                        .iter()
                        .copied()
                        .filter(|k| *k == PlotKernel::Huber)
                        .collect();
                    if !bounded.is_empty() {
                        1.25 * sup(&bounded)
                    } else if !huber.is_empty() {
                        1.1 * sup(&huber)
                    } else {
                        1.05 * sup(&shown)
                    }
                }
                Quantity::Influence => {
                    let robust: Vec<PlotKernel> = shown
                        .iter()
                        .copied()
                        .filter(|k| *k != PlotKernel::L2)
                        .collect();
                    if robust.is_empty() {
                        1.05 * sup(&shown)
                    } else {
                        1.3 * sup(&robust)
                    }
                }
            };
            let top = if top.is_finite() && top > 0.0 {
                top
            } else {
                1.0
            };
            let step = nice_step(top / 4.0);
            AxisMap::new(0.0, libm::ceil(top / step - 1e-9) * step, false, a, b)
        }
        Axis::Log => {
            let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
            for &k in &shown {
                for &e in &es {
                    let v = value(state, k, panel.quantity, e);
                    if v.is_finite() && v > 0.0 {
                        lo = lo.min(v);
                        hi = hi.max(v);
                    }
                }
            }
            if !(lo.is_finite() && hi > 0.0) {
                return AxisMap::new(1e-3, 1.0, true, a, b);
            }
            let mut top = libm::ceil(libm::log10(hi) - 1e-9);
            if top - libm::log10(hi) < 0.1 {
                top += 0.15;
            }
            let bottom = libm::floor(libm::log10(lo)).max(top - 9.0);
            AxisMap::new(libm::pow(10.0, bottom), libm::pow(10.0, top), true, a, b)
        }
    }
}

/// Each panel's title, axes and curves: everything but the marker.
pub(crate) fn draw_panels(canvas: &mut Canvas, state: &KernelsView, lay: &KernelsLayout) {
    for panel in &lay.panels {
        draw_panel(canvas, state, panel);
    }
}

/// Each panel's e-marker, over its curves.
pub(crate) fn draw_markers(canvas: &mut Canvas, state: &KernelsView, lay: &KernelsLayout) {
    for panel in &lay.panels {
        if panel.plot.w < 10.0 || panel.plot.h < 10.0 {
            continue;
        }
        draw_marker(canvas, state, panel, &value_axis(state, panel));
    }
}

fn title(q: Quantity) -> &'static str {
    match q {
        Quantity::Rho => "cost ρ($e$)",
        Quantity::Influence => "influence ρ′($e$)",
        Quantity::Weight => "weight $w$($e$) = ρ′($e$)/$e$",
    }
}

fn draw_panel(canvas: &mut Canvas, state: &KernelsView, panel: &Panel) {
    let pal = canvas.palette();
    let plot = panel.plot;
    draw_text(
        canvas,
        title(panel.quantity),
        (panel.area.x, panel.area.y + 2.0),
        &TextStyle::new(TITLE).baseline(Baseline::Top),
    );
    if plot.w < 10.0 || plot.h < 10.0 {
        return;
    }
    let y = value_axis(state, panel);
    draw_axes(canvas, plot, &panel.x, Some(&y), "$e$ (σ)");

    // Curves: one sample per CSS pixel, clipped to the plot.
    let n = ((plot.w * canvas.dpr().get()) as usize).clamp(40, 2400);
    let es = panel.x.samples(n);
    // Draw the reference (L2) first, the kernel of the lesson (GM) last.
    for k in PlotKernel::ALL {
        if !state.is_shown(k) {
            continue;
        }
        let pts: Vec<(f32, f32)> = es
            .iter()
            .map(|&e| (panel.x.px(e), y.px(value(state, k, panel.quantity, e))))
            .collect();
        for piece in clip_y(&pts, plot.y, plot.bottom()) {
            if let Some(path) = polyline_path(piece) {
                canvas.stroke(&path, &style::pen(pal, k, 1.0));
            }
        }
    }
    // While GNC runs, its surrogate at the frame's μ, over everything.
    if let Some(kernel) = gnc_surrogate(state) {
        let pts: Vec<(f32, f32)> = es
            .iter()
            .map(|&e| {
                let v = match panel.quantity {
                    Quantity::Rho => kernel.rho(e),
                    Quantity::Influence => kernel.influence(e),
                    Quantity::Weight => kernel.weight(e),
                };
                (panel.x.px(e), y.px(v))
            })
            .collect();
        for piece in clip_y(&pts, plot.y, plot.bottom()) {
            if let Some(path) = polyline_path(piece) {
                canvas.stroke(&path, &Pen::new(pal.halo, 4.0));
                canvas.stroke(&path, &style::surrogate_pen(pal, 1.8));
            }
        }
    }
}

/// The surrogate of the GNC frame shown, once μ is finite.
fn gnc_surrogate(state: &KernelsView) -> Option<springs_solver::Kernel> {
    let f = state.gnc()?;
    let stage = state.gnc_stages().into_iter().nth(f)?;
    stage.mu.map(|_| stage.kernel)
}

/// The e-marker: a dashed rule, its label, and a dot on every shown curve.
fn draw_marker(canvas: &mut Canvas, state: &KernelsView, panel: &Panel, y: &AxisMap) {
    let pal = canvas.palette();
    let plot = panel.plot;
    let e = if panel.x.is_log() {
        state.e().max(E_MIN_LOG)
    } else {
        state.e()
    };
    let x = panel.x.px(e);
    if !x.is_finite() {
        return;
    }
    let rule = Pen::new(pal.text_muted, 1.0).dashed(3.0, 3.0);
    if let Some(l) = line_path((x, plot.y), (x, plot.bottom())) {
        canvas.stroke(&l, &rule);
    }
    // The label sits between the title row and the plot, clear of both.
    let label = format!("$e$ = {}$σ$", crate::format::value(state.e()));
    let right_side = x < plot.x + 0.7 * plot.w;
    let style = TextStyle::new(TICK + 0.5)
        .color(pal.text)
        .align(if right_side {
            Align::Left
        } else {
            Align::Right
        })
        .halo(2.0);
    let lx = if right_side { x + 3.0 } else { x - 3.0 };
    draw_text(canvas, &label, (lx, plot.y - 3.0), &style);
    for k in state.shown() {
        let v = value(state, k, panel.quantity, state.e());
        let py = y.px(v);
        if !(py.is_finite() && py >= plot.y - 0.5 && py <= plot.bottom() + 0.5) {
            continue;
        }
        if let Some(c) = circle_path((x, py), 3.3) {
            draw_outlined(canvas, &c, style::color(pal, k), pal.halo, 1.2);
        }
    }
}

/// Left and bottom axes with ticks, light horizontal grid lines, tick
/// labels, and the x axis' name at its right end. `y = None` draws no
/// value axis (the location panel's scaled costs).
pub(crate) fn draw_axes(
    canvas: &mut Canvas,
    plot: Area,
    x: &AxisMap,
    y: Option<&AxisMap>,
    x_name: &str,
) {
    let pal = canvas.palette();
    let rule = Pen::new(pal.rule, 1.0).with_cap(LineCap::Butt);
    let grid = Pen::new(pal.wash, 1.0).with_cap(LineCap::Butt);
    let muted = TextStyle::new(TICK).color(pal.text_muted);
    let (x0, y0) = (plot.x.round() - 0.5, plot.bottom().round() + 0.5);
    if let Some(y) = y {
        for t in y.ticks() {
            let py = t.px.round() + 0.5;
            if py < plot.y - 1.0 || py > plot.bottom() + 1.0 {
                continue;
            }
            let major = t.label.is_some();
            if major && py < y0 - 1.0 {
                if let Some(l) = line_path((x0, py), (plot.right(), py)) {
                    canvas.stroke(&l, &grid);
                }
            }
            let len = if major { 3.5 } else { 2.0 };
            if let Some(l) = line_path((x0 - len, py), (x0, py)) {
                canvas.stroke(&l, &rule);
            }
            if let Some(label) = t.label {
                let s = muted.align(Align::Right).baseline(Baseline::Middle);
                draw_text(canvas, &label, (x0 - 5.0, py), &s);
            }
        }
    }
    for t in x.ticks() {
        let px = t.px.round() + 0.5;
        if px < plot.x - 1.0 || px > plot.right() + 1.0 {
            continue;
        }
        let major = t.label.is_some();
        let len = if major { 3.5 } else { 2.0 };
        if let Some(l) = line_path((px, y0), (px, y0 + len)) {
            canvas.stroke(&l, &rule);
        }
        if let Some(label) = t.label {
            let s = muted.align(Align::Center).baseline(Baseline::Top);
            draw_text(canvas, &label, (px, y0 + 6.0), &s);
        }
    }
    let axes = if y.is_some() {
        polyline_path([(x0, plot.y), (x0, y0), (plot.right(), y0)])
    } else {
        line_path((plot.x, y0), (plot.right(), y0))
    };
    if let Some(a) = axes {
        canvas.stroke(&a, &rule);
    }
    let s = muted.align(Align::Right).baseline(Baseline::Top);
    draw_text(canvas, x_name, (plot.right(), y0 + 19.0), &s);
}

/// Splits a polyline into the pieces within `top ≤ y ≤ bottom`, cutting
/// each crossing segment where it meets the bound. Non-finite points break
/// the line.
pub(crate) fn clip_y(points: &[(f32, f32)], top: f32, bottom: f32) -> Vec<Vec<(f32, f32)>> {
    let mut out: Vec<Vec<(f32, f32)>> = Vec::new();
    let mut current: Vec<(f32, f32)> = Vec::new();
    let inside = |p: (f32, f32)| p.1 >= top && p.1 <= bottom;
    let finite = |p: (f32, f32)| p.0.is_finite() && p.1.is_finite();
    let flush = |current: &mut Vec<(f32, f32)>, out: &mut Vec<Vec<(f32, f32)>>| {
        if current.len() >= 2 {
            out.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if !(finite(a) && finite(b)) {
            flush(&mut current, &mut out);
            continue;
        }
        // Parametric clip of a→b to the band.
        let (mut t0, mut t1) = (0.0f32, 1.0f32);
        let dy = b.1 - a.1;
        let mut visible = true;
        for (bound, keep_above) in [(top, true), (bottom, false)] {
            // keep y ≥ top, y ≤ bottom.
            let f = |y: f32| if keep_above { y - bound } else { bound - y };
            let (fa, fb) = (f(a.1), f(b.1));
            if fa < 0.0 && fb < 0.0 {
                visible = false;
            } else if fa < 0.0 {
                t0 = t0.max(fa / (fa - fb));
            } else if fb < 0.0 {
                t1 = t1.min(fa / (fa - fb));
            }
        }
        if !visible || t0 > t1 {
            flush(&mut current, &mut out);
            continue;
        }
        let at = |t: f32| (a.0 + (b.0 - a.0) * t, a.1 + dy * t);
        let (p, q) = (at(t0), at(t1));
        if current.is_empty() || t0 > 0.0 {
            flush(&mut current, &mut out);
            current.push(p);
        }
        current.push(q);
        if t1 < 1.0 || !inside(b) {
            flush(&mut current, &mut out);
        }
    }
    flush(&mut current, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_cuts_at_the_bounds() {
        let pts = [
            (0.0, 50.0),
            (10.0, 50.0),
            (20.0, -50.0),
            (30.0, -50.0),
            (40.0, 50.0),
        ];
        let pieces = clip_y(&pts, 0.0, 100.0);
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0], vec![(0.0, 50.0), (10.0, 50.0), (15.0, 0.0)]);
        assert_eq!(pieces[1], vec![(35.0, 0.0), (40.0, 50.0)]);
        let broken = clip_y(&[(0.0, 1.0), (f32::NAN, 2.0), (2.0, 3.0)], 0.0, 10.0);
        assert!(broken.is_empty());
    }
}
