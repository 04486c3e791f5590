//! What can go wrong reading or writing a pose-graph file, with enough data to
//! say where and why in plain words.

use std::fmt;

use super::model::{Format, VertexKind};
use super::printable::printable;

/// A file that could not be read, and the line where that became clear.
///
/// `line` is 1-based. It is 0 for a fault of the file as a whole — no
/// vertices at all, or a file that could not be opened — and then
/// [`Display`](fmt::Display) leaves out the `line N:` prefix.
#[derive(Debug, Clone, PartialEq)]
pub struct G2oError {
    /// 1-based line number, or 0 for the file as a whole.
    pub line: usize,
    /// What was wrong.
    pub kind: G2oErrorKind,
}

/// What was wrong with a line (or the file).
///
/// `tag` and `field` are the names as they appear in the file format, e.g.
/// `EDGE_SE2` and `I22`. Quoted `text` is clipped to
/// [`MAX_QUOTED_BYTES`] so an error about a garbage token stays readable.
#[derive(Debug, Clone, PartialEq)]
pub enum G2oErrorKind {
    /// A field that should hold a number does not parse as one.
    BadNumber {
        tag: &'static str,
        field: &'static str,
        text: String,
    },
    /// A field that should hold a vertex id is not a whole number in `u64`.
    BadId {
        tag: &'static str,
        field: &'static str,
        text: String,
    },
    /// A number that parses but is infinite or NaN (also `1e999`, which
    /// overflows to infinity).
    NonFinite {
        tag: &'static str,
        field: &'static str,
        text: String,
    },
    /// The line ends before all fields of its tag.
    MissingFields {
        tag: &'static str,
        expected: usize,
        found: usize,
    },
    /// The line has more fields than its tag takes. Refused rather than
    /// ignored: extra numbers usually mean a different layout (a 3-D edge,
    /// a full matrix) that would otherwise be misread silently.
    TrailingFields {
        tag: &'static str,
        expected: usize,
        found: usize,
    },
    /// A second vertex line with an id already taken (poses and points share
    /// one id space).
    DuplicateVertex { id: u64, first_line: usize },
    /// An edge or `FIX` names an id that no vertex line defines, anywhere in
    /// the file.
    MissingVertex { tag: &'static str, id: u64 },
    /// An edge names a point where it needs a pose, or the other way round.
    WrongVertexKind {
        tag: &'static str,
        id: u64,
        expected: VertexKind,
        found: VertexKind,
        defined_on: usize,
    },
    /// A g2o tag in a TORO file or the other way round. Refused because the
    /// two order the information entries differently, so a mixed file is
    /// most likely a botched conversion.
    MixedFormats {
        /// The offending tag, of the other dialect.
        tag: &'static str,
        /// The dialect the file was already in.
        format: Format,
        /// The tag that settled the dialect, and its line.
        first_tag: &'static str,
        first_line: usize,
    },
    /// The file defines no vertices (it may be empty, all comments, or only
    /// unknown tags).
    Empty,
    /// A line longer than `limit` bytes (without the newline). The readers
    /// stop as soon as it passes the limit, so its full length is not known
    /// (a stream may never send the newline).
    LineTooLong { limit: usize },
    /// More than `limit` bytes in all: `size` is the file's size when the
    /// file said it up front, `None` when reading stopped at the limit (a
    /// pipe, a device; then `line` is where it stopped).
    FileTooLarge { size: Option<u64>, limit: u64 },
    /// A line (outside its comment) that is not UTF-8.
    InvalidUtf8,
    /// The operating system could not open or read the file.
    Io {
        kind: std::io::ErrorKind,
        message: String,
    },
}

/// Longest quoted input kept in an error, in bytes.
pub const MAX_QUOTED_BYTES: usize = 40;

/// `text`, clipped at a character boundary to [`MAX_QUOTED_BYTES`], with an
/// ellipsis when something was cut, and its control characters escaped
/// ([`printable`]): it is shown to a reader.
pub(crate) fn quote(text: &str) -> String {
    if text.len() <= MAX_QUOTED_BYTES {
        return printable(text);
    }
    let mut end = MAX_QUOTED_BYTES;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}…", printable(&text[..end]))
}

