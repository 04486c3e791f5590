//! TORO 2-D: `VERTEX2 id x y theta` and
//! `EDGE2 from to dx dy dtheta I11 I12 I22 I33 I13 I23`.
//!
//! The measurement is the same as g2o's `EDGE_SE2`; only the order of the
//! stored information entries differs — TORO lists the x–y block, then the
//! heading, then the couplings to the heading ([`super::layout`] holds both
//! orders). TORO has no points, point edges or priors; `FIX`, which both
//! readers accept, is written as in g2o.

use super::error::ToroWriteError;
use super::layout as lay;
use super::model::{Edge, PoseGraphFile};
use super::write::{estimate, fix_lines, id, info, numbers};

/// Writes `file` as TORO 2-D: poses, `FIX` lines, then the edges in their
/// order, numbers in shortest round-trip form (see [`super::write_g2o`]).
///
/// Fails, writing nothing, if the file holds anything TORO cannot express:
/// points, point edges or priors (checked in that order).
pub fn write_toro(file: &PoseGraphFile) -> Result<String, ToroWriteError> {
    let count = |pred: fn(&Edge) -> bool| file.edges.iter().filter(|e| pred(e)).count();
    if !file.points.is_empty() {
        return Err(ToroWriteError::Points {
            count: file.points.len(),
        });
    }
    let point_edges = count(|e| matches!(e, Edge::Se2Xy { .. }));
    if point_edges > 0 {
        return Err(ToroWriteError::PointEdges { count: point_edges });
    }
    let priors = count(|e| matches!(e, Edge::PriorSe2 { .. }));
    if priors > 0 {
        return Err(ToroWriteError::Priors { count: priors });
    }

    let mut out = String::with_capacity(estimate(file));
    for p in &file.poses {
        out.push_str(lay::VERTEX2);
        id(&mut out, p.id);
        numbers(&mut out, &[p.x, p.y, p.theta]);
        out.push('\n');
    }
    fix_lines(&mut out, &file.fixed);
    for e in &file.edges {
        if let Edge::Se2 {
            from,
            to,
            dx,
            dy,
            dtheta,
            information,
        } = e
        {
            out.push_str(lay::EDGE2);
            id(&mut out, *from);
            id(&mut out, *to);
            numbers(&mut out, &[*dx, *dy, *dtheta]);
            info(&mut out, information, &lay::TORO_INFO3);
            out.push('\n');
        }
    }
    Ok(out)
}
