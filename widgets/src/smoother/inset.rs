//! The inset: J per Levenberg–Marquardt trial on a log scale. Accepted
//! trials are blue dots joined by the path the cost actually took; a
//! rejected trial is a vermillion × reached by a dotted line from the point
//! it was tried from.

use crate::canvas::{
    circle_path, cross, draw_outlined, draw_text, line_path, polyline_path, text_width, Align,
    Area, Baseline, Canvas, Pen, TextStyle,
};

use super::{SmootherView, Trial};

const TITLE: f32 = 12.5;
const TICK: f32 = 12.0;
const INSET_TITLE: &str = "$J$ per LM trial";

pub(crate) fn draw_inset(canvas: &mut Canvas, state: &SmootherView, area: Area) {
    let pal = canvas.palette();
    draw_text(
        canvas,
        INSET_TITLE,
        (area.x, area.y + 1.0),
        &TextStyle::new(TITLE).baseline(Baseline::Top),
    );
    // (trial number, cost, accepted); trial 0 is the starting point.
    let mut points: Vec<(usize, f64, bool)> = Vec::new();
    if let Some(j0) = state.initial_cost {
        points.push((0, j0, true));
    }
    for (i, Trial { cost, accepted }) in state.trials.iter().enumerate() {
        points.push((i + 1, *cost, *accepted));
    }
    let plot = Area::new(area.x + 34.0, area.y + 24.0, area.w - 40.0, area.h - 60.0);
    let valid: Vec<f64> = points
        .iter()
        .map(|p| p.1)
        .filter(|c| c.is_finite() && *c > 0.0)
        .collect();
    if valid.is_empty() || plot.w < 20.0 || plot.h < 20.0 {
        let muted = TextStyle::new(TICK).color(pal.text_muted);
        draw_text(canvas, "no trials yet", (area.x, area.y + 34.0), &muted);
        return;
    }
    let lo_v = valid.iter().copied().fold(f64::INFINITY, f64::min);
    let hi_v = valid.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let lo = libm::floor(libm::log10(lo_v));
    let mut hi = libm::ceil(libm::log10(hi_v));
    if hi <= lo {
        hi = lo + 1.0;
    }
    let last_x = points.last().map_or(1, |p| p.0).max(1);
    let x_of = |n: usize| plot.x + 5.0 + (plot.w - 10.0) * n as f32 / last_x as f32;
    let y_of = |v: f64| {
        let t = (libm::log10(v) - lo) / (hi - lo);
        plot.bottom() - (t as f32) * plot.h
    };

    draw_axes(canvas, plot, lo, hi, last_x, &x_of);

    // Accepted path, and dotted attempts to each rejected trial.
    let held: Vec<(f32, f32)> = points
        .iter()
        .filter(|p| p.2 && p.1.is_finite() && p.1 > 0.0)
        .map(|p| (x_of(p.0), y_of(p.1)))
        .collect();
    if let Some(path) = polyline_path(held.iter().copied()) {
        canvas.stroke(&path, &Pen::new(pal.estimate, 1.3));
    }
    let reject = pal.hue.vermillion;
    let mut from: Option<(f32, f32)> = None;
    for &(n, cost, accepted) in &points {
        if !(cost.is_finite() && cost > 0.0) {
            continue;
        }
        let at = (x_of(n), y_of(cost));
        if accepted {
            from = Some(at);
        } else if let Some(f) = from {
            if let Some(l) = line_path(f, at) {
                canvas.stroke(&l, &Pen::new(reject, 1.0).dashed(1.5, 2.0));
            }
        }
    }
    for &(n, cost, accepted) in &points {
        if !(cost.is_finite() && cost > 0.0) {
            continue;
        }
        let at = (x_of(n), y_of(cost));
        if accepted {
            if let Some(c) = circle_path(at, 2.6) {
                draw_outlined(canvas, &c, pal.estimate, pal.halo, 1.0);
            }
        } else if let Some(x) = cross(at, 2.8) {
            canvas.stroke(&x, &Pen::new(pal.halo, 3.4));
            canvas.stroke(&x, &Pen::new(reject, 1.5));
        }
    }
    // The cost it ended on, in the title row.
    if let Some(&(_, cost, _)) = points.iter().rev().find(|p| p.2 && p.1.is_finite()) {
        let style = TextStyle::new(TICK + 0.5)
            .color(pal.text_muted)
            .align(Align::Right)
            .baseline(Baseline::Top);
        // "J₀ → J" when it fits beside the title, else the J it ended on.
        let room = area.w - text_width(INSET_TITLE, TITLE) - 10.0;
        let text = state
            .initial_cost
            .filter(|j| j.is_finite())
            .map(|j0| format!("{} → {}", format_cost(j0), format_cost(cost)))
            .filter(|t| text_width(t, style.size) <= room)
            .unwrap_or_else(|| format_cost(cost));
        if text_width(&text, style.size) <= room {
            draw_text(canvas, &text, (area.right(), area.y + 2.0), &style);
        }
    }

    draw_key(canvas, area, plot);
}