impl G2oError {
    pub(crate) fn new(line: usize, kind: G2oErrorKind) -> Self {
        Self { line, kind }
    }
}

impl fmt::Display for G2oError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line > 0 {
            write!(f, "line {}: ", self.line)?;
        }
        self.kind.fmt(f)
    }
}

impl std::error::Error for G2oError {}

impl fmt::Display for G2oErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use G2oErrorKind::*;
        match self {
            BadNumber { tag, field, text } => {
                write!(
                    f,
                    "{tag} field '{field}': expected a number, found '{text}'"
                )
            }
            BadId { tag, field, text } => write!(
                f,
                "{tag} field '{field}': expected a vertex id (a whole number, 0 or more), \
                 found '{text}'"
            ),
            NonFinite { tag, field, text } => {
                write!(f, "{tag} field '{field}': '{text}' is not a finite number")
            }
            MissingFields {
                tag,
                expected,
                found,
            } => write!(
                f,
                "{tag} needs {expected} {} after the tag, found only {found}",
                plural(*expected, "field", "fields")
            ),
            TrailingFields {
                tag,
                expected,
                found,
            } => write!(
                f,
                "{tag} takes {expected} fields after the tag, found {found} \
                 (extra fields are refused, not ignored; '#' starts a comment)"
            ),
            DuplicateVertex { id, first_line } => write!(
                f,
                "vertex {id} is defined twice (first on line {first_line})"
            ),
            MissingVertex { tag, id } => {
                write!(f, "{tag} names vertex {id}, which the file never defines")
            }
            WrongVertexKind {
                tag,
                id,
                expected,
                found,
                defined_on,
            } => write!(
                f,
                "{tag} needs vertex {id} to be {expected}, but line {defined_on} defines it \
                 as {found}"
            ),
            MixedFormats {
                tag,
                format,
                first_tag,
                first_line,
            } => write!(
                f,
                "{tag} is not a {format} tag, but line {first_line} ({first_tag}) made this a \
                 {format} file; g2o and TORO tags must not be mixed"
            ),
            Empty => f.write_str("the file defines no vertices"),
            LineTooLong { limit } => write!(
                f,
                "the line is longer than {limit} bytes, the most a line may hold; reading \
                 stopped there"
            ),
            FileTooLarge {
                size: Some(size),
                limit,
            } => write!(
                f,
                "the file is {size} bytes; files over {limit} bytes ({} MiB) are refused",
                limit >> 20
            ),
            FileTooLarge { size: None, limit } => write!(
                f,
                "the input is longer than {limit} bytes ({} MiB), the most a file may hold; \
                 reading stopped there",
                limit >> 20
            ),
            InvalidUtf8 => f.write_str("the line is not valid UTF-8 (outside any '#' comment)"),
            Io { message, .. } => write!(f, "could not read the file: {message}"),
        }
    }
}

fn plural(n: usize, one: &'static str, many: &'static str) -> &'static str {
    if n == 1 {
        one
    } else {
        many
    }
}

/// Why a file cannot be written as TORO 2-D, which knows only poses and
/// pose-to-pose edges (and `FIX`, which is written as in g2o).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ToroWriteError {
    /// The file has point vertices.
    Points { count: usize },
    /// The file has pose-to-point edges.
    PointEdges { count: usize },
    /// The file has pose priors.
    Priors { count: usize },
}

impl fmt::Display for ToroWriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (count, what) = match *self {
            ToroWriteError::Points { count } => (count, "point vertices (VERTEX_XY)"),
            ToroWriteError::PointEdges { count } => (count, "point edges (EDGE_SE2_XY)"),
            ToroWriteError::Priors { count } => (count, "pose priors (EDGE_PRIOR_SE2)"),
        };
        write!(
            f,
            "TORO 2-D cannot hold the file's {count} {what}; write it as g2o instead"
        )
    }
}

impl std::error::Error for ToroWriteError {}
