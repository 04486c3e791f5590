//! Every error kind, on the line where it happens, in plain words.

use std::io::{self, BufReader, Read};

use springs_scenes::g2o::{self, Format, G2oError, G2oErrorKind, VertexKind, MAX_LINE_BYTES};

const TWO_POSES: &str = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";

fn err(text: &str) -> G2oError {
    match g2o::read(text) {
        Ok(f) => panic!("expected an error, read {f:?}"),
        Err(e) => e,
    }
}

fn s(x: &str) -> String {
    x.to_owned()
}

#[test]
fn bad_number_names_line_tag_and_field() {
    let mut text = String::new();
    for id in 0..10 {
        text += &format!("VERTEX_SE2 {id} 0 0 0\n");
    }
    text += "# line 11\n";
    text += "EDGE_SE2 0 1 1 0 0 1 0 0 abc 0 1\n";
    let e = err(&text);
    assert_eq!(e.line, 12);
    assert_eq!(
        e.kind,
        G2oErrorKind::BadNumber {
            tag: "EDGE_SE2",
            field: "I22",
            text: s("abc")
        }
    );
    assert_eq!(
        e.to_string(),
        "line 12: EDGE_SE2 field 'I22': expected a number, found 'abc'"
    );
}

#[test]
fn bad_number_in_toro_names_the_toro_field() {
    // TORO's fifth information entry is I13.
    let e = err("VERTEX2 0 0 0 0\nVERTEX2 1 0 0 0\nEDGE2 0 1 1 0 0 1 0 1 1 x 0\n");
    assert_eq!(e.line, 3);
    assert_eq!(
        e.to_string(),
        "line 3: EDGE2 field 'I13': expected a number, found 'x'"
    );
}

#[test]
fn bad_id() {
    for (text, field, bad) in [
        ("VERTEX_SE2 -1 0 0 0\n", "id", "-1"),
        ("VERTEX_SE2 1.5 0 0 0\n", "id", "1.5"),
        (
            "VERTEX_SE2 18446744073709551616 0 0 0\n",
            "id",
            "18446744073709551616",
        ),
        (
            "VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 one 1 0 0 1 0 0 1 0 1\n",
            "to",
            "one",
        ),
    ] {
        let e = err(text);
        assert_eq!(e.line, text.lines().count());
        assert!(
            matches!(&e.kind, G2oErrorKind::BadId { field: f, text: t, .. } if *f == field && t == bad),
            "{e:?}"
        );
    }
    assert_eq!(
        err("VERTEX_SE2 x 0 0 0").to_string(),
        "line 1: VERTEX_SE2 field 'id': expected a vertex id (a whole number, 0 or more), \
         found 'x'"
    );
}

#[test]
fn non_finite() {
    for bad in ["inf", "-inf", "NaN", "nan", "infinity", "1e999"] {
        let e = err(&format!("VERTEX_XY 4 0 {bad}\n"));
        assert_eq!(e.line, 1);
        assert_eq!(
            e.kind,
            G2oErrorKind::NonFinite {
                tag: "VERTEX_XY",
                field: "y",
                text: s(bad)
            }
        );
    }
    let e = err(&format!("{TWO_POSES}EDGE_SE2 0 1 1 0 0 1 0 0 1 0 inf\n"));
    assert_eq!(
        e.to_string(),
        "line 3: EDGE_SE2 field 'I33': 'inf' is not a finite number"
    );
}

#[test]
fn missing_fields() {
    let e = err("VERTEX_SE2 0 1 2\n");
    assert_eq!(
        e.kind,
        G2oErrorKind::MissingFields {
            tag: "VERTEX_SE2",
            expected: 4,
            found: 3
        }
    );
    assert_eq!(
        e.to_string(),
        "line 1: VERTEX_SE2 needs 4 fields after the tag, found only 3"
    );
    let e = err(&format!("{TWO_POSES}\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0\n"));
    assert_eq!(e.line, 4);
    assert_eq!(
        e.kind,
        G2oErrorKind::MissingFields {
            tag: "EDGE_SE2",
            expected: 11,
            found: 10
        }
    );
    let e = err(&format!("{TWO_POSES}FIX\n"));
    assert_eq!(e.line, 3);
    assert_eq!(
        e.to_string(),
        "line 3: FIX needs 1 field after the tag, found only 0"
    );
    // A comment ends the fields.
    let e = err("VERTEX_SE2 0 1 2 # 3\n");
    assert!(matches!(
        e.kind,
        G2oErrorKind::MissingFields { found: 3, .. }
    ));
}