fn draw_axes(
    canvas: &mut Canvas,
    plot: Area,
    lo: f64,
    hi: f64,
    last_x: usize,
    x_of: &dyn Fn(usize) -> f32,
) {
    let pal = canvas.palette();
    let rule = Pen::new(pal.rule, 1.0).with_cap(tiny_skia::LineCap::Butt);
    let grid = Pen::new(pal.wash, 1.0).with_cap(tiny_skia::LineCap::Butt);
    let decades = (hi - lo) as i32;
    let every = if decades > 5 { 2 } else { 1 };
    let tick_style = TextStyle::new(TICK)
        .color(pal.text_muted)
        .align(Align::Right)
        .baseline(Baseline::Middle);
    for k in 0..=decades {
        let y = plot.bottom() - plot.h * k as f32 / decades as f32;
        let y = y.round() + 0.5;
        if k > 0 {
            if let Some(l) = line_path((plot.x, y), (plot.right(), y)) {
                canvas.stroke(&l, &grid);
            }
        }
        if let Some(t) = line_path((plot.x - 3.0, y), (plot.x, y)) {
            canvas.stroke(&t, &rule);
        }
        if k % every == 0 {
            let label = crate::format::decade(lo as i32 + k);
            draw_text(canvas, &label, (plot.x - 5.0, y), &tick_style);
        }
    }
    // Minor ticks at 2..9 × 10ⁿ, inside the axis.
    for k in 0..decades {
        for m in 2..=9 {
            let t = (f64::from(k) + libm::log10(f64::from(m))) / f64::from(decades);
            let y = plot.bottom() - plot.h * t as f32;
            if let Some(l) = line_path((plot.x, y), (plot.x + 2.0, y)) {
                canvas.stroke(&l, &rule);
            }
        }
    }
    let (x0, y0) = (plot.x.round() + 0.5, plot.bottom().round() + 0.5);
    if let Some(axes) = polyline_path([(x0, plot.y), (x0, y0), (plot.right(), y0)]) {
        canvas.stroke(&axes, &rule);
    }
    // The smallest 1-2-5 step whose labels do not touch.
    let per_trial = (x_of(last_x) - x_of(0)) / last_x as f32;
    let room = text_width(&last_x.to_string(), TICK) + 8.0;
    let step = [1, 2, 5]
        .into_iter()
        .cycle()
        .scan(1usize, |decade, m| {
            let s = m * *decade;
            if m == 5 {
                *decade *= 10;
            }
            Some(s)
        })
        .find(|&s| s as f32 * per_trial >= room || s >= last_x)
        .unwrap_or(1);
    let x_style = TextStyle::new(TICK)
        .color(pal.text_muted)
        .align(Align::Center)
        .baseline(Baseline::Top);
    for n in (0..=last_x).step_by(step) {
        let x = x_of(n);
        if let Some(t) = line_path((x, y0), (x, y0 + 3.0)) {
            canvas.stroke(&t, &rule);
        }
        draw_text(canvas, &n.to_string(), (x, y0 + 6.0), &x_style);
    }
}

fn draw_key(canvas: &mut Canvas, area: Area, plot: Area) {
    let pal = canvas.palette();
    let y = plot.bottom() + 30.0;
    if y > area.bottom() + 2.0 {
        return;
    }
    let style = TextStyle::new(TICK)
        .color(pal.text_muted)
        .baseline(Baseline::Middle);
    let mut x = plot.x;
    if let Some(c) = circle_path((x + 3.0, y), 2.6) {
        canvas.fill(&c, pal.estimate);
    }
    x += 9.0;
    if let Some((_, _, w, _)) = draw_text(canvas, "accepted", (x, y), &style) {
        x += w + 12.0;
    }
    if let Some(c) = cross((x + 3.0, y), 2.8) {
        canvas.stroke(&c, &Pen::new(pal.hue.vermillion, 1.5));
    }
    draw_text(canvas, "rejected", (x + 10.0, y), &style);
}

/// At least three significant figures, no exponent, no trailing zeros:
/// 3780, 599, 116.5, 11.74, 0.031.
pub(crate) fn format_cost(v: f64) -> String {
    if !v.is_finite() {
        return "∞".to_string();
    }
    let a = v.abs();
    let s = if a >= 1000.0 {
        format!("{v:.0}")
    } else if a >= 100.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    };
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels() {
        assert_eq!(format_cost(116.5), "116.5");
        assert_eq!(format_cost(599.0), "599");
        assert_eq!(format_cost(3780.0), "3780");
        assert_eq!(format_cost(11.74), "11.74");
        assert_eq!(format_cost(1.0 / 32.0), "0.031");
    }
}
