//! The legend: one row per layer that is drawn, most important first (rows
//! that do not fit are left out), and the spring-tension ramp at the bottom.

use crate::canvas::{
    circle_path, diamond, diamond_points, draw_text, line_path, pose_glyph_points, with_opacity,
    Area, Baseline, Canvas, Pen, TextStyle,
};

use super::map::{dead_reckoning_pen, truth_pen, PRIOR_RING};
use super::{SmootherView, SpringKind};

const ROW: f32 = 19.0;
const LABEL: f32 = 12.0;
const SAMPLE: f32 = 22.0;
const RAMP_HEIGHT: f32 = 44.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Item {
    Estimate,
    DeadReckoning,
    Truth,
    FalseClosure,
    Landmark,
    TrueLandmark,
    Ellipse,
    Prior,
}

pub(crate) fn draw_legend(canvas: &mut Canvas, state: &SmootherView, area: Area) {
    let pal = canvas.palette();
    let items = legend_items(state);
    let style = TextStyle::new(LABEL)
        .color(pal.text)
        .baseline(Baseline::Middle);
    let (count, ramp) = arrange(items.len(), area);
    let col_w = column_width(area);
    let per_col = rows_per_column(area);
    for (j, item) in items.into_iter().take(count).enumerate() {
        let x = area.x + col_w * (j / per_col) as f32;
        let y = area.y + ROW * ((j % per_col) as f32 + 0.5);
        let label = sample(canvas, item, state.ellipse_sigma, (x, x + 0.5 * SAMPLE, y));
        draw_text(canvas, &label, (x + SAMPLE + 8.0, y), &style);
    }
    if let Some((x, y)) = ramp {
        draw_ramp(canvas, Area::new(x, y, col_w.min(area.w), RAMP_HEIGHT));
    }
}

/// The legend's rows, most important first: with `ellipse_sigma` (its
/// one number) all the legend reads of the state.
pub(crate) fn legend_items(state: &SmootherView) -> Vec<Item> {
    let mut items = vec![Item::Estimate];
    if state.layers.dead_reckoning && !state.dead_reckoning.is_empty() {
        items.push(Item::DeadReckoning);
    }
    if state.layers.truth && !state.truth.is_empty() {
        items.push(Item::Truth);
    }
    if state
        .springs
        .iter()
        .any(|s| s.kind == SpringKind::FalseClosure)
    {
        items.push(Item::FalseClosure);
    }
    if !state.landmarks.is_empty() {
        items.push(Item::Landmark);
    }
    if state.layers.truth && !state.landmarks_truth.is_empty() {
        items.push(Item::TrueLandmark);
    }
    if state.layers.ellipses {
        items.push(Item::Ellipse);
    }
    if state.springs.iter().any(|s| s.kind == SpringKind::Prior) {
        items.push(Item::Prior);
    }
    items
}

const COLUMN: f32 = 150.0;
const RAMP_GAP: f32 = 12.0;

fn columns(area: Area) -> usize {
    ((area.w / COLUMN).floor() as usize).max(1)
}

fn column_width(area: Area) -> f32 {
    area.w / columns(area) as f32
}

fn rows_per_column(area: Area) -> usize {
    ((area.h / ROW).floor() as usize).max(1)
}

/// How many of `n` rows to draw, column by column, and where the ramp goes:
/// below the last row if it fits there, else atop the next column. Rows are
/// dropped from the end until the ramp fits; with no room for it, as many
/// rows as fit and no ramp.
fn arrange(n: usize, area: Area) -> (usize, Option<(f32, f32)>) {
    let (cols, per_col, col_w) = (columns(area), rows_per_column(area), column_width(area));
    for k in (0..=n).rev() {
        let (last_col, used) = if k == 0 {
            (0, 0)
        } else {
            ((k - 1) / per_col, (k - 1) % per_col + 1)
        };
        if last_col >= cols {
            continue;
        }
        let below = if used > 0 {
            ROW * used as f32 + RAMP_GAP
        } else {
            0.0
        };
        if below + RAMP_HEIGHT <= area.h {
            let x = area.x + col_w * last_col as f32;
            return (k, Some((x, area.y + below)));
        }
        if last_col + 1 < cols && RAMP_HEIGHT <= area.h {
            let x = area.x + col_w * (last_col + 1) as f32;
            return (k, Some((x, area.y)));
        }
    }
    (n.min(cols * per_col), None)
}

