//! Writing g2o, and the number formatting both writers share.
//!
//! Numbers are printed with Rust's shortest round-trip form (`{:?}` for
//! `f64`), which parses back to the identical bits: `0.1`, `1e-300`, `-0.0`
//! and `5e-324` all survive a write and a read.

use std::fmt::Write as _;

use super::information::Information;
use super::layout::{self as lay, Slot};
use super::model::{Edge, PoseGraphFile};

/// Writes `file` as g2o: poses, points, `FIX` lines (one id each), then the
/// edges in their order. The file's `format` and `unknown_tags` are not
/// written. Non-finite coordinates (which the reader never produces) would be
/// written as `NaN`/`inf` and refused on reading back.
pub fn write_g2o(file: &PoseGraphFile) -> String {
    let mut out = String::with_capacity(estimate(file));
    for p in &file.poses {
        out.push_str(lay::VERTEX_SE2);
        id(&mut out, p.id);
        numbers(&mut out, &[p.x, p.y, p.theta]);
        out.push('\n');
    }
    for p in &file.points {
        out.push_str(lay::VERTEX_XY);
        id(&mut out, p.id);
        numbers(&mut out, &[p.x, p.y]);
        out.push('\n');
    }
    fix_lines(&mut out, &file.fixed);
    for e in &file.edges {
        match e {
            Edge::Se2 {
                from,
                to,
                dx,
                dy,
                dtheta,
                information,
            } => {
                out.push_str(lay::EDGE_SE2);
                id(&mut out, *from);
                id(&mut out, *to);
                numbers(&mut out, &[*dx, *dy, *dtheta]);
                info(&mut out, information, &lay::G2O_INFO3);
            }
            Edge::Se2Xy {
                pose,
                point,
                x,
                y,
                information,
            } => {
                out.push_str(lay::EDGE_SE2_XY);
                id(&mut out, *pose);
                id(&mut out, *point);
                numbers(&mut out, &[*x, *y]);
                info(&mut out, information, &lay::G2O_INFO2);
            }
            Edge::PriorSe2 {
                pose,
                x,
                y,
                theta,
                information,
            } => {
                out.push_str(lay::EDGE_PRIOR_SE2);
                id(&mut out, *pose);
                numbers(&mut out, &[*x, *y, *theta]);
                info(&mut out, information, &lay::G2O_INFO3);
            }
        }
        out.push('\n');
    }
    out
}

/// A generous guess at the output size, to allocate once.
pub(crate) fn estimate(file: &PoseGraphFile) -> usize {
    64 * (file.poses.len() + file.points.len() + file.fixed.len()) + 200 * file.edges.len()
}

/// ` id`
pub(crate) fn id(out: &mut String, id: u64) {
    // Writing into a String cannot fail.
    let _ = write!(out, " {id}");
}

/// ` v1 v2 …` (the line is not ended).
pub(crate) fn numbers(out: &mut String, values: &[f64]) {
    for v in values {
        number(out, *v);
    }
}

/// ` v`, shortest round-trip form.
pub(crate) fn number(out: &mut String, v: f64) {
    let _ = write!(out, " {v:?}");
}

/// The stored entries of `m`, in the order `slots` gives (the line is not
/// ended).
pub(crate) fn info<const N: usize, const K: usize>(
    out: &mut String,
    m: &Information<N>,
    slots: &[Slot; K],
) {
    for &(_, r, c) in slots {
        number(out, m.matrix()[r][c]);
    }
}

/// One `FIX id` line per fixed id.
pub(crate) fn fix_lines(out: &mut String, fixed: &[u64]) {
    for &f in fixed {
        out.push_str(lay::FIX);
        id(out, f);
        out.push('\n');
    }
}
