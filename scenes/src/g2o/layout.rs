//! Line layouts of both dialects — tags, field names, and where each stored
//! number sits in the information matrix. The reader and both writers take
//! them from here, so every convention is written once.

/// `VERTEX_SE2 id x y theta`
pub(crate) const VERTEX_SE2: &str = "VERTEX_SE2";
/// `VERTEX2 id x y theta` (TORO)
pub(crate) const VERTEX2: &str = "VERTEX2";
/// `VERTEX_XY id x y`
pub(crate) const VERTEX_XY: &str = "VERTEX_XY";
/// Older spelling of [`VERTEX_XY`]; read, never written.
pub(crate) const VERTEX_POINT_XY: &str = "VERTEX_POINT_XY";
/// `EDGE_SE2 from to dx dy dtheta` + upper triangle, row-major.
pub(crate) const EDGE_SE2: &str = "EDGE_SE2";
/// `EDGE2 from to dx dy dtheta` + [`TORO_INFO3`] (TORO).
pub(crate) const EDGE2: &str = "EDGE2";
/// `EDGE_SE2_XY pose point x y I11 I12 I22`
pub(crate) const EDGE_SE2_XY: &str = "EDGE_SE2_XY";
/// Older spelling of [`EDGE_SE2_XY`]; read, never written.
pub(crate) const EDGE_SE2_POINT_XY: &str = "EDGE_SE2_POINT_XY";
/// `EDGE_PRIOR_SE2 pose x y theta` + upper triangle, row-major.
pub(crate) const EDGE_PRIOR_SE2: &str = "EDGE_PRIOR_SE2";
/// `FIX id [id …]`, shared by both dialects.
pub(crate) const FIX: &str = "FIX";

/// Field names of a pose vertex line, after the tag.
pub(crate) const POSE_FIELDS: [&str; 4] = ["id", "x", "y", "theta"];
/// Field names of a point vertex line, after the tag.
pub(crate) const POINT_FIELDS: [&str; 3] = ["id", "x", "y"];
/// Field names of an SE(2) edge's ids and measurement.
pub(crate) const SE2_HEAD: [&str; 5] = ["from", "to", "dx", "dy", "dtheta"];
/// Field names of a point edge's ids and measurement.
pub(crate) const SE2_XY_HEAD: [&str; 4] = ["pose", "point", "x", "y"];
/// Field names of a prior's id and measurement.
pub(crate) const PRIOR_HEAD: [&str; 4] = ["pose", "x", "y", "theta"];

/// One stored information entry: its field name and its `(row, column)` in
/// the upper triangle.
pub(crate) type Slot = (&'static str, usize, usize);

/// g2o's 3×3 upper triangle, row-major: `I11 I12 I13 I22 I23 I33`.
pub(crate) const G2O_INFO3: [Slot; 6] = [
    ("I11", 0, 0),
    ("I12", 0, 1),
    ("I13", 0, 2),
    ("I22", 1, 1),
    ("I23", 1, 2),
    ("I33", 2, 2),
];

/// g2o's 2×2 upper triangle, row-major: `I11 I12 I22`.
pub(crate) const G2O_INFO2: [Slot; 3] = [("I11", 0, 0), ("I12", 0, 1), ("I22", 1, 1)];

/// TORO's order: the x–y block first, then the heading, then the couplings:
/// `I11 I12 I22 I33 I13 I23`.
pub(crate) const TORO_INFO3: [Slot; 6] = [
    ("I11", 0, 0),
    ("I12", 0, 1),
    ("I22", 1, 1),
    ("I33", 2, 2),
    ("I13", 0, 2),
    ("I23", 1, 2),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Each layout names every upper-triangle entry exactly once, and the
    /// name matches the position.
    #[test]
    fn layouts_cover_the_upper_triangle_once() {
        fn check<const K: usize>(slots: &[Slot; K], n: usize) {
            let mut seen = vec![false; n * n];
            for &(name, r, c) in slots {
                assert!(r <= c && c < n, "{name} is not in the upper triangle");
                assert_eq!(name, format!("I{}{}", r + 1, c + 1));
                assert!(!std::mem::replace(&mut seen[r * n + c], true));
            }
            assert_eq!(K, n * (n + 1) / 2);
        }
        check(&G2O_INFO3, 3);
        check(&G2O_INFO2, 2);
        check(&TORO_INFO3, 3);
    }
}
