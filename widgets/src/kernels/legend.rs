//! The legend, which is also the readout table: for each kernel its line,
//! name and parameter ([`draw_legend`]), and — when shown — its ρ, ρ′ and w
//! at the marker ([`draw_readouts`], which follow the marker's drag). A
//! hidden kernel's entry stays, greyed, so a click can bring it back.

use crate::canvas::{
    draw_text, line_path, rect_path, text_width, Area, Baseline, Canvas, Pen, TextStyle,
};

use super::layout::KernelsLayout;
use super::style;
use super::view::KernelsView;
use crate::format;

const NAME: f32 = 12.0;
const VALUES: f32 = 12.0;
/// The swatch's length, before the name.
const SWATCH: f32 = 22.0;

/// Whether the entries are tall enough for a second line, the readouts.
fn two_lines(lay: &KernelsLayout) -> bool {
    lay.legend.first().is_some_and(|(_, f)| f.h >= 30.0)
}

/// Each entry's swatch, name and parameter.
pub(crate) fn draw_legend(canvas: &mut Canvas, state: &KernelsView, lay: &KernelsLayout) {
    let pal = canvas.palette();
    let two_lines = two_lines(lay);
    for &(k, area) in &lay.legend {
        let on = state.is_shown(k);
        let mid = if two_lines {
            area.y + 8.0
        } else {
            area.y + 0.5 * area.h
        };
        // The swatch: the curve's own pen, or an empty box when hidden.
        let (sx, sw) = (area.x, SWATCH);
        if on {
            if let Some(l) = line_path((sx, mid), (sx + sw, mid)) {
                canvas.stroke(&l, &style::pen(pal, k, 1.0));
            }
        } else if let Some(r) = rect_path(Area::new(sx + 5.0, mid - 5.0, 10.0, 10.0)) {
            canvas.stroke(&r, &Pen::new(pal.rule, 1.0));
        }
        let ink = if on { pal.text } else { pal.text_muted };
        let name_style = TextStyle::new(NAME).color(ink).baseline(Baseline::Middle);
        let mut x = sx + sw + 6.0;
        if let Some((_, _, w, _)) = draw_text(canvas, k.label(), (x, mid), &name_style) {
            x += w + 5.0;
        }
        if let Some(p) = style::parameter(k, state.param()) {
            let s = name_style.color(pal.text_muted);
            draw_text(canvas, &p, (x, mid), &s);
        }
    }
}

/// Each shown entry's values at the marker, on its second line (when the
/// entries have two).
pub(crate) fn draw_readouts(canvas: &mut Canvas, state: &KernelsView, lay: &KernelsLayout) {
    let pal = canvas.palette();
    if !two_lines(lay) {
        return;
    }
    for &(k, area) in &lay.legend {
        if !state.is_shown(k) {
            continue;
        }
        let (sx, sw) = (area.x, SWATCH);
        let r = state.readout(k);
        let (rho, influence, weight) = (
            format::value(r.rho),
            format::value(r.influence),
            format::value(r.weight),
        );
        // Narrow entries drop the gaps, then ρ, rather than overflow.
        let room = area.right() - (sx + sw + 6.0);
        let text = [
            format!("ρ {rho}   ρ′ {influence}   $w$ {weight}"),
            format!("ρ {rho}  ρ′ {influence}  $w$ {weight}"),
            format!("ρ′ {influence}  $w$ {weight}"),
        ]
        .into_iter()
        .find(|t| text_width(t, VALUES) <= room)
        .unwrap_or_else(|| format!("$w$ {weight}"));
        let s = TextStyle::new(VALUES)
            .color(pal.text_muted)
            .baseline(Baseline::Middle);
        draw_text(canvas, &text, (sx + sw + 6.0, area.y + 25.0), &s);
    }
}
