//! The factor graph at the current step: factors as springs (coloured as
//! the blocks they write), variables as glyphs, the eliminated ones hollow,
//! the fill edges made so far in the fill colour — the last step's
//! variable ringed, the springs it had (dashed) replaced by springs between
//! its neighbours (thick).

use crate::canvas::{
    circle_path, diamond, diamond_points, draw_outlined, draw_text, line_path, square,
    with_opacity, Align, Baseline, Canvas, Palette, Pen, Segment, TextStyle,
};
use springs_solver::VarKind;

use super::layout::SparsityLayout;
use super::style::block_color;
use super::{BlockKind, Hover, Matrix, SparsityView};

/// Radius of a pose's disc, half-diagonal of a landmark's diamond (small
/// graphs; larger ones use [`glyph_scale`] of these).
const POSE_R: f32 = 4.2;
const LANDMARK_R: f32 = 5.2;
/// Graphs up to this many variables get every name and a square per factor.
const SMALL: usize = 40;
/// Opacity of a spring whose variable is eliminated: gone, but remembered.
const GONE: f32 = 0.13;

pub(crate) fn draw_graph(canvas: &mut Canvas, state: &SparsityView, lay: &SparsityLayout) {
    let pal = canvas.palette();
    let model = state.model();
    let view = &lay.view;
    let n = model.num_variables();
    let at = |v: usize| view.to_css(model.variables[v].position);
    let small = n <= SMALL;
    let thin = if small { 1.0 } else { 0.7 };

    // Springs are round-capped straight lines: capsules, each group in
    // one batch (Canvas::segments, many times faster than tiny-skia's
    // strokes for the Apartment's hundreds), the groups in this order.
    let spring = |a: usize, b: usize, width: f32, color| (at(a), at(b), width, color);
    // Every Ω edge, faded once either end is eliminated.
    let mut dead = Vec::new();
    let mut live_edges = Vec::new();
    for (a, b) in model.edges() {
        let kind = model.block_kind(a, b).unwrap_or(BlockKind::Other);
        let live = state.drawn_live(a) && state.drawn_live(b);
        let pen = spring_pen(pal, kind);
        let width = pen.width * thin;
        if live {
            live_edges.push(spring(a, b, width, pen.color));
        } else {
            dead.push(spring(a, b, width, with_opacity(pen.color, GONE)));
        }
    }
    // Fill made so far: the dead under the live springs, the live over
    // them (it is what is new); the current step's is drawn last, thick.
    let current = state.highlighted();
    let step = state.step();
    let e = state.elimination();
    let mut live_fill = Vec::new();
    for f in e.fills() {
        let made = e.position(f.created_by) < step;
        let now = current.is_some_and(|c| c.variable == f.created_by);
        if !made || now {
            continue;
        }
        if state.drawn_live(f.a) && state.drawn_live(f.b) {
            let color = with_opacity(pal.fill_in, 0.85);
            live_fill.push(spring(f.a, f.b, 1.3 * thin, color));
        } else {
            let color = with_opacity(pal.fill_in, 0.22);
            dead.push(spring(f.a, f.b, 1.3 * thin, color));
        }
    }
    canvas.segments(dead);
    canvas.segments(live_edges);
    canvas.segments(live_fill);
    // Factor squares (small graphs): a factor graph, not just a graph.
    if small {
        draw_factor_squares(canvas, state, lay);
    }
    if let Some(c) = current {
        let from = at(c.variable);
        for &u in &c.clique {
            if let Some(p) = line_path(from, at(u)) {
                canvas.stroke(
                    &p,
                    &Pen::new(with_opacity(pal.cursor, 0.7), 1.1).dashed(3.0, 2.5),
                );
            }
        }
        for f in &c.fill {
            canvas.segments([spring(f.a, f.b, 4.6, pal.halo)]);
            canvas.segments([spring(f.a, f.b, 2.6, pal.fill_in)]);
        }
    }

    // Variables.
    let hovered = hovered_variables(state);
    // In id order, so glyphs that overlap stack as they always did; runs
    // of pose discs go to the canvas as one batch.
    let mut discs = Vec::new();
    for v in 0..n {
        if !pose_discs(&mut discs, canvas.palette(), state, v, at(v)) {
            canvas.segments(discs.drain(..));
            draw_landmark(canvas, state, v, at(v));
        }
    }
    canvas.segments(discs);
    if let Some(c) = current {
        ring(
            canvas,
            state,
            c.variable,
            at(c.variable),
            4.5,
            Pen::new(pal.cursor, 1.8),
        );
        for &u in &c.clique {
            ring(canvas, state, u, at(u), 2.6, Pen::new(pal.cursor, 1.1));
        }
    }
    if let Some(v) = state.selected.filter(|&v| v < n) {
        ring(
            canvas,
            state,
            v,
            at(v),
            4.0,
            Pen::new(pal.text, 1.2).dashed(2.5, 2.0),
        );
    }
    for &v in &hovered {
        ring(canvas, state, v, at(v), 3.0, Pen::new(pal.fill_in, 2.0));
    }

    // Names: all of them on small graphs, else only the ones in play.
    let crowd = current.map_or(0, |c| c.clique.len()) > 8;
    let named: Vec<usize> = (0..n)
        .filter(|&v| {
            let key = current.is_some_and(|c| c.variable == v)
                || hovered.contains(&v)
                || state.selected == Some(v);
            let clique = current.is_some_and(|c| c.clique.contains(&v));
            small || key || (clique && !crowd)
        })
        .collect();
    let style = TextStyle::new(12.0)
        .baseline(Baseline::Middle)
        .align(Align::Center)
        .halo(2.0);
    let spots = label_spots(state, lay, &named);
    for (&v, spot) in named.iter().zip(spots) {
        let in_play = current.is_some_and(|c| c.variable == v || c.clique.contains(&v))
            || hovered.contains(&v)
            || state.selected == Some(v);
        let color = if in_play {
            pal.text
        } else if state.drawn_live(v) {
            pal.text_muted
        } else {
            with_opacity(pal.text_muted, 0.5)
        };
        let label = format!("${}$", model.variables[v].name);
        draw_text(canvas, &label, spot, &style.color(color));
    }
}

