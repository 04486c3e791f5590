//! Labels beside springs: the hovered one, the worst one ("e = 35σ") and the
//! false loop closure. Each sits off the spring's midpoint on the side away
//! from the map's centre, kept inside the map and off the other labels.

use tiny_skia::ColorU8;

use crate::canvas::{draw_text, text_width, Align, Area, Baseline, Canvas};
use crate::canvas::{with_opacity, Palette, TextStyle};

use super::layout::SmootherLayout;
use super::map::PRIOR_RING;
use super::view::{drawable, sigma_markup};
use super::{SmootherView, Spring, SpringKind};

const GAP: f32 = 7.0;
const MAIN: f32 = 13.5;
const NOTE: f32 = 12.0;

struct Line {
    text: String,
    size: f32,
    color: ColorU8,
}

pub(crate) fn draw_callouts(canvas: &mut Canvas, state: &SmootherView, lay: &SmootherLayout) {
    let pal = canvas.palette();
    let hovered = state
        .hovered
        .filter(|&i| state.springs.get(i).is_some_and(drawable));
    let worst = state.worst_spring();
    let mut plan: Vec<(usize, Vec<Line>)> = Vec::new();
    if let Some(i) = hovered {
        let s = &state.springs[i];
        let mut lines = vec![sigma_line(pal, s), note(&s.label, pal.text)];
        lines.extend(weight_line(pal, s));
        plan.push((i, lines));
    }
    if let Some(i) = worst.filter(|&w| Some(w) != hovered) {
        let s = &state.springs[i];
        let mut lines = vec![sigma_line(pal, s)];
        if s.kind == SpringKind::FalseClosure {
            lines.push(note(&false_note(s), pal.text_muted));
        } else {
            lines.extend(weight_line(pal, s));
        }
        plan.push((i, lines));
    }
    for (i, s) in state.springs.iter().enumerate() {
        let shown = Some(i) == hovered || Some(i) == worst;
        if s.kind == SpringKind::FalseClosure && !shown && drawable(s) {
            plan.push((i, vec![note(&false_note(s), pal.text_muted)]));
        }
    }

    let center = content_center(state, lay);
    let mut placed: Vec<Area> = Vec::new();
    for (i, lines) in plan {
        let s = &state.springs[i];
        let block = place(s, &lines, lay, center, &placed);
        draw_block(canvas, &lines, block);
        placed.push(block);
    }
}

fn sigma_line(pal: &Palette, s: &Spring) -> Line {
    Line {
        text: sigma_markup(s.e),
        size: MAIN,
        color: ramp_text(pal, s.e),
    }
}

/// "false loop closure", and its weight once a robust kernel has turned it
/// down: "false loop closure, $w$ = 2×10⁻⁵".
fn false_note(s: &Spring) -> String {
    match weight_text(s.weight) {
        Some(w) => format!("false loop closure, {w}"),
        None => "false loop closure".to_string(),
    }
}

fn weight_line(pal: &Palette, s: &Spring) -> Option<Line> {
    weight_text(s.weight).map(|w| note(&w, pal.text_muted))
}

/// `"$w$ = 0.052"`, `"$w$ = 2×10⁻⁵"`; `None` at full weight (or nonsense).
pub(crate) fn weight_text(w: f64) -> Option<String> {
    if !(0.0..0.9995).contains(&w) {
        return None;
    }
    Some(format!("$w$ = {}", crate::format::weight(w)))
}

fn note(text: &str, color: ColorU8) -> Line {
    Line {
        text: text.to_string(),
        size: NOTE,
        color,
    }
}

/// Label colour: the spring's own colour once it is tense, body text while
/// calm (the calm blue-grey is too light to read as text).
fn ramp_text(pal: &Palette, e: f64) -> ColorU8 {
    if e.is_finite() && e.abs() < 2.0 {
        pal.text
    } else {
        pal.residual(e)
    }
}

fn block_size(lines: &[Line]) -> (f32, f32) {
    let w = lines
        .iter()
        .map(|l| text_width(&l.text, l.size))
        .fold(0.0, f32::max);
    let h = lines.iter().map(|l| line_height(l.size)).sum::<f32>();
    (w, h)
}

fn line_height(size: f32) -> f32 {
    size * 1.25
}

