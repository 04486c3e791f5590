//! Ω and L as block pictures, in scalars. Ω in natural order: the band,
//! the loop-closure blocks, the border, the empty landmark–landmark block
//! (hatched). L in elimination order: the columns written so far in full
//! colour, the Schur complement still to factor tinted and faded, the
//! column written at this step outlined, fill in its own colour.

use springs_solver::VarKind;
use tiny_skia::{ColorU8, LineCap};

use crate::canvas::{
    draw_text, line_path, rect_path, with_opacity, Align, Area, Baseline, Canvas, Palette, Pen,
    TextStyle,
};

use super::graph::hovered_variables;
use super::layout::{MatrixArea, SparsityLayout, AXIS};
use super::style::{block_color, PENDING_OPACITY};
use super::{BlockKind, Hover, Matrix, SparsityView};
use crate::format::{count, flops, percent};

/// Blocks at least this many CSS px get a hairline gap around them.
const GAP_FROM: f32 = 5.0;

pub(crate) fn draw_omega(canvas: &mut Canvas, state: &SparsityView, lay: &SparsityLayout) {
    let pal = canvas.palette();
    let m = &lay.omega;
    let model = state.model();
    canvas.fill_rect(m.area, pal.background);
    // The landmark–landmark block: landmarks sit together in natural order.
    let landmarks: Vec<usize> = (0..model.num_variables())
        .filter(|&v| model.variables[v].kind() == VarKind::Landmark)
        .collect();
    if landmarks.len() >= 2 {
        let (first, last) = (landmarks[0], landmarks[landmarks.len() - 1]);
        if last - first + 1 == landmarks.len() {
            let x0 = m.area.x + m.edges[first];
            let x1 = m.area.x + m.edges[last + 1];
            let y0 = m.area.y + m.edges[first];
            let region = Area::new(x0, y0, x1 - x0, x1 - x0);
            canvas.fill_rect(region, pal.empty_tint);
            hatch(canvas, region, 5.0, pal.empty_hatch);
        }
    }
    for &v in &hovered_variables(state) {
        band(canvas, m, v, with_opacity(pal.fill_in, 0.16));
    }
    let gap = gap(m);
    for v in 0..model.num_variables() {
        if let Some(kind) = model.block_kind(v, v) {
            fill_block(canvas, m, v, v, block_color(pal, kind), gap);
        }
    }
    for (a, b) in model.edges() {
        let color = block_color(pal, model.block_kind(a, b).unwrap_or(BlockKind::Other));
        fill_block(canvas, m, a, b, color, gap);
        fill_block(canvas, m, b, a, color, gap);
    }
    partition_rules(canvas, state, m);
    outline_hovered_cell(canvas, state, m, Matrix::Omega);
    outline_area(canvas, m.area);
}

pub(crate) fn draw_l(canvas: &mut Canvas, state: &SparsityView, lay: &SparsityLayout) {
    let pal = canvas.palette();
    let m = &lay.l;
    let model = state.model();
    let n = model.num_variables();
    let k = state.step().min(n);
    canvas.fill_rect(m.area, pal.background);
    if k < n {
        let t = m.edges[k];
        let pending = Area::new(m.area.x + t, m.area.y + t, m.area.w - t, m.area.h - t);
        canvas.fill_rect(pending, pal.pending_tint);
    }
    for &v in &hovered_variables(state) {
        band(canvas, m, v, with_opacity(pal.fill_in, 0.16));
    }
    let e = state.elimination();
    let gap = gap(m);
    let current = state.highlighted().map(|c| c.variable);
    for b in e.blocks() {
        let written = e.position(b.col) < k;
        if !written && !state.block_present(b.row, b.col) {
            continue;
        }
        let kind = state.l_block_kind(b.row, b.col).unwrap_or(BlockKind::Other);
        let fresh = kind == BlockKind::Fill
            && !written
            && matches!(b.origin, springs_solver::symbolic::BlockOrigin::Fill { created_by } if Some(created_by) == current);
        let color = block_color(pal, kind);
        let color = if written || fresh {
            color
        } else {
            with_opacity(color, PENDING_OPACITY)
        };
        fill_block(canvas, m, b.row, b.col, color, gap);
    }
    // The column written at this step.
    if let Some(c) = state.highlighted() {
        let p = e.position(c.variable);
        let x0 = m.area.x + m.edges[p];
        let x1 = m.area.x + m.edges[p + 1];
        let y0 = m.area.y + m.edges[p];
        let col = Area::new(x0, y0, x1 - x0, m.area.bottom() - y0);
        if let Some(r) = rect_path(col) {
            canvas.stroke(&r, &Pen::new(pal.halo, 3.4));
            canvas.stroke(&r, &Pen::new(pal.cursor, 1.4));
        }
    }
    outline_hovered_cell(canvas, state, m, Matrix::L);
    outline_area(canvas, m.area);
    draw_l_readouts(canvas, state, m);
}