/// Where to put each named variable's label: of eight spots around it, the
/// one farthest from other glyphs, springs and labels already placed
/// (greedy, in id order), preferring outward from the graph's centre.
fn label_spots(state: &SparsityView, lay: &SparsityLayout, named: &[usize]) -> Vec<(f32, f32)> {
    const R: f32 = 11.5;
    let model = state.model();
    let pts: Vec<(f32, f32)> = model
        .variables
        .iter()
        .map(|v| lay.view.to_css(v.position))
        .collect();
    let segments: Vec<((f32, f32), (f32, f32))> =
        model.edges().map(|(a, b)| (pts[a], pts[b])).collect();
    let center = centroid(state, lay);
    let mut placed: Vec<(f32, f32)> = Vec::with_capacity(named.len());
    for &v in named {
        let p = pts[v];
        let out = away(p, center);
        let mut best = (f32::INFINITY, (p.0 + R, p.1));
        for &(dx, dy) in &DIRECTIONS {
            let c = (p.0 + dx * R, p.1 + dy * R);
            let mut cost = 0.0;
            for (u, &q) in pts.iter().enumerate() {
                if u != v {
                    cost += (14.0 - dist(c, q)).max(0.0).powi(2);
                }
            }
            for &(a, b) in &segments {
                cost += 0.5 * (7.0 - segment_distance(c, a, b)).max(0.0).powi(2);
            }
            for &q in &placed {
                cost += 2.0 * (16.0 - dist(c, q)).max(0.0).powi(2);
            }
            if !lay.graph.contains(c.0, c.1) {
                cost += 400.0;
            }
            cost -= 6.0 * (dx * out.0 + dy * out.1);
            if cost < best.0 {
                best = (cost, c);
            }
        }
        placed.push(best.1);
    }
    placed
}

/// The eight compass directions on screen, east first, counter-clockwise.
const DIRECTIONS: [(f32, f32); 8] = [
    (1.0, 0.0),
    (D, -D),
    (0.0, -1.0),
    (-D, -D),
    (-1.0, 0.0),
    (-D, D),
    (0.0, 1.0),
    (D, D),
];
const D: f32 = std::f32::consts::FRAC_1_SQRT_2;

fn dist(a: (f32, f32), b: (f32, f32)) -> f32 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

fn segment_distance(p: (f32, f32), a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(p, (a.0 + t * dx, a.1 + t * dy))
}

pub(crate) fn spring_pen(pal: &Palette, kind: BlockKind) -> Pen {
    let width = match kind {
        BlockKind::Border => 0.9,
        BlockKind::LoopClosure => 1.8,
        _ => 1.5,
    };
    let color = match kind {
        BlockKind::Border => with_opacity(block_color(pal, kind), 0.75),
        _ => block_color(pal, kind),
    };
    Pen::new(color, width)
}