/// Draws the sample for `item` and returns its label.
fn sample(canvas: &mut Canvas, item: Item, ellipse_sigma: f64, at: (f32, f32, f32)) -> String {
    let pal = canvas.palette();
    let (x, cx, y) = at;
    let segment = line_path((x + 1.0, y), (x + SAMPLE - 1.0, y));
    match item {
        Item::Estimate => {
            if let Some(g) = pose_glyph_points((cx, y), (1.0, 0.0), 9.0) {
                canvas.outlined_polygon(&g, pal.estimate, pal.halo, 1.0);
            }
            "estimate".to_string()
        }
        Item::DeadReckoning => {
            if let Some(p) = segment {
                canvas.stroke(&p, &dead_reckoning_pen(pal));
            }
            "dead reckoning".to_string()
        }
        Item::Truth => {
            if let Some(p) = segment {
                canvas.stroke(&p, &truth_pen(pal));
            }
            "ground truth".to_string()
        }
        Item::FalseClosure => {
            if let Some(p) = segment {
                let c = pal.spring_bad;
                canvas.stroke(&p, &Pen::new(with_opacity(pal.false_closure, 0.16), 8.0));
                canvas.stroke(&p, &Pen::new(c, 2.0).dashed(7.0, 4.0));
            }
            "false loop closure".to_string()
        }
        Item::Landmark => {
            canvas.outlined_polygon(&diamond_points((cx, y), 4.6), pal.landmark, pal.halo, 1.0);
            "landmark estimate".to_string()
        }
        Item::TrueLandmark => {
            if let Some(d) = diamond((cx, y), 4.6) {
                canvas.stroke(&d, &Pen::new(pal.landmark_truth, 1.0));
            }
            "true landmark".to_string()
        }
        Item::Ellipse => {
            let oval = tiny_skia::Rect::from_xywh(x + 2.0, y - 5.0, SAMPLE - 4.0, 10.0);
            if let Some(p) = oval.and_then(tiny_skia::PathBuilder::from_oval) {
                canvas.fill(&p, with_opacity(pal.estimate, 0.07));
                canvas.stroke(&p, &Pen::new(with_opacity(pal.estimate, 0.55), 0.8));
            }
            format!("{}$σ$ covariance", trim_k(ellipse_sigma))
        }
        Item::Prior => {
            if let Some(g) = pose_glyph_points((cx, y), (1.0, 0.0), 9.0) {
                canvas.outlined_polygon(&g, pal.estimate, pal.halo, 1.0);
            }
            if let Some(ring) = circle_path((cx, y), PRIOR_RING) {
                canvas.stroke(&ring, &Pen::new(pal.spring_calm, 1.25));
            }
            "prior".to_string()
        }
    }
}

fn trim_k(k: f64) -> String {
    if k.is_finite() && (k - k.round()).abs() < 1e-9 {
        format!("{}", k.round() as i64)
    } else if k.is_finite() {
        format!("{k:.1}")
    } else {
        "?".to_string()
    }
}

/// "spring tension e" over a bar of the ramp, ticked at its stops.
fn draw_ramp(canvas: &mut Canvas, area: Area) {
    let pal = canvas.palette();
    let title = TextStyle::new(LABEL)
        .color(pal.text)
        .baseline(Baseline::Top);
    draw_text(
        canvas,
        "spring residual $e$",
        (area.x, area.y + 2.0),
        &title,
    );
    let (e_lo, e_hi) = (0.0f64, 6.0f64);
    let bar = Area::new(area.x + 1.0, area.y + 17.0, (area.w - 12.0).min(150.0), 6.0);
    let steps = bar.w.max(1.0) as usize;
    for i in 0..steps {
        let t = (i as f64 + 0.5) / steps as f64;
        let e = e_lo + (e_hi - e_lo) * t;
        let cell = Area::new(bar.x + i as f32, bar.y, 1.0, bar.h);
        canvas.fill_rect(cell, pal.residual(e));
    }
    let tick = TextStyle::new(12.0)
        .color(pal.text_muted)
        .align(crate::canvas::Align::Center)
        .baseline(Baseline::Top);
    for (e, _) in pal.residual_stops() {
        let x = bar.x + bar.w * ((e - e_lo) / (e_hi - e_lo)) as f32;
        let label = if e >= 5.0 {
            format!("≥{e}$σ$")
        } else {
            format!("{e}$σ$")
        };
        if let Some(t) = line_path((x, bar.bottom()), (x, bar.bottom() + 2.5)) {
            canvas.stroke(
                &t,
                &Pen::new(pal.text_muted, 1.0).with_cap(tiny_skia::LineCap::Butt),
            );
        }
        draw_text(canvas, &label, (x, bar.bottom() + 6.0), &tick);
    }
}
