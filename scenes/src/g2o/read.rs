//! Reading a file: from a string, from any `BufRead`, or from a path.
//!
//! The stream readers never hold more than [`MAX_LINE_BYTES`] of a line: a
//! longer one is refused as soon as it passes the limit, without reading
//! on to its end, so a corrupt multi-gigabyte "line" cannot exhaust memory
//! and a stream that never sends a newline (`/dev/zero`) cannot hang the
//! reader. No input is read past [`MAX_FILE_BYTES`].
//!
//! A leading UTF-8 byte-order mark (`EF BB BF`, which some Windows editors
//! write) is not part of the first tag: every reader skips it, as a
//! browser's `Blob.text()` does, so a file reads the same everywhere.

use std::fs::File;
use std::io::{self, BufRead, BufReader};
use std::path::Path;

use super::error::{G2oError, G2oErrorKind};
use super::model::PoseGraphFile;
use super::parse::Parser;

/// Longest line accepted, in bytes without the newline: 1 MiB. Real lines are
/// under 200 bytes; anything near this is a corrupt or wrong file.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// Most bytes a file may hold: 256 MiB, about 2.5 million lines of a real
/// file (city10000 is 1.7 MB). The reader, the converter and the graph each
/// take memory in proportion to the file, so this bounds them all.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// The UTF-8 byte-order mark.
const BOM: &str = "\u{feff}";

/// Reads a g2o or TORO 2-D file held in memory. The dialect is detected from
/// the tags (see the [module docs](super)).
pub fn read(text: &str) -> Result<PoseGraphFile, G2oError> {
    let mut parser = Parser::new();
    // Bytes up to the end of the current line, newline included: the same
    // count the stream reader keeps, so both refuse on the same line.
    let mut end = 0u64;
    for (i, line) in text.split('\n').enumerate() {
        let number = i + 1;
        // The mark counts towards the first line's length, as it does for
        // the stream reader.
        if line.len() > MAX_LINE_BYTES {
            return Err(G2oError::new(number, too_long(MAX_LINE_BYTES)));
        }
        let len = line.len() as u64;
        let newline = end + len < text.len() as u64;
        end += len + u64::from(newline);
        if end > MAX_FILE_BYTES {
            return Err(G2oError::new(number, too_big(None)));
        }
        let line = if number == 1 {
            line.strip_prefix(BOM).unwrap_or(line)
        } else {
            line
        };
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
    // A regular file says its size up front; a pipe or a device does not,
    // and is stopped by the count in `read_from` instead.
    if let Ok(meta) = file.metadata() {
        if meta.is_file() && meta.len() > MAX_FILE_BYTES {
            return Err(G2oError::new(0, too_big(Some(meta.len()))));
        }
    }
    read_from(BufReader::with_capacity(1 << 16, file)).map_err(with_path)
}

/// Reads a g2o or TORO 2-D file from a stream, line by line, holding at most
/// one line (of at most [`MAX_LINE_BYTES`]) beyond the stream's own buffer.
pub fn read_from<R: BufRead>(reader: R) -> Result<PoseGraphFile, G2oError> {
    let mut parser = Parser::new();
    let mut lines = BoundedLines::new(reader, MAX_LINE_BYTES, MAX_FILE_BYTES);
    while let Some((number, mut bytes)) = lines.next_line()? {
        if number == 1 {
            bytes = bytes.strip_prefix(BOM.as_bytes()).unwrap_or(bytes);
        }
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

fn too_long(limit: usize) -> G2oErrorKind {
    G2oErrorKind::LineTooLong { limit }
}

fn too_big(size: Option<u64>) -> G2oErrorKind {
    G2oErrorKind::FileTooLarge {
        size,
        limit: MAX_FILE_BYTES,
    }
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

/// Splits a stream at `\n` into lines of at most `limit` bytes, reading at
/// most `file_limit` bytes in all.
struct BoundedLines<R> {
    inner: R,
    buf: Vec<u8>,
    limit: usize,
    file_limit: u64,
    /// Bytes consumed so far, newlines included.
    consumed: u64,
    number: usize,
    at_end: bool,
}

impl<R: BufRead> BoundedLines<R> {
    fn new(inner: R, limit: usize, file_limit: u64) -> Self {
        Self {
            inner,
            buf: Vec::new(),
            limit,
            file_limit,
            consumed: 0,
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
            // Refused as soon as it is known, not at the newline that may
            // never come.
            if len > self.limit {
                return Err(G2oError::new(self.number, too_long(self.limit)));
            }
            self.buf.extend_from_slice(&chunk[..take]);
            let used = take + usize::from(newline.is_some());
            self.inner.consume(used);
            self.consumed = self.consumed.saturating_add(used as u64);
            if self.consumed > self.file_limit {
                return Err(G2oError::new(
                    self.number,
                    G2oErrorKind::FileTooLarge {
                        size: None,
                        limit: self.file_limit,
                    },
                ));
            }
            if newline.is_some() {
                break;
            }
        }
        Ok(Some((self.number, &self.buf)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines_of(input: &[u8], limit: usize) -> Vec<Result<Vec<u8>, G2oError>> {
        lines_within(input, limit, u64::MAX)
    }

    fn lines_within(input: &[u8], limit: usize, file_limit: u64) -> Vec<Result<Vec<u8>, G2oError>> {
        let mut lines = BoundedLines::new(BufReader::with_capacity(3, input), limit, file_limit);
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
    fn refuses_a_long_line_as_soon_as_it_passes_the_limit() {
        let got = lines_of(b"ok\n0123456789abc\nnext", 10);
        assert_eq!(got.len(), 2);
        let err = got[1].clone().unwrap_err();
        assert_eq!(err.line, 2);
        assert_eq!(err.kind, G2oErrorKind::LineTooLong { limit: 10 });
    }

    #[test]
    fn stops_reading_at_the_file_limit() {
        let got = lines_within(b"ab\ncd\nef\ngh\n", 100, 7);
        assert_eq!(got.len(), 3);
        let err = got[2].clone().unwrap_err();
        assert_eq!(err.line, 3);
        assert_eq!(
            err.kind,
            G2oErrorKind::FileTooLarge {
                size: None,
                limit: 7
            }
        );
        assert_eq!(lines_within(b"ab\ncd\n", 100, 6).len(), 2);
    }

    #[test]
    fn a_line_exactly_at_the_limit_is_accepted() {
        assert_eq!(
            lines_of(b"0123456789", 10),
            vec![Ok(b"0123456789".to_vec())]
        );
    }
}
