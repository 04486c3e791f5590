//! The bar table: one row per ordering, one column per cost — nnz(L), fill
//! edges, flops, factorization time — each bar scaled to its column's
//! largest value, its number at its end.

use crate::canvas::{
    circle_path, draw_text, line_path, text_width, Area, Baseline, Canvas, Pen, TextStyle,
};
use crate::format::{count, flops, millis, percent, scientific_in_text};

use super::layout::{OrderingsLayout, LABEL};
use super::render::ordering_color;
use super::{OrderingRow, OrderingsView};

const HEADER: f32 = 26.0;
/// Room under the rows for the best-against-worst and agreement sentences.
const SUMMARY: f32 = 44.0;

/// The table's grid: where the rows start, the metric columns' width and
/// the rows' height, CSS px — `None` when the table is too small to draw.
/// Shared by the renderer and the hit test.
pub(crate) fn grid(state: &OrderingsView, lay: &OrderingsLayout) -> Option<Grid> {
    let t = lay.table;
    let rows = state.rows().len();
    if rows == 0 || t.w < 40.0 || t.h < HEADER + 20.0 {
        return None;
    }
    Some(Grid {
        top: t.y + HEADER,
        col_w: (t.w - lay.names) / METRICS.len() as f32,
        row_h: ((t.h - HEADER - SUMMARY) / rows as f32).min(46.0),
    })
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    pub top: f32,
    pub col_w: f32,
    pub row_h: f32,
}

#[derive(Clone, Copy, PartialEq)]
enum Metric {
    NnzL,
    Fill,
    Flops,
    Time,
}

const METRICS: [Metric; 4] = [Metric::NnzL, Metric::Fill, Metric::Flops, Metric::Time];

impl Metric {
    fn title(self) -> &'static str {
        match self {
            Metric::NnzL => "nnz($L$)",
            Metric::Fill => "fill edges",
            Metric::Flops => "flops",
            Metric::Time => "factorization",
        }
    }

    /// The header where [`Metric::title`] does not fit its column.
    fn short_title(self) -> &'static str {
        match self {
            Metric::Fill => "fill",
            Metric::Time => "time",
            m => m.title(),
        }
    }

    fn value(self, row: &OrderingRow) -> Option<f64> {
        match self {
            Metric::NnzL => Some(row.counts.nnz_l as f64),
            Metric::Fill => Some(row.counts.fill_edges as f64),
            Metric::Flops => Some(row.counts.flops as f64),
            Metric::Time => row.time_ms,
        }
    }

    fn text(self, row: &OrderingRow) -> String {
        match self {
            Metric::NnzL => count(row.counts.nnz_l as u64),
            Metric::Fill => count(row.counts.fill_edges as u64),
            Metric::Flops => flops(row.counts.flops),
            Metric::Time => match row.time_ms {
                Some(ms) => millis(ms),
                None => "–".to_string(),
            },
        }
    }

    /// A second, quieter line under the bar.
    fn note(self, row: &OrderingRow) -> Option<String> {
        match self {
            Metric::NnzL => Some(format!("{} of dense", percent(row.counts.density()))),
            Metric::Time if row.time_ms.is_some() => None,
            Metric::Time if !row.timeable() => Some("too big to time live".to_string()),
            Metric::Time => Some("not measured".to_string()),
            _ => None,
        }
    }
}

