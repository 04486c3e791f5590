//! `render_orderings`: the w15.3 figure as a pure function of its state.

use tiny_skia::{ColorU8, Pixmap};

use crate::canvas::{okabe_ito, Canvas, Dpr, TextStyle, PALETTE};
use crate::sparsity::format::{count, scientific};

use super::bars::draw_bars;
use super::layout::{layout, OrderingsLayout};
use super::loglog::draw_loglog;
use super::OrderingsState;

/// The colour of ordering `k` in [`COMPARED`](super::COMPARED) order:
/// min-degree blue, chronological orange, poses-first reddish purple,
/// landmarks-first bluish green (Okabe–Ito; grey past the fourth).
pub fn ordering_color(k: usize) -> ColorU8 {
    match k {
        0 => okabe_ito::BLUE,
        1 => okabe_ito::ORANGE,
        2 => okabe_ito::REDDISH_PURPLE,
        3 => okabe_ito::BLUISH_GREEN,
        _ => PALETTE.nonzero,
    }
}

/// Renders the ordering comparer on a `width_px × height_px` device-pixel
/// pixmap at `dpr` device pixels per CSS pixel: the bar table and the
/// log–log plot side by side (stacked below 640 CSS px), the problem above,
/// the solutions' agreement below.
///
/// Never panics: sizes are clamped to `1..=4096` device pixels a side,
/// `dpr` to `[0.25, 8]` (non-finite → 1).
pub fn render_orderings(state: &OrderingsState, width_px: u32, height_px: u32, dpr: f32) -> Pixmap {
    let lay = layout(state, width_px, height_px, dpr);
    let mut canvas = Canvas::new(width_px, height_px, Dpr::clamped(dpr));
    canvas.clear(PALETTE.background);
    draw_title(&mut canvas, state, &lay);
    draw_bars(&mut canvas, state, &lay);
    draw_loglog(&mut canvas, state, &lay);
    draw_foot(&mut canvas, state, &lay);
    canvas.into_pixmap()
}

fn draw_title(canvas: &mut Canvas, state: &OrderingsState, lay: &OrderingsLayout) {
    let s = state.structure();
    let nnz_omega = state.rows().first().map_or(0, |r| r.counts.nnz_omega);
    let text = format!(
        "{}: {} variables, {} unknowns · nnz(Ω) = {}",
        state.problem().title(),
        count(s.num_variables() as u64),
        count(s.total_dim() as u64),
        count(nnz_omega as u64)
    );
    crate::sparsity::fit_text(
        canvas,
        &text,
        (lay.title.x, lay.title.y + 14.0),
        lay.title.w,
        &TextStyle::new(12.0),
    );
}

fn draw_foot(canvas: &mut Canvas, state: &OrderingsState, lay: &OrderingsLayout) {
    let texts: Vec<String> = match state.agreement() {
        None => vec!["Largest difference between the solutions: not computed yet.".to_string()],
        Some(a) => {
            let n = a.num_solved();
            let d = scientific(a.max_diff);
            if n == state.rows().len() {
                vec![
                    format!("Largest difference between the four solutions: {d} — ordering never changes the answer."),
                    format!("Largest difference between the four solutions: {d}."),
                    format!("Solutions agree to {d}."),
                ]
            } else if n >= 2 {
                let skipped: Vec<&str> = state
                    .rows()
                    .iter()
                    .zip(&a.solved)
                    .filter(|(_, &s)| !s)
                    .map(|(r, _)| r.ordering.name())
                    .collect();
                vec![
                    format!(
                        "Largest difference between {n} solutions: {d} ({} too costly to solve live).",
                        skipped.join(", ")
                    ),
                    format!("Largest difference between {n} solutions: {d}."),
                    format!("{n} solutions agree to {d}."),
                ]
            } else {
                vec!["Too large to solve live in more than one ordering.".to_string()]
            }
        }
    };
    let fits = |t: &String| crate::canvas::text_width(t, 10.5) <= lay.foot.w;
    let text = texts
        .iter()
        .find(|t| fits(t))
        .unwrap_or(&texts[texts.len() - 1]);
    let style = TextStyle::new(10.5)
        .color(PALETTE.text_muted)
        .baseline(crate::canvas::Baseline::Middle);
    crate::sparsity::fit_text(
        canvas,
        text,
        (lay.foot.x, lay.foot.y + 0.5 * lay.foot.h),
        lay.foot.w,
        &style,
    );
}
