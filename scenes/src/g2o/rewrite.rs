//! An estimate written into the file it came from, in place: every vertex
//! line gets its new numbers, every other byte stays where it was —
//! comments, blank lines, unknown tags, the byte-order mark, CRLF, the
//! dialect (a TORO file stays TORO).
//!
//! [`write_g2o`](super::write_g2o) writes a file from its data, which is
//! what a converter wants; a reader who solves *their* file wants it back
//! with only the estimates changed. A vertex line keeps what comes before
//! its tag and after its last number (spacing, `# comment`, `\r`); the
//! fields in between are written in the writers' shortest round-trip form.
//!
//! ```
//! use springs_scenes::g2o;
//!
//! let text = "# my robot\nVERTEX_SE2 0 0 0 0   # start\nVERTEX_SE2 1 1.5 0 0\r\nMY_TAG 7\n";
//! let mut solved = g2o::read(text)?;
//! solved.poses[1].x = 1.0;
//! let mut out = Vec::new();
//! g2o::rewrite_vertices(text.as_bytes(), &solved, &mut out).unwrap();
//! assert_eq!(
//!     String::from_utf8(out).unwrap(),
//!     "# my robot\nVERTEX_SE2 0 0.0 0.0 0.0   # start\nVERTEX_SE2 1 1.0 0.0 0.0\r\nMY_TAG 7\n"
//! );
//! # Ok::<(), g2o::G2oError>(())
//! ```

use std::fmt;
use std::io::{self, BufRead, Write};

use super::layout as lay;
use super::model::PoseGraphFile;
use super::write::{id, numbers};

/// Why a file could not be rewritten.
#[derive(Debug)]
pub enum RewriteError {
    /// Reading the original or writing the copy failed.
    Io(io::Error),
    /// The original's vertex lines no longer match the estimate (the file
    /// changed since it was read): line `line` has vertex `found`, the
    /// estimate expected `expected` (`None`: no more vertices).
    Changed {
        line: usize,
        found: Option<u64>,
        expected: Option<u64>,
    },
}

impl fmt::Display for RewriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RewriteError::Io(e) => write!(f, "{e}"),
            RewriteError::Changed { line, .. } => write!(
                f,
                "the input changed since it was read (its vertex lines differ from line {line} \
                 on); nothing was written"
            ),
        }
    }
}

impl std::error::Error for RewriteError {}

impl From<io::Error> for RewriteError {
    fn from(e: io::Error) -> Self {
        RewriteError::Io(e)
    }
}

/// Copies `original` to `out` line by line, replacing the numbers of each
/// vertex line with `solved`'s (same vertices, in file order: what
/// [`write_back`](super::write_back) gives for the file read from
/// `original`).
pub fn rewrite_vertices<R: BufRead, W: Write>(
    mut original: R,
    solved: &PoseGraphFile,
    mut out: W,
) -> Result<(), RewriteError> {
    let mut poses = solved.poses.iter();
    let mut points = solved.points.iter();
    let mut line = Vec::new();
    let mut number = 0usize;
    let mut text = String::new();
    loop {
        line.clear();
        if original.read_until(b'\n', &mut line)? == 0 {
            break;
        }
        number += 1;
        let Some(fields) = vertex_fields(&line) else {
            out.write_all(&line)?;
            continue;
        };
        let changed = |found, expected| RewriteError::Changed {
            line: number,
            found,
            expected,
        };
        text.clear();
        text.push_str(fields.tag);
        match fields.tag {
            lay::VERTEX_SE2 | lay::VERTEX2 => {
                let p = poses.next().ok_or(changed(Some(fields.id), None))?;
                if p.id != fields.id {
                    return Err(changed(Some(fields.id), Some(p.id)));
                }
                id(&mut text, p.id);
                numbers(&mut text, &[p.x, p.y, p.theta]);
            }
            _ => {
                let p = points.next().ok_or(changed(Some(fields.id), None))?;
                if p.id != fields.id {
                    return Err(changed(Some(fields.id), Some(p.id)));
                }
                id(&mut text, p.id);
                numbers(&mut text, &[p.x, p.y]);
            }
        }
        out.write_all(&line[..fields.start])?;
        out.write_all(text.as_bytes())?;
        out.write_all(&line[fields.end..])?;
    }
    if let Some(p) = poses.next() {
        return Err(RewriteError::Changed {
            line: number,
            found: None,
            expected: Some(p.id),
        });
    }
    if let Some(p) = points.next() {
        return Err(RewriteError::Changed {
            line: number,
            found: None,
            expected: Some(p.id),
        });
    }
    out.flush()?;
    Ok(())
}

