//! [`PoseGraphFile`] → JSON text: one pose, landmark or factor per line, so
//! a diff of two graphs reads like a diff of two g2o files.

use super::schema::{FactorDoc, LandmarkDoc, PoseDoc, VERSION};
use crate::g2o::{Edge, PoseGraphFile};

/// The file as a JSON graph. Numbers are serde_json's shortest round-trip
/// form, so [`read`](super::read) gives back every number bit for bit.
/// A non-finite number (which no reader produces) would be written `null`,
/// and refused on the way back in.
pub fn write_json(file: &PoseGraphFile) -> String {
    let poses = file.poses.iter().map(|p| PoseDoc {
        id: p.id,
        x: p.x,
        y: p.y,
        theta: p.theta,
    });
    let landmarks = file.points.iter().map(|p| LandmarkDoc {
        id: p.id,
        x: p.x,
        y: p.y,
    });
    let factors = file.edges.iter().map(|e| match *e {
        Edge::Se2 {
            from,
            to,
            dx,
            dy,
            dtheta,
            information,
        } => FactorDoc::Between {
            from,
            to,
            measurement: [dx, dy, dtheta],
            information: *information.matrix(),
        },
        Edge::Se2Xy {
            pose,
            point,
            x,
            y,
            information,
        } => FactorDoc::Point {
            pose,
            landmark: point,
            measurement: [x, y],
            information: *information.matrix(),
        },
        Edge::PriorSe2 {
            pose,
            x,
            y,
            theta,
            information,
        } => FactorDoc::Prior {
            pose,
            measurement: [x, y, theta],
            information: *information.matrix(),
        },
    });
    let mut out = format!("{{\n  \"version\": {VERSION},\n");
    list(&mut out, "poses", poses);
    list(&mut out, "landmarks", landmarks);
    list(&mut out, "factors", factors);
    let fixed = serde_json::to_string(&file.fixed).unwrap_or_else(|_| "[]".into());
    out.push_str(&format!("  \"fixed\": {fixed}\n}}\n"));
    out
}

/// `  "name": [ one item per line ],`
fn list<T: serde::Serialize>(out: &mut String, name: &str, items: impl Iterator<Item = T>) {
    let lines: Vec<String> = items
        // Plain structs of numbers: serde_json cannot fail on them.
        .filter_map(|item| serde_json::to_string(&item).ok())
        .map(|line| format!("    {line}"))
        .collect();
    if lines.is_empty() {
        out.push_str(&format!("  \"{name}\": [],\n"));
    } else {
        out.push_str(&format!("  \"{name}\": [\n{}\n  ],\n", lines.join(",\n")));
    }
}