fn draw_factor_squares(canvas: &mut Canvas, state: &SparsityView, lay: &SparsityLayout) {
    let pal = canvas.palette();
    let model = state.model();
    let at = |v: usize| lay.view.to_css(model.variables[v].position);
    let centroid = centroid(state, lay);
    for f in &model.factors {
        let live = f.variables.iter().all(|&v| state.drawn_live(v));
        let (center, color) = match f.variables.as_slice() {
            [a] => {
                // A unary factor (a prior): a square on a stub, pointing away.
                let p = at(*a);
                let (dx, dy) = away(p, centroid);
                let (dx, dy) = (-dy * 0.6 + dx * 0.8, dx * 0.6 + dy * 0.8);
                let q = (p.0 - dx * 13.0, p.1 - dy * 13.0);
                if let Some(stub) = line_path(p, q) {
                    let c = if live {
                        pal.text_muted
                    } else {
                        with_opacity(pal.text_muted, 0.3)
                    };
                    canvas.stroke(&stub, &Pen::new(c, 1.0));
                }
                (q, pal.text_muted)
            }
            [a, b] => {
                let (p, q) = (at(*a), at(*b));
                let kind = model.block_kind(*a, *b).unwrap_or(BlockKind::Other);
                (
                    (0.5 * (p.0 + q.0), 0.5 * (p.1 + q.1)),
                    block_color(pal, kind),
                )
            }
            _ => continue,
        };
        let color = if live {
            color
        } else {
            with_opacity(color, 0.25)
        };
        if let Some(sq) = square(center, 2.1) {
            draw_outlined(canvas, &sq, color, pal.halo, if live { 0.8 } else { 0.0 });
        }
    }
}

/// Glyphs shrink on graphs too big to name every variable.
fn glyph_scale(state: &SparsityView) -> f32 {
    match state.model().num_variables() {
        n if n <= SMALL => 1.0,
        n if n <= 5 * SMALL => 0.72,
        _ => 0.45,
    }
}

/// A pose's glyph as discs (capsules of no length, many times faster than
/// tiny-skia's circle paths): a live one ringed in the halo colour, an
/// eliminated one hollow, ringed faintly (the background disc first, so
/// springs stay hidden under the ring's inner half). False, and nothing
/// pushed, for a landmark.
fn pose_discs(
    discs: &mut Vec<Segment>,
    pal: &Palette,
    state: &SparsityView,
    v: usize,
    p: (f32, f32),
) -> bool {
    if state.model().variables[v].kind() == VarKind::Landmark {
        return false;
    }
    let g = glyph_scale(state);
    let r = POSE_R * g;
    let color = block_color(pal, BlockKind::Band);
    let mut disc = |radius: f32, color| discs.push((p, p, 2.0 * radius, color));
    if state.drawn_live(v) {
        disc(r + 1.2 * g, pal.halo);
        disc(r, color);
    } else {
        disc(r, pal.background);
        disc(r + 0.5, with_opacity(color, 0.45));
        disc(r - 0.5, pal.background);
    }
    true
}

/// A landmark's glyph: a diamond, ringed in the halo colour while live
/// (Canvas::outlined_polygon), hollow and faint once eliminated.
fn draw_landmark(canvas: &mut Canvas, state: &SparsityView, v: usize, p: (f32, f32)) {
    let pal = canvas.palette();
    let g = glyph_scale(state);
    let color = block_color(pal, BlockKind::Border);
    if state.drawn_live(v) {
        let points = diamond_points(p, LANDMARK_R * g);
        canvas.outlined_polygon(&points, color, pal.halo, 1.2 * g);
    } else if let Some(path) = diamond(p, LANDMARK_R * g) {
        canvas.fill(&path, pal.background);
        canvas.stroke(&path, &Pen::new(with_opacity(color, 0.45), 1.0));
    }
}

fn ring(canvas: &mut Canvas, state: &SparsityView, v: usize, p: (f32, f32), gap: f32, pen: Pen) {
    let g = glyph_scale(state);
    let path = match state.model().variables[v].kind() {
        VarKind::Landmark => diamond(p, LANDMARK_R * g + gap * 1.3),
        _ => circle_path(p, POSE_R * g + gap),
    };
    if let Some(path) = path {
        canvas.stroke(&path, &pen);
    }
}

/// The variables a hover points at: one, or a cell's two.
pub(crate) fn hovered_variables(state: &SparsityView) -> Vec<usize> {
    let n = state.model().num_variables();
    let mut out = match state.hover {
        Some(Hover::Variable { id }) => vec![id],
        Some(Hover::Cell { row, col, matrix }) => {
            let _: Matrix = matrix;
            if row == col {
                vec![row]
            } else {
                vec![row, col]
            }
        }
        None => Vec::new(),
    };
    out.retain(|&v| v < n);
    out
}

fn centroid(state: &SparsityView, lay: &SparsityLayout) -> (f32, f32) {
    let vars = &state.model().variables;
    if vars.is_empty() {
        return (0.0, 0.0);
    }
    let (mut x, mut y) = (0.0f64, 0.0f64);
    for v in vars {
        x += v.position[0];
        y += v.position[1];
    }
    let k = vars.len() as f64;
    lay.view.to_css([x / k, y / k])
}

/// Unit direction from `c` to `p` on screen; down-right when they coincide.
fn away(p: (f32, f32), c: (f32, f32)) -> (f32, f32) {
    let (dx, dy) = (p.0 - c.0, p.1 - c.1);
    let n = (dx * dx + dy * dy).sqrt();
    if n.is_finite() && n > 1.0 {
        (dx / n, dy / n)
    } else {
        (0.8, 0.6)
    }
}
