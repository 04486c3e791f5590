//! What is under the pointer: a block of Ω or L, a variable's name on a
//! matrix axis, or a variable on the graph — measured under exactly the
//! layout the renderer used.

use super::layout::{layout, MatrixArea, AXIS};
use super::{Hover, Matrix, SparsityView};

/// How far from a variable's centre a pointer still names it, CSS px.
pub const VARIABLE_SLOP: f32 = 9.0;

/// The cell or variable under the pointer, if any.
///
/// `width_px`, `height_px` and `dpr` are what
/// [`render_sparsity`](super::render_sparsity) was given; `(x_css, y_css)`
/// is the pointer in CSS pixels from the canvas' top-left corner
/// (`PointerEvent.offsetX/Y`). L's upper triangle is empty by construction
/// and hits nothing.
pub fn hit_test_sparsity(
    state: &SparsityView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    x_css: f32,
    y_css: f32,
) -> Option<Hover> {
    if !(x_css.is_finite() && y_css.is_finite()) {
        return None;
    }
    let lay = layout(state, width_px, height_px, dpr);
    for (m, matrix) in [(&lay.omega, Matrix::Omega), (&lay.l, Matrix::L)] {
        if let Some(h) = hit_matrix(m, matrix, x_css, y_css) {
            return Some(h);
        }
    }
    if !lay.graph.contains(x_css, y_css) {
        return None;
    }
    let model = state.model();
    let mut best: Option<(usize, f32)> = None;
    for (v, var) in model.variables.iter().enumerate() {
        let (px, py) = lay.view.to_css(var.position);
        let d = ((px - x_css).powi(2) + (py - y_css).powi(2)).sqrt();
        if d <= VARIABLE_SLOP && best.is_none_or(|(_, b)| d < b) {
            best = Some((v, d));
        }
    }
    best.map(|(id, _)| Hover::Variable { id })
}

fn hit_matrix(m: &MatrixArea, matrix: Matrix, x: f32, y: f32) -> Option<Hover> {
    let (dx, dy) = (x - m.area.x, y - m.area.y);
    let col = m.position_at(dx);
    let row = m.position_at(dy);
    match (row, col) {
        (Some(r), Some(c)) => {
            if matrix == Matrix::L && r < c {
                return None;
            }
            Some(Hover::Cell {
                matrix,
                row: m.order[r],
                col: m.order[c],
            })
        }
        // The axis strips: a variable's name above its column or left of
        // its row.
        (None, Some(c)) if (-AXIS..0.0).contains(&dy) => Some(Hover::Variable { id: m.order[c] }),
        (Some(r), None) if (-AXIS..0.0).contains(&dx) => Some(Hover::Variable { id: m.order[r] }),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparsity::Preset;

    #[test]
    fn cells_axes_and_variables_are_found_at_any_dpr() {
        let s = SparsityView::new(Preset::Hub).unwrap();
        for dpr in [1.0, 2.0] {
            let (w, h) = ((960.0 * dpr) as u32, (420.0 * dpr) as u32);
            let lay = layout(&s, w, h, dpr);
            let f = lay.omega.block(8, 3).unwrap();
            let hit = hit_test_sparsity(&s, w, h, dpr, f.x + 0.5 * f.w, f.y + 0.5 * f.h);
            assert_eq!(
                hit,
                Some(Hover::Cell {
                    matrix: Matrix::Omega,
                    row: 8,
                    col: 3
                })
            );
            let l = &lay.l;
            let top = hit_test_sparsity(&s, w, h, dpr, l.area.x + 2.0, l.area.y - 5.0);
            assert_eq!(top, Some(Hover::Variable { id: l.order[0] }));
            // Upper triangle of L: nothing.
            let ur = (l.area.right() - 2.0, l.area.y + 2.0);
            assert_eq!(hit_test_sparsity(&s, w, h, dpr, ur.0, ur.1), None);
            let p = lay.view.to_css(s.model().variables[5].position);
            assert_eq!(
                hit_test_sparsity(&s, w, h, dpr, p.0 + 2.0, p.1),
                Some(Hover::Variable { id: 5 })
            );
        }
        assert_eq!(hit_test_sparsity(&s, 960, 420, 1.0, f32::NAN, 3.0), None);
        assert_eq!(hit_test_sparsity(&s, 0, 0, f32::INFINITY, 0.0, 0.0), None);
    }
}
