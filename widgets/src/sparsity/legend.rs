//! Panel titles, the legend row (only the kinds the graph has) and the
//! status line (the hover's sentence, else what the last step did).

use springs_solver::VarKind;

use crate::canvas::{draw_text, text_width, Area, Baseline, Canvas, TextStyle};

use super::layout::{SparsityLayout, AXIS, LEGEND_ROW, TITLE};
use super::style::{block_color, PENDING_OPACITY};
use super::{BlockKind, SparsityView};
use crate::format::count;

const TITLE_SIZE: f32 = 12.0;
const LABEL: f32 = 12.0;

pub(crate) fn draw_titles(canvas: &mut Canvas, state: &SparsityView, lay: &SparsityLayout) {
    let pal = canvas.palette();
    let style = TextStyle::new(TITLE_SIZE)
        .color(pal.text)
        .baseline(Baseline::Alphabetic);
    let r = state.readouts();
    let graph_title = &state.model().title;
    let baseline = |top: f32| top - TITLE + 14.0;
    fit_text(
        canvas,
        graph_title,
        (lay.graph.x, baseline(lay.graph.y)),
        lay.graph.w,
        &style,
    );
    let omega_top = lay.omega.area.y - AXIS;
    fit_text(
        canvas,
        &format!("Ω, natural order · nnz {}", count(r.nnz_omega as u64)),
        (lay.omega.area.x - AXIS, baseline(omega_top)),
        lay.omega.area.w + AXIS,
        &style,
    );
    let name = state.ordering_name();
    let candidates = if r.step < r.steps {
        vec![
            format!("$L$, {name} order · step {} of {}", r.step, r.steps),
            format!("$L$, {name} · step {} of {}", r.step, r.steps),
            format!("$L$, {name} · {}/{}", r.step, r.steps),
        ]
    } else {
        vec![format!("$L$, {name} order")]
    };
    let room = lay.l.area.w + AXIS;
    let l_title = candidates
        .iter()
        .find(|t| text_width(t, TITLE_SIZE) <= room)
        .unwrap_or(&candidates[candidates.len() - 1]);
    fit_text(
        canvas,
        l_title,
        (lay.l.area.x - AXIS, baseline(lay.l.area.y - AXIS)),
        room,
        &style,
    );
}

#[derive(Clone, Copy)]
enum Swatch {
    Kind(BlockKind),
    Empty,
    Pending,
}

pub(crate) fn draw_legend(canvas: &mut Canvas, state: &SparsityView, area: Area) {
    let pal = canvas.palette();
    let model = state.model();
    let kinds: Vec<BlockKind> = model
        .edges()
        .filter_map(|(a, b)| model.block_kind(a, b))
        .collect();
    let has = |k: BlockKind| kinds.contains(&k);
    let landmarks = model
        .variables
        .iter()
        .filter(|v| v.kind() == VarKind::Landmark)
        .count();
    let mut items = vec![(Swatch::Kind(BlockKind::Band), "pose–pose band")];
    if has(BlockKind::LoopClosure) {
        items.push((Swatch::Kind(BlockKind::LoopClosure), "loop closure"));
    }
    if has(BlockKind::Border) {
        items.push((Swatch::Kind(BlockKind::Border), "pose–landmark border"));
    }
    if landmarks >= 2 {
        items.push((Swatch::Empty, "landmark–landmark: always 0"));
    }
    items.push((Swatch::Kind(BlockKind::Fill), "fill-in"));
    if state.step() < state.steps() {
        items.push((Swatch::Pending, "still to factor"));
    }
    let style = TextStyle::new(LABEL)
        .color(pal.text)
        .baseline(Baseline::Middle);
    let rows = ((area.h / LEGEND_ROW).floor() as usize).max(1);
    let mut row = 0;
    let row_y = |row: usize| area.y + area.h - LEGEND_ROW * (rows - row) as f32 + 0.5 * LEGEND_ROW;
    let mut y = row_y(0);
    let mut x = area.x;
    for (swatch, label) in items {
        let w = 10.0 + 5.0 + text_width(label, LABEL) + 16.0;
        if x + w - 16.0 > area.right() {
            row += 1;
            if row >= rows {
                break;
            }
            x = area.x;
            y = row_y(row);
        }
        let sq = Area::new(x, y - 5.0, 10.0, 10.0);
        match swatch {
            Swatch::Kind(k) => canvas.fill_rect(sq, block_color(pal, k)),
            Swatch::Empty => {
                canvas.fill_rect(sq, pal.empty_tint);
                hatch_swatch(canvas, sq);
            }
            Swatch::Pending => {
                canvas.fill_rect(sq, pal.pending_tint);
                let inner = sq.inset(2.0);
                canvas.fill_rect(
                    inner,
                    crate::canvas::with_opacity(block_color(pal, BlockKind::Band), PENDING_OPACITY),
                );
            }
        }
        draw_text(canvas, label, (x + 15.0, y), &style);
        x += w;
    }
}

fn hatch_swatch(canvas: &mut Canvas, sq: Area) {
    let pal = canvas.palette();
    let pen = crate::canvas::Pen::new(pal.empty_hatch, 0.8).with_cap(tiny_skia::LineCap::Butt);
    for c in [-5.0f32, 0.0, 5.0] {
        let y0 = (-c).max(0.0);
        let y1 = (sq.w - c).min(sq.h);
        if let Some(l) =
            crate::canvas::line_path((sq.x + y0 + c, sq.y + y0), (sq.x + y1 + c, sq.y + y1))
        {
            canvas.stroke(&l, &pen);
        }
    }
}

/// What the pointer is over, named on the canvas's last line; nothing
/// otherwise: the game's status sentence is the status line under the
/// figure, its one place.
pub(crate) fn draw_status(canvas: &mut Canvas, state: &SparsityView, area: Area) {
    let pal = canvas.palette();
    let Some(text) = state.hover.and_then(|h| state.describe(&h)) else {
        return;
    };
    let style = TextStyle::new(LABEL)
        .color(pal.text_muted)
        .baseline(Baseline::Middle);
    fit_text(
        canvas,
        &text,
        (area.x, area.y + 0.5 * area.h),
        area.w,
        &style,
    );
}

/// Draws `text`, cut with an ellipsis to fit in `width`.
pub(crate) fn fit_text(
    canvas: &mut Canvas,
    text: &str,
    at: (f32, f32),
    width: f32,
    style: &TextStyle,
) {
    if text_width(text, style.size) <= width {
        draw_text(canvas, text, at, style);
        return;
    }
    let chars: Vec<char> = text.chars().collect();
    let (mut lo, mut hi) = (0usize, chars.len());
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        let s: String = chars[..mid].iter().collect::<String>() + "…";
        if text_width(&s, style.size) <= width {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    let s: String = chars[..lo]
        .iter()
        .collect::<String>()
        .trim_end()
        .to_string()
        + "…";
    draw_text(canvas, &s, at, style);
}
