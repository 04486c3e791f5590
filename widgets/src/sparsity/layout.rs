//! Where things go, shared by rendering and hit testing so the two never
//! disagree. Wide figures (≥ 640 CSS px) set the graph, Ω and L side by
//! side; narrow ones put the graph above the two matrices. A strip at the
//! bottom holds the legend and the status line.
//!
//! A matrix is drawn in scalars: a variable of dimension d owns a d-wide
//! block row and column, so areas are honest about nnz. Block boundaries are
//! snapped to the device-pixel grid, so blocks are crisp at any dpr.

use crate::canvas::{Area, Bounds, Dpr, ViewTransform, MAX_SIDE_PX};

use super::SparsityView;

const PAD: f32 = 12.0;
const WIDE: f32 = 640.0;
/// Room above a panel for its title.
pub(crate) const TITLE: f32 = 20.0;
/// Room left of and above a matrix for variable names.
pub(crate) const AXIS: f32 = 22.0;
/// The bottom strip: legend row and status line.
const STRIP: f32 = 44.0;
/// One row of the legend.
pub(crate) const LEGEND_ROW: f32 = 18.0;
/// Margin inside the graph panel, for glyphs and labels.
const GRAPH_MARGIN: f32 = 18.0;

/// One matrix on screen: its square, and the block boundaries.
#[derive(Clone, Debug, PartialEq)]
pub struct MatrixArea {
    /// The matrix itself, without axis labels.
    pub area: Area,
    /// The variable at each block position (natural order for Ω,
    /// elimination order for L).
    pub order: Vec<usize>,
    /// `edges[p]..edges[p+1]` is block position `p`, in CSS px from
    /// `frame.x` (columns) or `frame.y` (rows); `n + 1` entries.
    pub edges: Vec<f32>,
    /// Inverse of `order`: the block position of each variable id.
    positions: Vec<usize>,
    /// One device pixel in CSS px: the least a nonzero block is drawn as,
    /// so a graph of thousands of variables still shows its pattern.
    pub pixel: f32,
}

impl MatrixArea {
    fn new(area: Area, order: Vec<usize>, dims: &[usize], dpr: Dpr) -> Self {
        let total: usize = order.iter().map(|&v| dims[v]).sum();
        let scale = if total > 0 {
            area.w / total as f32
        } else {
            0.0
        };
        let d = dpr.get();
        let snap = |css: f32| (css * d).round() / d;
        // Snap the origin and every boundary, so each block is crisp.
        let (x0, y0) = (snap(area.x), snap(area.y));
        let mut edges = Vec::with_capacity(order.len() + 1);
        let mut at = 0usize;
        edges.push(0.0);
        for &v in &order {
            at += dims[v];
            edges.push(snap(area.x + at as f32 * scale) - x0);
        }
        let side = edges.last().copied().unwrap_or(0.0);
        let area = Area::new(x0, y0, side, side);
        let mut positions = vec![usize::MAX; order.len()];
        for (p, &v) in order.iter().enumerate() {
            if let Some(slot) = positions.get_mut(v) {
                *slot = p;
            }
        }
        MatrixArea {
            area,
            order,
            edges,
            positions,
            pixel: 1.0 / d,
        }
    }

    /// Where variable `v` sits in this matrix's order.
    pub fn position_of(&self, v: usize) -> Option<usize> {
        self.positions
            .get(v)
            .copied()
            .filter(|&p| p < self.order.len())
    }

    /// The block position under CSS offset `t` along an axis (from the
    /// frame's origin), if inside.
    pub fn position_at(&self, t: f32) -> Option<usize> {
        if !(t.is_finite() && t >= 0.0) {
            return None;
        }
        let last = *self.edges.last()?;
        if t >= last {
            return None;
        }
        // First edge strictly greater than t, minus one.
        let p = self.edges.partition_point(|&e| e <= t);
        p.checked_sub(1)
    }

    /// The rectangle of the block at positions `(row, col)`.
    pub fn block(&self, row: usize, col: usize) -> Option<Area> {
        let (y0, y1) = (*self.edges.get(row)?, *self.edges.get(row + 1)?);
        let (x0, x1) = (*self.edges.get(col)?, *self.edges.get(col + 1)?);
        Some(Area::new(
            self.area.x + x0,
            self.area.y + y0,
            x1 - x0,
            y1 - y0,
        ))
    }

    /// Side of the smallest block, CSS px.
    pub fn smallest_block(&self) -> f32 {
        self.edges
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f32::INFINITY, f32::min)
    }
}

/// The figure's regions in CSS pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct SparsityLayout {
    pub width: f32,
    pub height: f32,
    /// The graph drawing, below its title.
    pub graph: Area,
    pub omega: MatrixArea,
    pub l: MatrixArea,
    pub legend: Area,
    pub status: Area,
    /// World → CSS for the graph.
    pub view: ViewTransform,
    /// Whether variable names fit along the matrices' axes.
    pub axis_labels: bool,
}