fn content_center(state: &SmootherView, lay: &SmootherLayout) -> (f32, f32) {
    let pts: Vec<(f32, f32)> = state
        .estimate
        .iter()
        .map(|p| lay.view.to_css(p.position))
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    if pts.is_empty() {
        return (lay.map.x + 0.5 * lay.map.w, lay.map.y + 0.5 * lay.map.h);
    }
    let n = pts.len() as f32;
    let sx: f32 = pts.iter().map(|p| p.0).sum();
    let sy: f32 = pts.iter().map(|p| p.1).sum();
    (sx / n, sy / n)
}

/// The label's box: off the midpoint along the spring's normal, on the side
/// away from `center`; flipped to the other side if it would overlap an
/// earlier label, then kept inside the map.
fn place(
    s: &Spring,
    lines: &[Line],
    lay: &SmootherLayout,
    center: (f32, f32),
    placed: &[Area],
) -> Area {
    let (w, h) = block_size(lines);
    let a = lay.view.to_css(s.from);
    let (mid, normal, reach) = if s.kind == SpringKind::Prior {
        let n = unit((a.0 - center.0, a.1 - center.1)).unwrap_or((0.0, 1.0));
        (a, n, PRIOR_RING + GAP)
    } else {
        let b = lay.view.to_css(s.to);
        let mid = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        let n = unit((a.1 - b.1, b.0 - a.0)).unwrap_or((0.0, -1.0));
        let away = (mid.0 - center.0) * n.0 + (mid.1 - center.1) * n.1;
        let n = if away < 0.0 || (away.abs() < 1e-3 && n.1 > 0.0) {
            (-n.0, -n.1)
        } else {
            n
        };
        (mid, n, GAP + 2.0)
    };
    let boxed = |n: (f32, f32)| -> Area {
        let anchor = (mid.0 + n.0 * reach, mid.1 + n.1 * reach);
        // Which corner or edge of the box touches the anchor follows n.
        let x = if n.0 > 0.35 {
            anchor.0
        } else if n.0 < -0.35 {
            anchor.0 - w
        } else {
            anchor.0 - 0.5 * w
        };
        let y = if n.1 > 0.35 {
            anchor.1
        } else if n.1 < -0.35 {
            anchor.1 - h
        } else {
            anchor.1 - 0.5 * h
        };
        clamp_into(Area::new(x, y, w, h), lay.map.inset(8.0))
    };
    let first = boxed(normal);
    if !placed.iter().any(|p| overlaps(p, &first)) {
        return first;
    }
    let second = boxed((-normal.0, -normal.1));
    if !placed.iter().any(|p| overlaps(p, &second)) {
        return second;
    }
    let mut shifted = first;
    while placed.iter().any(|p| overlaps(p, &shifted)) && shifted.bottom() < lay.map.bottom() {
        shifted.y += 4.0;
    }
    shifted
}

fn clamp_into(f: Area, area: Area) -> Area {
    let x = f.x.min(area.right() - f.w).max(area.x);
    let y = f.y.min(area.bottom() - f.h).max(area.y);
    Area::new(x, y, f.w, f.h)
}

fn overlaps(a: &Area, b: &Area) -> bool {
    a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom()
}

fn unit(d: (f32, f32)) -> Option<(f32, f32)> {
    let n = (d.0 * d.0 + d.1 * d.1).sqrt();
    (n.is_finite() && n > 1e-3).then(|| (d.0 / n, d.1 / n))
}

fn draw_block(canvas: &mut Canvas, lines: &[Line], block: Area) {
    let pal = canvas.palette();
    // A translucent knockout: lines under the label fade instead of
    // threading between the glyphs.
    let knockout = Area::new(block.x - 3.0, block.y - 1.0, block.w + 6.0, block.h + 2.0);
    canvas.fill_rect(knockout, with_opacity(pal.background, 0.85));
    let mut y = block.y;
    for l in lines {
        let lh = line_height(l.size);
        let style = TextStyle::new(l.size)
            .color(l.color)
            .align(Align::Left)
            .baseline(Baseline::Middle);
        draw_text(canvas, &l.text, (block.x, y + 0.5 * lh), &style);
        y += lh;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_read_like_the_chapter_table() {
        assert_eq!(weight_text(1.0), None);
        assert_eq!(weight_text(0.052).as_deref(), Some("$w$ = 0.052"));
        assert_eq!(weight_text(0.0009).as_deref(), Some("$w$ = 9×10⁻⁴"));
        assert_eq!(weight_text(0.00002).as_deref(), Some("$w$ = 2×10⁻⁵"));
        assert_eq!(weight_text(f64::NAN), None);
    }
}
