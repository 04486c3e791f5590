//! Glyphs in CSS pixels: pose arrowheads, arrows, and point markers.
//!
//! Sizes are screen sizes, not world sizes, so a pose reads the same at any
//! zoom; directions are unit vectors on screen (y down), as
//! [`ViewTransform::heading_to_css`](super::ViewTransform::heading_to_css)
//! returns them.

use tiny_skia::{Path, PathBuilder};

use super::{polygon_path, Canvas, Pen};
use tiny_skia::ColorU8;

/// A pose glyph: a slim arrowhead of length `len` centred on `at` and
/// pointing along `dir`, with a notched tail so the heading reads at a glance.
pub fn pose_glyph(at: (f32, f32), dir: (f32, f32), len: f32) -> Option<Path> {
    polygon_path(&pose_glyph_points(at, dir, len)?)
}

/// [`pose_glyph`]'s corners: tip, left, notch, right.
pub fn pose_glyph_points(at: (f32, f32), dir: (f32, f32), len: f32) -> Option<[(f32, f32); 4]> {
    let (ux, uy) = normalized(dir)?;
    let (nx, ny) = (-uy, ux);
    let (half, w) = (0.5 * len, 0.36 * len);
    let tip = (at.0 + ux * half * 1.2, at.1 + uy * half * 1.2);
    let left = (at.0 - ux * half + nx * w, at.1 - uy * half + ny * w);
    let notch = (at.0 - ux * half * 0.45, at.1 - uy * half * 0.45);
    let right = (at.0 - ux * half - nx * w, at.1 - uy * half - ny * w);
    Some([tip, left, notch, right])
}

/// A filled triangular arrowhead with its tip at `tip`, pointing along `dir`.
pub fn arrow_head(tip: (f32, f32), dir: (f32, f32), len: f32, width: f32) -> Option<Path> {
    let (ux, uy) = normalized(dir)?;
    let (nx, ny) = (-uy, ux);
    let base = (tip.0 - ux * len, tip.1 - uy * len);
    let hw = 0.5 * width;
    polygon_path(&[
        tip,
        (base.0 + nx * hw, base.1 + ny * hw),
        (base.0 - nx * hw, base.1 - ny * hw),
    ])
}

/// An arrow from `from` to `to`: the shaft stops at the head's base so a
/// wide pen does not poke through the tip.
pub fn draw_arrow(canvas: &mut Canvas, from: (f32, f32), to: (f32, f32), pen: &Pen, head: f32) {
    let d = (to.0 - from.0, to.1 - from.1);
    let Some((ux, uy)) = normalized(d) else {
        return;
    };
    let length = (d.0 * d.0 + d.1 * d.1).sqrt();
    let shaft_end = if length > head {
        (to.0 - ux * head * 0.8, to.1 - uy * head * 0.8)
    } else {
        from
    };
    let mut pb = PathBuilder::new();
    pb.move_to(from.0, from.1);
    pb.line_to(shaft_end.0, shaft_end.1);
    if let Some(p) = pb.finish() {
        canvas.stroke(&p, pen);
    }
    if let Some(h) = arrow_head(to, (ux, uy), head, head * 0.75) {
        canvas.fill(&h, pen.color);
    }
}

/// A diamond (square on its corner) of half-diagonal `r`.
pub fn diamond(at: (f32, f32), r: f32) -> Option<Path> {
    polygon_path(&diamond_points(at, r))
}

/// [`diamond`]'s corners: top, right, bottom, left.
pub fn diamond_points(at: (f32, f32), r: f32) -> [(f32, f32); 4] {
    [
        (at.0, at.1 - r),
        (at.0 + r, at.1),
        (at.0, at.1 + r),
        (at.0 - r, at.1),
    ]
}

/// An upright square of half-side `r`.
pub fn square(at: (f32, f32), r: f32) -> Option<Path> {
    polygon_path(&[
        (at.0 - r, at.1 - r),
        (at.0 + r, at.1 - r),
        (at.0 + r, at.1 + r),
        (at.0 - r, at.1 + r),
    ])
}

/// An × of half-size `r`, to be stroked.
pub fn cross(at: (f32, f32), r: f32) -> Option<Path> {
    let mut pb = PathBuilder::new();
    pb.move_to(at.0 - r, at.1 - r);
    pb.line_to(at.0 + r, at.1 + r);
    pb.move_to(at.0 - r, at.1 + r);
    pb.line_to(at.0 + r, at.1 - r);
    pb.finish()
}

/// Fills `path` with `fill` and outlines it with a `ring`-wide `outline`
/// (drawn first, so the outline only shows outside the fill).
pub fn draw_outlined(canvas: &mut Canvas, path: &Path, fill: ColorU8, outline: ColorU8, ring: f32) {
    if ring > 0.0 {
        canvas.stroke(path, &Pen::new(outline, 2.0 * ring));
    }
    canvas.fill(path, fill);
}

fn normalized(d: (f32, f32)) -> Option<(f32, f32)> {
    let n = (d.0 * d.0 + d.1 * d.1).sqrt();
    (n.is_finite() && n > 1e-6).then(|| (d.0 / n, d.1 / n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glyphs_refuse_degenerate_directions() {
        assert!(pose_glyph((0.0, 0.0), (0.0, 0.0), 8.0).is_none());
        assert!(pose_glyph((0.0, 0.0), (f32::NAN, 1.0), 8.0).is_none());
        let g = pose_glyph((10.0, 10.0), (1.0, 0.0), 8.0).unwrap();
        // Points right: the tip is the rightmost point.
        assert!((g.bounds().right() - 14.8).abs() < 1e-4);
    }
}
