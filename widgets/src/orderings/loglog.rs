//! Exercise 7's plot: nnz(L) against the synthetic loop's size on log–log
//! axes, one line per ordering, each labelled with its fitted exponent
//! ([`draw_loglog`]), and the size control's value marked over them
//! ([`draw_size_marker`], the only part a drag of the size slider moves).

use tiny_skia::LineCap;

use crate::canvas::{
    circle_path, draw_text, line_path, polyline_path, text_width, with_opacity, Align, Baseline,
    Canvas, Pen, TextStyle,
};

use super::layout::{OrderingsLayout, LABEL};
use super::render::ordering_color;
use super::OrderingsView;

/// Log-space position of `v` between `lo` and `hi`, in `[0, 1]` for values
/// inside.
fn t(v: f64, lo: f64, hi: f64) -> f32 {
    ((libm::log10(v) - libm::log10(lo)) / (libm::log10(hi) - libm::log10(lo))) as f32
}

/// Legend rows' pitch, CSS px: 12 px text and a raised exponent.
const LEGEND_ROW: f32 = 18.0;

/// The plot's size axis: the series' sizes, at least a decade; `None`
/// when the plot is too small to draw or has no sizes.
fn size_range(state: &OrderingsView, lay: &OrderingsLayout) -> Option<(f64, f64)> {
    let f = lay.plot;
    if f.w < 30.0 || f.h < 30.0 {
        return None;
    }
    let sizes = state.series().sizes();
    let (&lo, &hi) = (sizes.first()?, sizes.last()?);
    Some((lo as f64, (hi as f64).max(lo as f64 * 10.0)))
}

/// Where the legend sits, top left inside the box (CSS px): each row's
/// swatch starts at `x`, its name 19 px on, its exponent at `exponent_x`;
/// the first row's middle is at `y`.
struct LegendPlace {
    x: f32,
    y: f32,
    exponent_x: f32,
}

impl LegendPlace {
    fn of(lay: &OrderingsLayout) -> LegendPlace {
        let f = lay.plot;
        let x = f.x + 8.0;
        LegendPlace {
            x,
            y: f.y + 13.0,
            exponent_x: x + 19.0 + text_width("landmarks-first", 12.0) + 8.0,
        }
    }

    /// The legend's extent: its right edge (room for "∝ n" and a raised
    /// exponent) and the bottom of its last row.
    fn corner(&self, orderings: usize) -> (f32, f32) {
        (
            self.exponent_x + 50.0,
            self.y + (orderings as f32 - 0.5) * LEGEND_ROW,
        )
    }
}