/// Lays the figure out on a `width_px × height_px` device-pixel surface
/// (clamped as [`Canvas::new`](crate::canvas::Canvas::new) clamps) at `dpr`
/// (clamped as [`Dpr::clamped`]).
pub fn layout(state: &SparsityView, width_px: u32, height_px: u32, dpr: f32) -> SparsityLayout {
    let dpr = Dpr::clamped(dpr);
    let w = width_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let h = height_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let model = state.model();
    let n = model.num_variables();
    let dims: Vec<usize> = model.variables.iter().map(|v| v.dim()).collect();

    let wide = w >= WIDE;
    // The narrow strip wraps the legend onto a second row.
    let strip = if wide { STRIP } else { STRIP + LEGEND_ROW };
    let strip_top = (h - strip).max(0.0);
    let (graph, omega_area, l_area) = if wide {
        let gw = (0.34 * w).clamp(200.0, 420.0);
        let graph = Area::new(PAD, PAD + TITLE, gw, strip_top - PAD - TITLE - 4.0);
        let left = graph.right() + PAD;
        let (room_w, room_h) = (w - left - PAD, strip_top - PAD - 4.0);
        let side = ((room_w - PAD) / 2.0 - AXIS)
            .min(room_h - TITLE - AXIS)
            .max(8.0);
        let pair_w = 2.0 * (side + AXIS) + PAD;
        let x0 = left + ((room_w - pair_w) * 0.5).max(0.0);
        let y0 = PAD + TITLE + AXIS;
        (
            graph,
            Area::new(x0 + AXIS, y0, side, side),
            Area::new(x0 + 2.0 * AXIS + side + PAD, y0, side, side),
        )
    } else {
        // Matrices as wide as the figure allows, the graph above takes the
        // rest (but never less than a third of it).
        let side = ((w - 3.0 * PAD) / 2.0 - AXIS)
            .min(0.6 * strip_top - TITLE - AXIS - PAD)
            .max(8.0);
        let y0 = strip_top - 4.0 - side;
        let graph = Area::new(
            PAD,
            PAD + TITLE,
            w - 2.0 * PAD,
            (y0 - AXIS - TITLE - PAD - PAD - TITLE).max(20.0),
        );
        let pair_w = 2.0 * (side + AXIS) + PAD;
        let x0 = PAD + ((w - 2.0 * PAD - pair_w) * 0.5).max(0.0);
        (
            graph,
            Area::new(x0 + AXIS, y0, side, side),
            Area::new(x0 + 2.0 * AXIS + side + PAD, y0, side, side),
        )
    };
    let omega = MatrixArea::new(omega_area, (0..n).collect(), &dims, dpr);
    let l = MatrixArea::new(l_area, state.order().to_vec(), &dims, dpr);
    let axis_labels = n > 0 && omega.smallest_block() >= 14.0;

    let legend_h = strip - 24.0;
    let legend = Area::new(PAD, strip_top, w - 2.0 * PAD, legend_h);
    let status = Area::new(PAD, strip_top + legend_h, w - 2.0 * PAD, 20.0);
    let view = ViewTransform::fit(world_bounds(state), graph, GRAPH_MARGIN).with_dpr(dpr);
    SparsityLayout {
        width: w,
        height: h,
        graph,
        omega,
        l,
        legend,
        status,
        view,
        axis_labels,
    }
}

fn world_bounds(state: &SparsityView) -> Bounds {
    let points = state.model().variables.iter().map(|v| v.position);
    Bounds::from_points(points)
        .or_else(|| Bounds::new([-1.0, -1.0], [1.0, 1.0]))
        .unwrap_or_else(|| unreachable!("finite, ordered corners"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparsity::Preset;

    #[test]
    fn panels_do_not_overlap_and_blocks_tile_the_matrix() {
        let s = SparsityView::new(Preset::Loop).unwrap();
        for (w, h) in [(960, 420), (420, 640)] {
            let lay = layout(&s, w, h, 1.0);
            assert!(lay.omega.area.right() < lay.l.area.x);
            assert!(lay.l.area.right() <= lay.width);
            assert!(lay.l.area.bottom() <= lay.legend.y);
            assert_eq!(lay.omega.edges.len(), 31);
            assert!((lay.omega.edges[30] - lay.omega.area.w).abs() <= 1.0);
            assert!(lay.omega.edges.windows(2).all(|e| e[1] > e[0]));
        }
    }

    #[test]
    fn positions_are_found_by_offset() {
        let s = SparsityView::new(Preset::Hub).unwrap();
        let lay = layout(&s, 960, 420, 2.0);
        let m = &lay.omega;
        assert_eq!(m.position_at(0.0), Some(0));
        assert_eq!(m.position_at(m.edges[3] + 0.1), Some(3));
        assert_eq!(m.position_at(m.area.w + 5.0), None);
        assert_eq!(m.position_at(f32::NAN), None);
        assert_eq!(m.position_at(-1.0), None);
    }
}