pub(crate) fn draw_bars(canvas: &mut Canvas, state: &OrderingsView, lay: &OrderingsLayout) {
    let pal = canvas.palette();
    let t = lay.table;
    let rows = state.rows();
    let Some(Grid { col_w, row_h, .. }) = grid(state, lay) else {
        return;
    };
    let bar_h = (0.34 * row_h).clamp(6.0, 15.0);
    let head = TextStyle::new(LABEL + 0.5)
        .color(pal.text)
        .baseline(Baseline::Alphabetic);
    let name_style = TextStyle::new(LABEL).baseline(Baseline::Middle);
    let number = TextStyle::new(LABEL).baseline(Baseline::Middle);
    let note = TextStyle::new(12.0)
        .color(pal.text_muted)
        .baseline(Baseline::Top);

    for (c, metric) in METRICS.iter().enumerate() {
        let x = t.x + lay.names + c as f32 * col_w;
        let title = if text_width(metric.title(), head.size) <= col_w - 6.0 {
            metric.title()
        } else {
            metric.short_title()
        };
        draw_text(canvas, title, (x, t.y + HEADER - 9.0), &head);
    }
    if let Some(rule) = line_path((t.x, t.y + HEADER - 2.0), (t.right(), t.y + HEADER - 2.0)) {
        canvas.stroke(&rule, &Pen::new(pal.rule, 0.8));
    }

    for (r, row) in rows.iter().enumerate() {
        let y_mid = t.y + HEADER + (r as f32 + 0.42) * row_h;
        let color = ordering_color(pal, r);
        if let Some(dot) = circle_path((t.x + 5.0, y_mid), 4.5) {
            canvas.fill(&dot, color);
        }
        draw_text(
            canvas,
            row.ordering.name(),
            (t.x + 15.0, y_mid),
            &name_style,
        );
        for (c, metric) in METRICS.iter().enumerate() {
            let x = t.x + lay.names + c as f32 * col_w;
            let widest = rows
                .iter()
                .map(|rw| text_width(&metric.text(rw), LABEL))
                .fold(0.0f32, f32::max);
            let room = (col_w - widest - 18.0).max(8.0);
            let max = rows
                .iter()
                .filter_map(|rw| metric.value(rw))
                .fold(0.0f64, f64::max);
            let len = match metric.value(row) {
                Some(v) if max > 0.0 && v.is_finite() => (room as f64 * v / max) as f32,
                _ => 0.0,
            };
            let bar = Area::new(x, y_mid - 0.5 * bar_h, len.max(1.0), bar_h);
            if metric.value(row).is_some() {
                canvas.fill_rect(bar, color);
            }
            let label_x = if metric.value(row).is_some() {
                bar.right() + 4.0
            } else {
                x + 4.0
            };
            draw_text(canvas, &metric.text(row), (label_x, y_mid), &number);
            if let Some(n) = metric.note(row) {
                // Only where it fits its column (a narrow table drops it).
                if row_h >= 30.0 && text_width(&n, note.size) <= col_w - 4.0 {
                    draw_text(canvas, &n, (x, y_mid + 0.5 * bar_h + 3.0), &note);
                }
            }
        }
    }
    // The summary and agreement sentences are not drawn here: they are the
    // status line under the figure (`OrderingsFigure::status`), their one
    // place, whole at any width.
}

/// The agreement sentence, longest first (the status line takes the first).
pub(crate) fn agreement_texts(state: &OrderingsView) -> Vec<String> {
    let Some(a) = state.agreement() else {
        return vec!["Largest difference between the solutions: not computed yet.".to_string()];
    };
    let n = a.num_solved();
    let d = scientific_in_text(a.max_diff, 2);
    if n == state.rows().len() {
        vec![
            format!("Largest difference between the four solutions: {d} — the same answer."),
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

/// "min-degree against landmarks-first: 4.0× less storage, 19.9× fewer
/// flops" — the best and worst by flops, for the status line; `None` when
/// they tie.
pub(crate) fn summary(state: &OrderingsView) -> Option<String> {
    let rows = state.rows();
    // Ties go to the first in table order.
    let first = rows.first()?;
    let (mut best, mut worst) = (first, first);
    for r in rows {
        if r.counts.flops < best.counts.flops {
            best = r;
        }
        if r.counts.flops > worst.counts.flops {
            worst = r;
        }
    }
    if worst.counts.flops == best.counts.flops || best.counts.flops == 0 || best.counts.nnz_l == 0 {
        return Some("Every ordering costs the same here.".to_string());
    }
    let storage = worst.counts.nnz_l as f64 / best.counts.nnz_l as f64;
    let work = worst.counts.flops as f64 / best.counts.flops as f64;
    Some(format!(
        "{} against {}: {} the storage, {} the flops.",
        worst.ordering.name(),
        best.ordering.name(),
        ratio(storage),
        ratio(work)
    ))
}

/// `1.6×`, `19.9×`, `6 029×`.
fn ratio(r: f64) -> String {
    if r >= 100.0 {
        format!("{}×", count(libm::round(r) as u64))
    } else {
        format!("{r:.1}×")
    }
}
