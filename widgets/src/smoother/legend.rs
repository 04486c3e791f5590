//! The legend: one row per layer that is drawn, most important first (rows
//! that do not fit are left out), and the spring-tension ramp at the bottom.

use crate::canvas::{
    circle_path, diamond, draw_outlined, draw_text, line_path, pose_glyph, residual_color,
    with_opacity, Baseline, Canvas, Frame, Pen, TextStyle, PALETTE, RESIDUAL_STOPS,
};

use super::map::{dead_reckoning_pen, truth_pen, PRIOR_RING};
use super::{SmootherView, SpringKind};

const ROW: f32 = 17.0;
const LABEL: f32 = 10.5;
const SAMPLE: f32 = 22.0;
const RAMP_HEIGHT: f32 = 42.0;

#[derive(Clone, Copy)]
enum Item {
    Estimate,
    DeadReckoning,
    Truth,
    FalseClosure,
    Landmark,
    TrueLandmark,
    Ellipse,
    Prior,
}

pub(crate) fn draw_legend(canvas: &mut Canvas, state: &SmootherView, frame: Frame) {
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

    let room = frame.bottom() - RAMP_HEIGHT - 12.0;
    let fits = (((room - frame.y) / ROW).floor().max(0.0)) as usize;
    let rows = items.len().min(fits);
    // The ramp follows the rows, after a gap.
    let ramp_top = frame.y + ROW * rows as f32 + if rows > 0 { 12.0 } else { 0.0 };
    let style = TextStyle::new(LABEL)
        .color(PALETTE.text)
        .baseline(Baseline::Middle);
    for (row, item) in items.into_iter().take(fits).enumerate() {
        let y = frame.y + ROW * (row as f32 + 0.5);
        let (x, cx) = (frame.x, frame.x + 0.5 * SAMPLE);
        let label = sample(canvas, item, state, (x, cx, y));
        draw_text(canvas, &label, (x + SAMPLE + 8.0, y), &style);
    }
    if ramp_top + RAMP_HEIGHT <= frame.bottom() + 0.5 {
        draw_ramp(canvas, Frame::new(frame.x, ramp_top, frame.w, RAMP_HEIGHT));
    }
}

/// Draws the sample for `item` and returns its label.
fn sample(canvas: &mut Canvas, item: Item, state: &SmootherView, at: (f32, f32, f32)) -> String {
    let (x, cx, y) = at;
    let segment = line_path((x + 1.0, y), (x + SAMPLE - 1.0, y));
    match item {
        Item::Estimate => {
            if let Some(g) = pose_glyph((cx, y), (1.0, 0.0), 9.0) {
                draw_outlined(canvas, &g, PALETTE.estimate, PALETTE.halo, 1.0);
            }
            "estimate".to_string()
        }
        Item::DeadReckoning => {
            if let Some(p) = segment {
                canvas.stroke(&p, &dead_reckoning_pen());
            }
            "dead reckoning".to_string()
        }
        Item::Truth => {
            if let Some(p) = segment {
                canvas.stroke(&p, &truth_pen());
            }
            "ground truth".to_string()
        }
        Item::FalseClosure => {
            if let Some(p) = segment {
                let c = PALETTE.spring_bad;
                canvas.stroke(
                    &p,
                    &Pen::new(with_opacity(PALETTE.false_closure, 0.16), 8.0),
                );
                canvas.stroke(&p, &Pen::new(c, 2.0).dashed(7.0, 4.0));
            }
            "false loop closure".to_string()
        }
        Item::Landmark => {
            if let Some(d) = diamond((cx, y), 4.6) {
                draw_outlined(canvas, &d, PALETTE.landmark, PALETTE.halo, 1.0);
            }
            "landmark estimate".to_string()
        }
        Item::TrueLandmark => {
            if let Some(d) = diamond((cx, y), 4.6) {
                canvas.stroke(&d, &Pen::new(PALETTE.landmark_truth, 1.0));
            }
            "true landmark".to_string()
        }
        Item::Ellipse => {
            let oval = tiny_skia::Rect::from_xywh(x + 2.0, y - 5.0, SAMPLE - 4.0, 10.0);
            if let Some(p) = oval.and_then(tiny_skia::PathBuilder::from_oval) {
                canvas.fill(&p, with_opacity(PALETTE.estimate, 0.07));
                canvas.stroke(&p, &Pen::new(with_opacity(PALETTE.estimate, 0.55), 0.8));
            }
            format!("{}$σ$ covariance", trim_k(state.ellipse_sigma))
        }
        Item::Prior => {
            if let Some(g) = pose_glyph((cx, y), (1.0, 0.0), 9.0) {
                draw_outlined(canvas, &g, PALETTE.estimate, PALETTE.halo, 1.0);
            }
            if let Some(ring) = circle_path((cx, y), PRIOR_RING) {
                canvas.stroke(&ring, &Pen::new(PALETTE.spring_calm, 1.25));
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
fn draw_ramp(canvas: &mut Canvas, frame: Frame) {
    let title = TextStyle::new(LABEL)
        .color(PALETTE.text)
        .baseline(Baseline::Top);
    draw_text(
        canvas,
        "spring residual $e$",
        (frame.x, frame.y + 2.0),
        &title,
    );
    let (e_lo, e_hi) = (0.0f64, 6.0f64);
    let bar = Frame::new(
        frame.x + 1.0,
        frame.y + 17.0,
        (frame.w - 12.0).min(150.0),
        6.0,
    );
    let steps = bar.w.max(1.0) as usize;
    for i in 0..steps {
        let t = (i as f64 + 0.5) / steps as f64;
        let e = e_lo + (e_hi - e_lo) * t;
        let cell = Frame::new(bar.x + i as f32, bar.y, 1.0, bar.h);
        canvas.fill_rect(cell, residual_color(e));
    }
    let tick = TextStyle::new(9.5)
        .color(PALETTE.text_muted)
        .align(crate::canvas::Align::Center)
        .baseline(Baseline::Top);
    for (e, _) in RESIDUAL_STOPS {
        let x = bar.x + bar.w * ((e - e_lo) / (e_hi - e_lo)) as f32;
        let label = if e >= 5.0 {
            format!("≥{e}$σ$")
        } else {
            format!("{e}$σ$")
        };
        if let Some(t) = line_path((x, bar.bottom()), (x, bar.bottom() + 2.5)) {
            canvas.stroke(
                &t,
                &Pen::new(PALETTE.text_muted, 1.0).with_cap(tiny_skia::LineCap::Butt),
            );
        }
        draw_text(canvas, &label, (x, bar.bottom() + 4.0), &tick);
    }
}