/// A vertex line's tag, id, and the byte range from the tag to the end of
/// its last field.
struct VertexFields {
    tag: &'static str,
    id: u64,
    start: usize,
    end: usize,
}

fn vertex_fields(line: &[u8]) -> Option<VertexFields> {
    let content = match line.iter().position(|&b| b == b'#') {
        Some(hash) => &line[..hash],
        None => line,
    };
    // A leading byte-order mark is kept, like any other prefix.
    let skip = if content.starts_with(b"\xEF\xBB\xBF") {
        3
    } else {
        0
    };
    let is_space = |b: &u8| b.is_ascii_whitespace();
    let start = skip + content[skip..].iter().position(|b| !is_space(b))?;
    let end = content.len() - content.iter().rev().position(|b| !is_space(b))?;
    let fields = std::str::from_utf8(&content[start..end]).ok()?;
    let mut tokens = fields.split_ascii_whitespace();
    let tag = match tokens.next()? {
        lay::VERTEX_SE2 => lay::VERTEX_SE2,
        lay::VERTEX2 => lay::VERTEX2,
        lay::VERTEX_XY => lay::VERTEX_XY,
        lay::VERTEX_POINT_XY => lay::VERTEX_POINT_XY,
        _ => return None,
    };
    let id = tokens.next()?.parse().ok()?;
    Some(VertexFields {
        tag,
        id,
        start,
        end,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::g2o::read;

    fn rewrite(text: &str, solved: &PoseGraphFile) -> Result<String, RewriteError> {
        let mut out = Vec::new();
        rewrite_vertices(text.as_bytes(), solved, &mut out)?;
        Ok(String::from_utf8(out).unwrap())
    }

    #[test]
    fn keeps_everything_but_the_numbers() {
        let text = "\u{feff}VERTEX2 0 0 0 0\n\n  VERTEX2\t1 2 0 0 #c\r\nEDGE2 0 1 1 0 0 1 0 1 1 0 0\nPWN \u{1b}x\nFIX 0";
        let mut solved = read(text).unwrap();
        solved.poses[1].theta = -0.5;
        let got = rewrite(text, &solved).unwrap();
        assert_eq!(
            got,
            "\u{feff}VERTEX2 0 0.0 0.0 0.0\n\n  VERTEX2 1 2.0 0.0 -0.5 #c\r\n\
             EDGE2 0 1 1 0 0 1 0 1 1 0 0\nPWN \u{1b}x\nFIX 0"
        );
        // Reading the result gives the estimate back.
        assert_eq!(read(&got).unwrap().poses, solved.poses);
    }

    #[test]
    fn refuses_an_input_that_changed() {
        let text = "VERTEX_SE2 0 0 0 0\nVERTEX_XY 5 1 1\n";
        let solved = read(text).unwrap();
        let other = "VERTEX_SE2 0 0 0 0\nVERTEX_XY 6 1 1\n";
        assert!(matches!(
            rewrite(other, &solved),
            Err(RewriteError::Changed { line: 2, .. })
        ));
        assert!(matches!(
            rewrite("VERTEX_SE2 0 0 0 0\n", &solved),
            Err(RewriteError::Changed { line: 1, .. })
        ));
    }
}