#[test]
fn trailing_fields() {
    let e = err("VERTEX_XY 0 1 2 3 4\n");
    assert_eq!(
        e.kind,
        G2oErrorKind::TrailingFields {
            tag: "VERTEX_XY",
            expected: 3,
            found: 5
        }
    );
    assert!(e
        .to_string()
        .starts_with("line 1: VERTEX_XY takes 3 fields after the tag, found 5"));
}

#[test]
fn duplicate_vertex_across_kinds() {
    let e = err("VERTEX_SE2 7 0 0 0\n\nVERTEX_XY 7 1 1\n");
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::DuplicateVertex {
            id: 7,
            first_line: 1
        }
    );
    assert_eq!(
        e.to_string(),
        "line 3: vertex 7 is defined twice (first on line 1)"
    );
}

#[test]
fn missing_vertex_reports_the_first_offending_line() {
    let text = format!(
        "{TWO_POSES}EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 1 9 1 0 0 1 0 0 1 0 1\nFIX 8\n"
    );
    let e = err(&text);
    assert_eq!(e.line, 4);
    assert_eq!(
        e.kind,
        G2oErrorKind::MissingVertex {
            tag: "EDGE_SE2",
            id: 9
        }
    );
    let e = err(&format!("{TWO_POSES}FIX 0 8\n"));
    assert_eq!(
        e.to_string(),
        "line 3: FIX names vertex 8, which the file never defines"
    );
}

#[test]
fn forward_references_are_fine() {
    let f = g2o::read(
        "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nFIX 1\nVERTEX_SE2 1 0 0 0\nVERTEX_SE2 0 0 0 0\n",
    )
    .unwrap();
    assert_eq!(f.edges.len(), 1);
    assert_eq!(f.fixed, vec![1]);
}

#[test]
fn wrong_vertex_kind() {
    let e = err("VERTEX_SE2 0 0 0 0\nVERTEX_XY 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n");
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::WrongVertexKind {
            tag: "EDGE_SE2",
            id: 1,
            expected: VertexKind::Pose,
            found: VertexKind::Point,
            defined_on: 2
        }
    );
    assert_eq!(
        e.to_string(),
        "line 3: EDGE_SE2 needs vertex 1 to be a pose, but line 2 defines it as a point"
    );
    let e = err("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2_XY 0 1 1 0 1 0 1\n");
    assert!(matches!(
        e.kind,
        G2oErrorKind::WrongVertexKind {
            expected: VertexKind::Point,
            found: VertexKind::Pose,
            ..
        }
    ));
}

#[test]
fn mixed_formats() {
    let e = err("# g2o\nVERTEX_SE2 0 0 0 0\nVERTEX2 1 0 0 0\n");
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::MixedFormats {
            tag: "VERTEX2",
            format: Format::G2o,
            first_tag: "VERTEX_SE2",
            first_line: 2
        }
    );
    assert_eq!(
        e.to_string(),
        "line 3: VERTEX2 is not a g2o tag, but line 2 (VERTEX_SE2) made this a g2o file; \
         g2o and TORO tags must not be mixed"
    );
    let e = err("VERTEX2 0 0 0 0\nVERTEX_XY 1 0 0\n");
    assert!(matches!(
        e.kind,
        G2oErrorKind::MixedFormats {
            format: Format::Toro,
            ..
        }
    ));
    // FIX belongs to both.
    assert_eq!(
        g2o::read("FIX 0\nVERTEX2 0 0 0 0\n").unwrap().format,
        Format::Toro
    );
}

#[test]
fn empty() {
    for text in [
        "",
        "\n\n",
        "# just a comment\n",
        "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n",
    ] {
        let e = err(text);
        assert_eq!(
            e,
            G2oError {
                line: 0,
                kind: G2oErrorKind::Empty
            }
        );
        assert_eq!(e.to_string(), "the file defines no vertices");
    }
    // Edges but no vertices: still "no vertices", the clearer complaint.
    assert_eq!(
        err("EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n").kind,
        G2oErrorKind::Empty
    );
}

