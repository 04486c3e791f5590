//! Why a JSON graph was refused: where (line and column, or the field path)
//! and what.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum JsonGraphError {
    /// Not JSON, or not this schema's shape: serde_json's message, which
    /// names the field, and where it noticed.
    Syntax {
        line: usize,
        column: usize,
        message: String,
    },
    /// Well-formed, but a value is refused: `path` is where, as
    /// `factors[3].information`.
    Field { path: String, problem: Problem },
    /// The file could not be read.
    Io(String),
    /// Over [`MAX_FILE_BYTES`](crate::g2o::MAX_FILE_BYTES), like a g2o file.
    TooLarge { limit: u64 },
}

/// What was wrong with a field.
#[derive(Debug, Clone, PartialEq)]
pub enum Problem {
    /// `version` is not one this reader speaks.
    Version { found: u32 },
    /// An information matrix with `m[r][c] ≠ m[c][r]`.
    NotSymmetric { row: usize, col: usize },
    /// An information matrix with no Cholesky factor (a zero or negative
    /// direction).
    NotPositiveDefinite,
    /// Two vertices (poses and landmarks share ids) with one id.
    DuplicateId { id: u64 },
    /// An id no pose (or landmark) defines.
    Undefined { id: u64, kind: &'static str },
    /// A factor from a pose to itself constrains nothing.
    SelfLoop { id: u64 },
    /// A factor that is not one of the three shapes: serde's message
    /// (`missing field `to``, `invalid length 2, expected an array of
    /// length 3`, `unknown variant `range``).
    Shape(String),
    /// Anything the g2o converter refused.
    Convert(String),
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::Version { found } => write!(
                f,
                "version {found} is not one this reader speaks (expected {})",
                super::VERSION
            ),
            Problem::NotSymmetric { row, col } => {
                write!(f, "not symmetric ([{row}][{col}] ≠ [{col}][{row}])")
            }
            Problem::NotPositiveDefinite => f.write_str("not positive definite"),
            Problem::DuplicateId { id } => write!(f, "id {id} is defined twice"),
            Problem::Undefined { id, kind } => write!(f, "{id} is not the id of any {kind}"),
            Problem::SelfLoop { id } => write!(
                f,
                "joins pose {id} to itself; such a factor constrains nothing and is refused"
            ),
            Problem::Shape(message) | Problem::Convert(message) => f.write_str(message),
        }
    }
}

impl fmt::Display for JsonGraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JsonGraphError::Syntax {
                line,
                column,
                message,
            } => write!(f, "line {line} column {column}: {message}"),
            JsonGraphError::Field { path, problem } => write!(f, "{path}: {problem}"),
            JsonGraphError::Io(e) => f.write_str(e),
            JsonGraphError::TooLarge { limit } => {
                write!(f, "the file is larger than {limit} bytes")
            }
        }
    }
}

impl std::error::Error for JsonGraphError {}