/// Names along the axes when they fit, else a strip coloured by kind, so
/// the order (landmarks first? poses first?) reads at a glance.
pub(crate) fn draw_axes(canvas: &mut Canvas, state: &SparsityView, m: &MatrixArea, labels: bool) {
    let pal = canvas.palette();
    let model = state.model();
    let hovered = hovered_variables(state);
    let current = state.highlighted().map(|c| c.variable);
    if labels {
        let style = TextStyle::new(12.0)
            .color(pal.text_muted)
            .align(Align::Center)
            .baseline(Baseline::Middle);
        for (p, &v) in m.order.iter().enumerate() {
            let mid = 0.5 * (m.edges[p] + m.edges[p + 1]);
            let strong = hovered.contains(&v) || current == Some(v);
            let color = if strong {
                pal.text
            } else {
                kind_color(pal, model.variables[v].kind())
            };
            let label = format!("${}$", model.variables[v].name);
            let s = style.color(color);
            draw_text(
                canvas,
                &label,
                (m.area.x + mid, m.area.y - 0.5 * AXIS + 1.0),
                &s,
            );
            draw_text(canvas, &label, (m.area.x - 0.5 * AXIS, m.area.y + mid), &s);
        }
    } else {
        let t = 4.0;
        for (p, &v) in m.order.iter().enumerate() {
            let c = kind_color(pal, model.variables[v].kind());
            let c = if hovered.contains(&v) || current == Some(v) {
                pal.cursor
            } else {
                c
            };
            let (a, b) = (m.edges[p], m.edges[p + 1]);
            canvas.fill_rect(Area::new(m.area.x + a, m.area.y - t - 3.0, b - a, t), c);
            canvas.fill_rect(Area::new(m.area.x - t - 3.0, m.area.y + a, t, b - a), c);
        }
    }
}

fn kind_color(pal: &Palette, kind: VarKind) -> ColorU8 {
    match kind {
        VarKind::Pose => block_color(pal, BlockKind::Band),
        VarKind::Landmark => block_color(pal, BlockKind::Border),
        VarKind::Scalar => pal.nonzero,
    }
}

fn gap(m: &MatrixArea) -> f32 {
    if m.smallest_block() >= GAP_FROM {
        0.5
    } else {
        0.0
    }
}

/// Fills the block of variable `row`'s block row and `col`'s block column.
fn fill_block(
    canvas: &mut Canvas,
    m: &MatrixArea,
    row: usize,
    col: usize,
    color: ColorU8,
    gap: f32,
) {
    let (Some(r), Some(c)) = (position(m, row), position(m, col)) else {
        return;
    };
    if let Some(f) = m.block(r, c) {
        let w = (f.w - 2.0 * gap).max(m.pixel);
        let h = (f.h - 2.0 * gap).max(m.pixel);
        canvas.fill_rect(Area::new(f.x + gap, f.y + gap, w, h), color);
    }
}

fn position(m: &MatrixArea, v: usize) -> Option<usize> {
    m.position_of(v)
}

/// A translucent band over variable `v`'s block row and column.
fn band(canvas: &mut Canvas, m: &MatrixArea, v: usize, color: ColorU8) {
    let Some(p) = position(m, v) else { return };
    let (a, b) = (m.edges[p], m.edges[p + 1]);
    canvas.fill_rect(Area::new(m.area.x, m.area.y + a, m.area.w, b - a), color);
    canvas.fill_rect(Area::new(m.area.x + a, m.area.y, b - a, m.area.h), color);
}

