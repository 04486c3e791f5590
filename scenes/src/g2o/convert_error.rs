//! Why a [`PoseGraphFile`](super::PoseGraphFile) could not become a factor
//! graph, or an estimate could not be written back into one.

use std::fmt;

use springs_solver::factors::FactorError;
use springs_solver::noise::NoiseError;

use super::model::VertexKind;

/// A file the converter refused, and the line (and edge) where that became
/// clear.
///
/// `line` is 1-based, taken from
/// [`PoseGraphFile::edge_lines`](super::PoseGraphFile::edge_lines); it is 0 when the file was built by hand
/// (no line is known) or the fault is not an edge's, and then
/// [`Display`](fmt::Display) names the edge by its index instead.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvertError {
    /// 1-based line of the offending edge, or 0 when unknown.
    pub line: usize,
    /// Index into [`PoseGraphFile::edges`](super::PoseGraphFile::edges) of
    /// the offending edge, if an edge is at fault.
    pub edge: Option<usize>,
    /// What was wrong.
    pub kind: ConvertErrorKind,
}

/// What was wrong. `tag` is the edge's tag as the file spells it
/// (`EDGE_SE2`, `EDGE2`, `EDGE_SE2_XY`, `EDGE_PRIOR_SE2`).
#[derive(Debug, Clone, PartialEq)]
pub enum ConvertErrorKind {
    /// The information matrix is refused by the noise model: not positive
    /// definite (a zero or negative direction), or not symmetric / finite in
    /// a file built by hand.
    Information {
        tag: &'static str,
        error: NoiseError,
    },
    /// A measurement component is NaN or infinite (the reader never
    /// produces one; a file built by hand can).
    NonFinite {
        tag: &'static str,
        field: &'static str,
        value: f64,
    },
    /// An edge from a pose to itself: `xᵢ⁻¹xᵢ = I` whatever `xᵢ` is, so the
    /// edge constrains nothing and is almost certainly a data error.
    SelfLoop { tag: &'static str, id: u64 },
    /// An edge or `FIX` names an id no vertex defines (a hand-built file).
    MissingVertex { tag: &'static str, id: u64 },
    /// An edge names a vertex of the wrong kind (a hand-built file).
    WrongVertexKind {
        tag: &'static str,
        id: u64,
        expected: VertexKind,
        found: VertexKind,
    },
    /// Two vertices share an id (a hand-built file).
    DuplicateVertex { id: u64 },
    /// A vertex's initial estimate is NaN or infinite (a hand-built file).
    NonFiniteVertex { id: u64 },
    /// The edge's cost `½‖r̃‖²` at the file's initial estimate is not a
    /// finite number: its measurement or information is so large (1e300)
    /// that the square overflows, and no solver step could be judged.
    CostOverflow { tag: &'static str, cost: f64 },
    /// Any other refusal of the solver's factor constructor.
    Factor {
        tag: &'static str,
        error: FactorError,
    },
}

impl ConvertError {
    pub(crate) fn edge(line: usize, edge: usize, kind: ConvertErrorKind) -> Self {
        ConvertError {
            line,
            edge: Some(edge),
            kind,
        }
    }

    pub(crate) fn file(kind: ConvertErrorKind) -> Self {
        ConvertError {
            line: 0,
            edge: None,
            kind,
        }
    }
}

impl fmt::Display for ConvertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.edge) {
            (0, Some(k)) => write!(f, "edge {k}: ")?,
            (0, None) => {}
            (line, _) => write!(f, "line {line}: ")?,
        }
        self.kind.fmt(f)
    }
}

impl std::error::Error for ConvertError {}

impl fmt::Display for ConvertErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ConvertErrorKind::*;
        match self {
            Information { tag, error } => write!(f, "{tag} information matrix refused: {error}"),
            NonFinite { tag, field, value } => {
                write!(f, "{tag} field '{field}' is {value}, not a finite number")
            }
            SelfLoop { tag, id } => write!(
                f,
                "{tag} joins vertex {id} to itself; such an edge constrains nothing \
                 and is refused"
            ),
            MissingVertex { tag, id } => write!(f, "{tag} names vertex {id}, which is not defined"),
            WrongVertexKind {
                tag,
                id,
                expected,
                found,
            } => write!(
                f,
                "{tag} needs vertex {id} to be {expected}, but it is {found}"
            ),
            DuplicateVertex { id } => write!(f, "vertex {id} is defined twice"),
            NonFiniteVertex { id } => {
                write!(f, "vertex {id} has an initial estimate that is not finite")
            }
            CostOverflow { tag, cost } => write!(
                f,
                "{tag}'s cost at the initial estimate is {cost}: its measurement or information \
                 is too large for double precision (the square overflows)"
            ),
            Factor { tag, error } => write!(f, "{tag} refused: {error}"),
        }
    }
}

impl std::error::Error for ConvertErrorKind {}

/// Why an estimate could not be written back into a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WriteBackError {
    /// The estimate does not have one value per vertex of the conversion.
    Shape {
        poses: usize,
        points: usize,
        expected_poses: usize,
        expected_points: usize,
    },
    /// The file is not the one the conversion was made from.
    OtherFile,
    /// A value of the estimate is NaN or infinite (it would not read back).
    NonFinite { id: u64 },
}

impl fmt::Display for WriteBackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            WriteBackError::Shape {
                poses,
                points,
                expected_poses,
                expected_points,
            } => write!(
                f,
                "the estimate has {poses} poses and {points} points, but the file has \
                 {expected_poses} and {expected_points}"
            ),
            WriteBackError::OtherFile => {
                f.write_str("the file's vertex ids are not the ones the conversion was made from")
            }
            WriteBackError::NonFinite { id } => {
                write!(f, "the estimate of vertex {id} is not a finite number")
            }
        }
    }
}

impl std::error::Error for WriteBackError {}