#[test]
fn line_too_long_from_a_string() {
    let long = format!("# {}\n", "x".repeat(MAX_LINE_BYTES));
    let e = err(&format!("{TWO_POSES}{long}"));
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::LineTooLong {
            limit: MAX_LINE_BYTES
        }
    );
    assert_eq!(
        e.to_string(),
        format!(
            "line 3: the line is longer than {MAX_LINE_BYTES} bytes, the most a line may hold; \
             reading stopped there"
        )
    );
    // Exactly at the limit is fine.
    let ok = format!("{TWO_POSES}#{}\n", "x".repeat(MAX_LINE_BYTES - 1));
    assert!(g2o::read(&ok).is_ok());
}

/// An endless stream of one line: `7` forever, never a newline, counting
/// what was read. The reader must refuse it without holding it, and stop
/// reading just past the limit (it used to wait for a newline forever).
struct Endless {
    read: usize,
}

impl Read for &mut Endless {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        buf.fill(b'7');
        self.read += buf.len();
        Ok(buf.len())
    }
}

#[test]
fn line_too_long_from_an_endless_stream() {
    let mut endless = Endless { read: 0 };
    let stream = io::Cursor::new(TWO_POSES.as_bytes()).chain(&mut endless);
    let e = g2o::read_from(BufReader::new(stream)).unwrap_err();
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::LineTooLong {
            limit: MAX_LINE_BYTES
        }
    );
    // At most one buffer (8 KiB) past the limit.
    assert!(
        endless.read <= MAX_LINE_BYTES + (8 << 10),
        "{}",
        endless.read
    );
}

#[test]
fn invalid_utf8_outside_comments_only() {
    let mut bytes = TWO_POSES.as_bytes().to_vec();
    bytes.extend_from_slice(b"# caf\xe9 in Latin-1 is fine here\n");
    assert!(g2o::read_from(&bytes[..]).is_ok());
    bytes.extend_from_slice(b"VERTEX_XY 5 \xff\xfe 0\n");
    let e = g2o::read_from(&bytes[..]).unwrap_err();
    assert_eq!(
        e,
        G2oError {
            line: 4,
            kind: G2oErrorKind::InvalidUtf8
        }
    );
    assert_eq!(
        e.to_string(),
        "line 4: the line is not valid UTF-8 (outside any '#' comment)"
    );
}

#[test]
fn io_error_opening_names_the_path() {
    let e = g2o::read_file("/nonexistent/springs/nothing.g2o").unwrap_err();
    assert_eq!(e.line, 0);
    let G2oErrorKind::Io { kind, message } = &e.kind else {
        panic!("{e:?}")
    };
    assert_eq!(*kind, io::ErrorKind::NotFound);
    assert!(
        message.starts_with("/nonexistent/springs/nothing.g2o: "),
        "{message}"
    );
    assert!(e
        .to_string()
        .starts_with("could not read the file: /nonexistent/"));
}

/// A stream that fails after its first two lines.
struct Failing {
    sent: bool,
}

impl Read for Failing {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        if self.sent {
            return Err(io::Error::new(
                io::ErrorKind::ConnectionReset,
                "cable pulled",
            ));
        }
        self.sent = true;
        let text = b"VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nVERT";
        buf[..text.len()].copy_from_slice(text);
        Ok(text.len())
    }
}

#[test]
fn io_error_mid_stream_names_the_line() {
    let e = g2o::read_from(BufReader::new(Failing { sent: false })).unwrap_err();
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::Io {
            kind: io::ErrorKind::ConnectionReset,
            message: s("cable pulled")
        }
    );
    assert_eq!(
        e.to_string(),
        "line 3: could not read the file: cable pulled"
    );
}

#[test]
fn long_garbage_is_clipped_in_messages() {
    let junk = "é".repeat(100);
    let e = err(&format!("VERTEX_XY 0 0 {junk}\n"));
    let G2oErrorKind::BadNumber { text, .. } = &e.kind else {
        panic!("{e:?}")
    };
    assert!(text.len() <= 40 + "…".len(), "{text}");
    assert!(text.ends_with('…'));
}