fn outline_hovered_cell(canvas: &mut Canvas, state: &SparsityView, m: &MatrixArea, which: Matrix) {
    let pal = canvas.palette();
    let Some(Hover::Cell { matrix, row, col }) = state.hover else {
        return;
    };
    if matrix != which {
        return;
    }
    let (Some(r), Some(c)) = (position(m, row), position(m, col)) else {
        return;
    };
    if let Some(path) = m.block(r, c).and_then(|f| rect_path(f.inset(-1.0))) {
        canvas.stroke(&path, &Pen::new(pal.halo, 3.0));
        canvas.stroke(&path, &Pen::new(pal.text, 1.3));
    }
}

/// Thin rules between the poses and the landmarks in natural order: the
/// "bordered" of bordered-block-diagonal.
fn partition_rules(canvas: &mut Canvas, state: &SparsityView, m: &MatrixArea) {
    let pal = canvas.palette();
    let model = state.model();
    let n = model.num_variables();
    let pen = Pen::new(with_opacity(pal.text_muted, 0.55), 0.75).with_cap(LineCap::Butt);
    for p in 1..n {
        if model.variables[m.order[p]].kind() != model.variables[m.order[p - 1]].kind() {
            let t = m.edges[p];
            let f = m.area;
            if let Some(l) = line_path((f.x + t, f.y), (f.x + t, f.bottom())) {
                canvas.stroke(&l, &pen);
            }
            if let Some(l) = line_path((f.x, f.y + t), (f.right(), f.y + t)) {
                canvas.stroke(&l, &pen);
            }
        }
    }
}

fn outline_area(canvas: &mut Canvas, f: Area) {
    let pal = canvas.palette();
    if let Some(r) = rect_path(f) {
        canvas.stroke(&r, &Pen::new(pal.rule, 1.0));
    }
}

/// 45° hatching clipped to `f` by hand (the canvas has no clip).
fn hatch(canvas: &mut Canvas, f: Area, spacing: f32, color: ColorU8) {
    if !(f.w > 0.0 && f.h > 0.0) {
        return;
    }
    let pen = Pen::new(color, 0.8).with_cap(LineCap::Butt);
    // Lines x − y = c, for c across the frame.
    let mut c = -f.h + spacing * 0.5;
    while c < f.w {
        // Segment of x = y + c inside [0, w] × [0, h].
        let y_start = (-c).max(0.0);
        let y_end = (f.w - c).min(f.h);
        if y_end > y_start {
            let a = (f.x + y_start + c, f.y + y_start);
            let b = (f.x + y_end + c, f.y + y_end);
            if let Some(l) = line_path(a, b) {
                canvas.stroke(&l, &pen);
            }
        }
        c += spacing;
    }
}

/// The readouts in L's empty upper triangle, right-aligned at the top.
fn draw_l_readouts(canvas: &mut Canvas, state: &SparsityView, m: &MatrixArea) {
    let pal = canvas.palette();
    if m.area.w < 150.0 {
        return;
    }
    let r = state.readouts();
    let lines: Vec<String> = if r.step >= r.steps {
        vec![
            format!("nnz($L$) = {}", count(r.nnz_l as u64)),
            format!("{} of dense", percent(r.density)),
            format!(
                "{} fill edge{}",
                count(r.fill_edges as u64),
                if r.fill_edges == 1 { "" } else { "s" }
            ),
            format!("{} flops", flops(r.flops)),
        ]
    } else {
        vec![
            format!(
                "nnz so far {} of {}",
                count(r.nnz_l_written as u64),
                count(r.nnz_l as u64)
            ),
            format!(
                "fill so far {} of {}",
                count(r.fill_so_far as u64),
                count(r.fill_edges as u64)
            ),
            format!("{} columns to go", count((r.steps - r.step) as u64)),
        ]
    };
    let x = m.area.right() - 6.0;
    let mut y = m.area.y + 8.0;
    for (i, line) in lines.iter().enumerate() {
        let (size, color) = if i == 0 {
            (12.0, pal.text)
        } else {
            (12.0, pal.text_muted)
        };
        let style = TextStyle::new(size)
            .color(color)
            .align(Align::Right)
            .baseline(Baseline::Top)
            .halo(2.0);
        draw_text(canvas, line, (x, y), &style);
        y += if i == 0 { 17.0 } else { 16.0 };
    }
}