/// Everything of the plot but the size marker.
pub(crate) fn draw_loglog(canvas: &mut Canvas, state: &OrderingsView, lay: &OrderingsLayout) {
    let pal = canvas.palette();
    let f = lay.plot;
    let Some((x_lo, x_hi)) = size_range(state, lay) else {
        return;
    };
    let series = state.series();
    let sizes = series.sizes();
    // y: whole decades around every point computed (10³–10⁸ by default).
    let nnz = series
        .points()
        .iter()
        .flat_map(|p| p.counts.iter().map(|c| c.nnz_l as f64))
        .filter(|&v| v > 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for v in nnz {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let (e_lo, e_hi) = if hi > 0.0 {
        (
            libm::floor(libm::log10(lo)) as i32,
            (libm::ceil(libm::log10(hi)) as i32).max(libm::floor(libm::log10(lo)) as i32 + 1),
        )
    } else {
        (3, 8)
    };
    let (y_lo, y_hi) = (
        libm::pow(10.0, f64::from(e_lo)),
        libm::pow(10.0, f64::from(e_hi)),
    );
    let to_px = |n: f64, v: f64| {
        (
            f.x + f.w * t(n, x_lo, x_hi),
            f.bottom() - f.h * t(v, y_lo, y_hi),
        )
    };

    let title = TextStyle::new(LABEL + 0.5).color(pal.text);
    draw_text(
        canvas,
        "nnz($L$) against size, log–log (exercise 7)",
        (f.x - 36.0, f.y - 8.0),
        &title,
    );
    canvas.fill_rect(f, pal.background);
    // Grid and ticks.
    let grid = Pen::new(pal.wash, 1.0).with_cap(LineCap::Butt);
    let tick_style = TextStyle::new(12.0).color(pal.text_muted);
    for e in e_lo..=e_hi {
        let y = f.bottom() - f.h * t(libm::pow(10.0, f64::from(e)), y_lo, y_hi);
        if let Some(l) = line_path((f.x, y), (f.right(), y)) {
            canvas.stroke(&l, &grid);
        }
        draw_text(
            canvas,
            &crate::format::decade(e),
            (f.x - 5.0, y),
            &tick_style.align(Align::Right).baseline(Baseline::Middle),
        );
    }
    for &n in sizes {
        let x = f.x + f.w * t(n as f64, x_lo, x_hi);
        if let Some(l) = line_path((x, f.y), (x, f.bottom())) {
            canvas.stroke(&l, &grid);
        }
        let label = if n >= 1000 && n % 1000 == 0 {
            format!("{}k", n / 1000)
        } else {
            n.to_string()
        };
        draw_text(
            canvas,
            &label,
            (x, f.bottom() + 4.0),
            &tick_style.align(Align::Center).baseline(Baseline::Top),
        );
    }
    draw_text(
        canvas,
        "poses in the synthetic loop",
        (f.x + 0.5 * f.w, f.bottom() + 19.0),
        &tick_style.align(Align::Center).baseline(Baseline::Top),
    );
    if let Some(r) = crate::canvas::rect_path(f) {
        canvas.stroke(&r, &Pen::new(pal.rule, 0.8));
    }

    // The lines; poses-first dashed over chronological, which it often
    // equals exactly.
    let orderings = series.orderings().len();
    for k in 0..orderings {
        let pts: Vec<(f32, f32)> = series
            .points()
            .iter()
            .filter_map(|p| p.counts.get(k))
            .zip(series.points())
            .filter(|(c, _)| c.nnz_l > 0)
            .map(|(c, p)| to_px(p.poses as f64, c.nnz_l as f64))
            .collect();
        let color = ordering_color(pal, k);
        let pen = if k == 2 {
            Pen::new(color, 1.8).dashed(5.0, 4.0)
        } else {
            Pen::new(color, 1.8)
        };
        if let Some(line) = polyline_path(pts.iter().copied()) {
            canvas.stroke(&line, &pen);
        }
        for &p in &pts {
            if let Some(dot) = circle_path(p, 2.6) {
                canvas.fill(&dot, color);
            }
        }
    }

    // Legend with exponents, top left inside the box: a row holds a
    // raised exponent, so rows are a line and a half apart.
    let style = TextStyle::new(12.0).baseline(Baseline::Middle).halo(2.0);
    let place = LegendPlace::of(lay);
    let (x0, ex) = (place.x, place.exponent_x);
    let mut y = place.y;
    for k in 0..orderings {
        let color = ordering_color(pal, k);
        if let Some(l) = line_path((x0, y), (x0 + 14.0, y)) {
            let pen = if k == 2 {
                Pen::new(color, 1.8).dashed(4.0, 2.0)
            } else {
                Pen::new(color, 1.8)
            };
            canvas.stroke(&l, &pen);
        }
        let name = series.orderings()[k].name();
        draw_text(canvas, name, (x0 + 19.0, y), &style);
        match series.exponent(k) {
            Some(p) => {
                let s = draw_text(canvas, "∝ $n$", (ex, y), &style);
                let right = s.map_or(ex + 14.0, |(x, _, w, _)| x + w);
                draw_text(
                    canvas,
                    &crate::format::exponent(p),
                    (right + 1.0, y - 5.0),
                    &TextStyle::new(12.0).baseline(Baseline::Middle).halo(2.0),
                );
            }
            None => {
                draw_text(canvas, "…", (ex, y), &style.color(pal.text_muted));
            }
        }
        y += LEGEND_ROW;
    }
    if !series.is_complete() {
        let done = series.points().len();
        draw_text(
            canvas,
            &format!("computing… {done} of {} sizes", series.sizes().len()),
            (f.right() - 6.0, f.bottom() - 8.0),
            &TextStyle::new(12.0)
                .color(with_opacity(pal.text_muted, 1.0))
                .align(Align::Right)
                .halo(2.0),
        );
    }
}

/// The size control's value: a dashed rule over the lines, and its label.
pub(crate) fn draw_size_marker(canvas: &mut Canvas, state: &OrderingsView, lay: &OrderingsLayout) {
    let pal = canvas.palette();
    let f = lay.plot;
    let Some((x_lo, x_hi)) = size_range(state, lay) else {
        return;
    };
    let series = state.series();
    let n = state.size() as f64;
    let x = f.x + f.w * t(n, x_lo, x_hi).clamp(0.0, 1.0);
    // The rule stops short of the legend rather than cross its text.
    let (legend_right, legend_bottom) = LegendPlace::of(lay).corner(series.orderings().len());
    let top = if x < legend_right {
        legend_bottom + 4.0
    } else {
        f.y
    };
    if let Some(l) = line_path((x, top), (x, f.bottom())) {
        canvas.stroke(&l, &Pen::new(pal.text_muted, 1.0).dashed(3.0, 3.0));
    }
    let marker = TextStyle::new(12.0)
        .color(pal.text_muted)
        .align(if x > f.x + 0.8 * f.w {
            Align::Right
        } else {
            Align::Left
        })
        .baseline(Baseline::Top)
        .halo(2.0);
    let dx = if x > f.x + 0.8 * f.w { -3.0 } else { 3.0 };
    draw_text(
        canvas,
        &format!("$n$ = {}", state.size()),
        // Above the "computing…" note while the series grows.
        (
            x + dx,
            f.bottom() - if series.is_complete() { 16.0 } else { 34.0 },
        ),
        &marker,
    );
}
