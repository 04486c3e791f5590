//! The data a pose-graph file holds, independent of which format it came in.

use std::fmt;

use super::information::{Information2, Information3};

/// Which dialect a file was written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Format {
    /// g2o: `VERTEX_SE2`, `VERTEX_XY`, `EDGE_SE2`, `EDGE_SE2_XY`,
    /// `EDGE_PRIOR_SE2`, `FIX`.
    #[default]
    G2o,
    /// TORO 2-D: `VERTEX2`, `EDGE2` (and `FIX`, which both dialects share).
    Toro,
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Format::G2o => "g2o",
            Format::Toro => "TORO",
        })
    }
}

/// Whether a vertex id names a pose or a point. Both share one id space, as
/// in g2o.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VertexKind {
    /// An SE(2) pose: `VERTEX_SE2` / `VERTEX2`.
    Pose,
    /// A 2-D landmark: `VERTEX_XY`.
    Point,
}

impl fmt::Display for VertexKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VertexKind::Pose => "a pose",
            VertexKind::Point => "a point",
        })
    }
}

/// An SE(2) pose vertex with its initial estimate: `VERTEX_SE2 id x y theta`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseVertex {
    /// The vertex id, unique across poses and points.
    pub id: u64,
    /// Position, x.
    pub x: f64,
    /// Position, y.
    pub y: f64,
    /// Heading in radians, as written (not wrapped).
    pub theta: f64,
}

/// A 2-D point vertex with its initial estimate: `VERTEX_XY id x y`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointVertex {
    /// The vertex id, unique across poses and points.
    pub id: u64,
    /// Position, x.
    pub x: f64,
    /// Position, y.
    pub y: f64,
}

/// A measurement between vertices, with its information matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Edge {
    /// Odometry or a loop closure, `EDGE_SE2 from to dx dy dtheta I…`: pose
    /// `to` seen from pose `from`, i.e. `z ≈ x_from⁻¹ · x_to`.
    Se2 {
        /// The pose the measurement is taken from.
        from: u64,
        /// The pose that is measured.
        to: u64,
        /// Translation in `from`'s frame, x.
        dx: f64,
        /// Translation in `from`'s frame, y.
        dy: f64,
        /// Relative heading in radians.
        dtheta: f64,
        /// Information of `(dx, dy, dtheta)`.
        information: Information3,
    },
    /// A landmark observation, `EDGE_SE2_XY pose point x y I…`: the point in
    /// the pose's body frame.
    Se2Xy {
        /// The observing pose.
        pose: u64,
        /// The observed point.
        point: u64,
        /// The point in the pose's frame, x.
        x: f64,
        /// The point in the pose's frame, y.
        y: f64,
        /// Information of `(x, y)`.
        information: Information2,
    },
    /// An absolute prior on one pose, `EDGE_PRIOR_SE2 pose x y theta I…`.
    PriorSe2 {
        /// The pose the prior is on.
        pose: u64,
        /// Prior position, x.
        x: f64,
        /// Prior position, y.
        y: f64,
        /// Prior heading in radians.
        theta: f64,
        /// Information of `(x, y, theta)`.
        information: Information3,
    },
}

impl Edge {
    /// The vertices the edge connects, with the kind each must be.
    pub fn vertices(&self) -> impl Iterator<Item = (u64, VertexKind)> {
        let (first, second) = match *self {
            Edge::Se2 { from, to, .. } => ((from, VertexKind::Pose), Some((to, VertexKind::Pose))),
            Edge::Se2Xy { pose, point, .. } => {
                ((pose, VertexKind::Pose), Some((point, VertexKind::Point)))
            }
            Edge::PriorSe2 { pose, .. } => ((pose, VertexKind::Pose), None),
        };
        std::iter::once(first).chain(second)
    }
}

/// Everything a g2o or TORO 2-D file holds, in file order.
///
/// Poses, points, edges and fixed ids each keep the order they appeared in,
/// so writing and reading back gives the same value (see the module docs).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseGraphFile {
    /// `VERTEX_SE2` / `VERTEX2` lines.
    pub poses: Vec<PoseVertex>,
    /// `VERTEX_XY` (or `VERTEX_POINT_XY`) lines.
    pub points: Vec<PointVertex>,
    /// `EDGE_SE2` / `EDGE2`, `EDGE_SE2_XY` (or `EDGE_SE2_POINT_XY`) and
    /// `EDGE_PRIOR_SE2` lines, interleaved as in the file.
    pub edges: Vec<Edge>,
    /// The 1-based line each edge came from, parallel to `edges`, so that a
    /// later stage (the converter) can name the line of an edge it refuses.
    /// Empty for a file built by hand; the writers ignore it, and the round
    /// trip comparisons of the module docs leave it out.
    pub edge_lines: Vec<usize>,
    /// Ids from `FIX` lines, first mention first, without repeats.
    pub fixed: Vec<u64>,
    /// Tags the reader did not know, each with how many lines carried it, in
    /// order of first appearance. Not an error: the lines are skipped.
    pub unknown_tags: Vec<(String, usize)>,
    /// The dialect the file was detected as.
    pub format: Format,
}

impl PoseGraphFile {
    /// An empty file of the given dialect, to fill by hand.
    pub fn new(format: Format) -> Self {
        Self {
            format,
            ..Self::default()
        }
    }

    /// Whether the file pins the gauge freedom itself: a `FIX` line or an
    /// `EDGE_PRIOR_SE2`. When it does not, the converter anchors the first
    /// pose with a σ = 1e-3 prior and says so.
    pub fn has_gauge(&self) -> bool {
        !self.fixed.is_empty()
            || self
                .edges
                .iter()
                .any(|e| matches!(e, Edge::PriorSe2 { .. }))
    }

    /// The first pose in file order — the one the converter anchors when the
    /// file has no gauge of its own.
    pub fn first_pose(&self) -> Option<&PoseVertex> {
        self.poses.first()
    }

    /// Poses plus points.
    pub fn vertex_count(&self) -> usize {
        self.poses.len() + self.points.len()
    }

    /// The line edge `k` came from, if the file was read from text.
    pub fn edge_line(&self, k: usize) -> Option<usize> {
        self.edge_lines.get(k).copied()
    }

    /// How many lines had tags the reader did not know.
    pub fn unknown_line_count(&self) -> usize {
        self.unknown_tags.iter().map(|(_, n)| n).sum()
    }
}
