//! Reading a file: from a string, from any `BufRead`, or from a path.
//!
//! The stream readers never hold more than [`MAX_LINE_BYTES`] of a line: a
//! longer one is skipped to its end (only counted, to report its length) and
//! refused, so a corrupt multi-gigabyte "line" cannot exhaust memory.

use std::fs::File;
use std::io::{self, BufRead, BufReader};
use std::path::Path;

use super::error::{G2oError, G2oErrorKind};
use super::model::PoseGraphFile;
use super::parse::Parser;

/// Longest line accepted, in bytes without the newline: 1 MiB. Real lines are
/// under 200 bytes; anything near this is a corrupt or wrong file.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// Reads a g2o or TORO 2-D file held in memory. The dialect is detected from
/// the tags (see the [module docs](super)).
pub fn read(text: &str) -> Result<PoseGraphFile, G2oError> {
    let mut parser = Parser::new();
    for (i, line) in text.split('\n').enumerate() {
        let number = i + 1;
        if line.len() > MAX_LINE_BYTES {
            return Err(G2oError::new(number, too_long(line.len(), MAX_LINE_BYTES)));
        }
        parser.line(number, line)?;
    }
    parser.finish()
}

/// Reads a g2o or TORO 2-D file from disk, line by line. I/O errors name
/// the path.
pub fn read_file(path: impl AsRef<Path>) -> Result<PoseGraphFile, G2oError> {
    let path = path.as_ref();
    let with_path = |mut e: G2oError| {
        if let G2oErrorKind::Io { message, .. } = &mut e.kind {
            *message = format!("{}: {message}", path.display());
        }
        e
    };
    let file = File::open(path).map_err(|e| with_path(io_error(0, &e)))?;
    read_from(BufReader::with_capacity(1 << 16, file)).map_err(with_path)
}

/// Reads a g2o or TORO 2-D file from a stream, line by line, holding at most
/// one line (of at most [`MAX_LINE_BYTES`]) beyond the stream's own buffer.
pub fn read_from<R: BufRead>(reader: R) -> Result<PoseGraphFile, G2oError> {
    let mut parser = Parser::new();
    let mut lines = BoundedLines::new(reader, MAX_LINE_BYTES);
    while let Some((number, bytes)) = lines.next_line()? {
        // A comment may hold any bytes: '#' is ASCII, so it cannot sit inside
        // a multi-byte UTF-8 sequence, and cutting there is safe.
        let content = match bytes.iter().position(|&b| b == b'#') {
            Some(hash) => &bytes[..hash],
            None => bytes,
        };
        let text = std::str::from_utf8(content)
            .map_err(|_| G2oError::new(number, G2oErrorKind::InvalidUtf8))?;
        parser.line(number, text)?;
    }
    parser.finish()
}

fn too_long(len: usize, limit: usize) -> G2oErrorKind {
    G2oErrorKind::LineTooLong { len, limit }
}

fn io_error(line: usize, e: &io::Error) -> G2oError {
    G2oError::new(
        line,
        G2oErrorKind::Io {
            kind: e.kind(),
            message: e.to_string(),
        },
    )
}

/// Splits a stream at `\n` into lines of at most `limit` bytes.
struct BoundedLines<R> {
    inner: R,
    buf: Vec<u8>,
    limit: usize,
    number: usize,
    at_end: bool,
}

impl<R: BufRead> BoundedLines<R> {
    fn new(inner: R, limit: usize) -> Self {
        Self {
            inner,
            buf: Vec::new(),
            limit,
            number: 0,
            at_end: false,
        }
    }

    /// The next line's 1-based number and bytes (without the `\n`), or
    /// `None` at the end of the stream.
    fn next_line(&mut self) -> Result<Option<(usize, &[u8])>, G2oError> {
        if self.at_end {
            return Ok(None);
        }
        self.buf.clear();
        self.number += 1;
        let mut len = 0usize;
        loop {
            let chunk = match self.inner.fill_buf() {
                Ok(chunk) => chunk,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(io_error(self.number, &e)),
            };
            if chunk.is_empty() {
                self.at_end = true;
                if len == 0 {
                    // Nothing after the last newline: no further line.
                    return Ok(None);
                }
                break;
            }
            let newline = chunk.iter().position(|&b| b == b'\n');
            let take = newline.unwrap_or(chunk.len());
            len = len.saturating_add(take);
            if len <= self.limit {
                self.buf.extend_from_slice(&chunk[..take]);
            }
            self.inner.consume(take + usize::from(newline.is_some()));
            if newline.is_some() {
                break;
            }
        }
        if len > self.limit {
            return Err(G2oError::new(self.number, too_long(len, self.limit)));
        }
        Ok(Some((self.number, &self.buf)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines_of(input: &[u8], limit: usize) -> Vec<Result<Vec<u8>, G2oError>> {
        let mut lines = BoundedLines::new(BufReader::with_capacity(3, input), limit);
        let mut out = Vec::new();
        loop {
            match lines.next_line() {
                Ok(Some((_, bytes))) => out.push(Ok(bytes.to_vec())),
                Ok(None) => break,
                Err(e) => {
                    out.push(Err(e));
                    break;
                }
            }
        }
        out
    }

    #[test]
    fn splits_across_buffer_boundaries() {
        let got = lines_of(b"abcdefg\n\nxy\nlast", 100);
        let want: Vec<Result<Vec<u8>, G2oError>> = vec![
            Ok(b"abcdefg".to_vec()),
            Ok(Vec::new()),
            Ok(b"xy".to_vec()),
            Ok(b"last".to_vec()),
        ];
        assert_eq!(got, want);
        assert_eq!(lines_of(b"a\n", 100), vec![Ok(b"a".to_vec())]);
        assert!(lines_of(b"", 100).is_empty());
    }

    #[test]
    fn refuses_a_long_line_with_its_full_length() {
        let got = lines_of(b"ok\n0123456789abc\nnext", 10);
        assert_eq!(got.len(), 2);
        let err = got[1].clone().unwrap_err();
        assert_eq!(err.line, 2);
        assert_eq!(err.kind, G2oErrorKind::LineTooLong { len: 13, limit: 10 });
    }

    #[test]
    fn a_line_exactly_at_the_limit_is_accepted() {
        assert_eq!(
            lines_of(b"0123456789", 10),
            vec![Ok(b"0123456789".to_vec())]
        );
    }
}
