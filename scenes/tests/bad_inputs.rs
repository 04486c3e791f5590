//! The README's bad-input table, file side: each row's input, read (and
//! converted, and solved) the way `springs solve` and the figures do, and
//! what Springs answers. The CLI's exit codes and messages are in
//! `cli/tests/bad_inputs.rs`, the solver API's in `solver/tests/bad_input.rs`.

use springs_scenes::apartment::apartment;
use springs_scenes::g2o::{self, ConvertErrorKind, G2oErrorKind, MAX_LINE_BYTES};
use springs_scenes::outliers::{with_false_closure, FalseClosure, KernelScope};
use springs_solver::optimizer::{levenberg_marquardt, LmConfig, Termination};
use springs_solver::{Kernel, Key, SolverError};

const POSES: &str = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 2 0 0\n";

fn edge(i: u64, j: u64, dx: &str, info: &str) -> String {
    format!("EDGE_SE2 {i} {j} {dx} 0 0 {info}\n")
}

const UNIT: &str = "1 0 0 1 0 1";

#[test]
fn nan_and_inf_in_a_measurement_are_refused_on_their_line() {
    for bad in ["nan", "NaN", "inf", "-inf", "1e999"] {
        let text = format!("{POSES}{}", edge(0, 1, bad, UNIT));
        let e = g2o::read(&text).unwrap_err();
        assert_eq!(e.line, 4, "{bad}");
        assert!(
            matches!(e.kind, G2oErrorKind::NonFinite { field: "dx", .. }),
            "{bad}: {e}"
        );
        assert!(e.to_string().contains("not a finite number"), "{e}");
    }
}

#[test]
fn a_1e300_measurement_is_refused_on_its_line_before_solving() {
    // 1e300 is finite, so the reader takes it; its square is not, so the
    // converter names the line instead of letting the solve fail on "the cost".
    let text = format!(
        "{POSES}{}{}",
        edge(0, 1, "1", UNIT),
        edge(1, 2, "1e300", UNIT)
    );
    let file = g2o::read(&text).unwrap();
    let e = g2o::to_factor_graph(&file).unwrap_err();
    assert_eq!(e.line, 5);
    assert!(matches!(
        e.kind,
        ConvertErrorKind::CostOverflow {
            tag: "EDGE_SE2",
            ..
        }
    ));
    assert!(e.to_string().starts_with("line 5: EDGE_SE2's cost"), "{e}");
    // The same for an information entry of 1e300.
    let text = format!("{POSES}{}", edge(0, 1, "1e5", "1e300 0 0 1 0 1"));
    let e = g2o::to_factor_graph(&g2o::read(&text).unwrap()).unwrap_err();
    assert!(
        matches!(e.kind, ConvertErrorKind::CostOverflow { .. }),
        "{e}"
    );
    // A large but representable lie is solved, not refused.
    let text = format!(
        "{POSES}{}{}",
        edge(0, 1, "1", UNIT),
        edge(1, 2, "1e100", UNIT)
    );
    assert!(g2o::to_factor_graph(&g2o::read(&text).unwrap()).is_ok());
}

#[test]
fn zero_or_indefinite_information_is_refused_on_its_line() {
    for info in ["0 0 0 0 0 0", "1 0 0 0 0 1", "1 5 0 1 0 1", "-1 0 0 1 0 1"] {
        let text = format!("{POSES}{}", edge(0, 1, "1", info));
        let e = g2o::to_factor_graph(&g2o::read(&text).unwrap()).unwrap_err();
        assert_eq!(e.line, 4, "{info}");
        assert!(
            matches!(
                e.kind,
                ConvertErrorKind::Information {
                    tag: "EDGE_SE2",
                    ..
                }
            ),
            "{info}: {e}"
        );
        assert!(e.to_string().contains("not positive definite"), "{e}");
    }
}

#[test]
fn non_symmetric_information_cannot_be_written_in_a_file() {
    // A file stores the upper triangle; the reader mirrors it, so what it
    // returns is symmetric by construction (the API refuses an asymmetric
    // matrix: solver/tests/bad_input.rs).
    let text = format!("{POSES}{}", edge(0, 1, "1", "4 1 2 5 3 6"));
    let file = g2o::read(&text).unwrap();
    let g2o::Edge::Se2 { information, .. } = file.edges[0] else {
        panic!("an SE(2) edge")
    };
    let m = information.matrix();
    let transposed: Vec<Vec<f64>> = (0..3)
        .map(|c| m.iter().map(|row| row[c]).collect())
        .collect();
    let rows: Vec<Vec<f64>> = m.iter().map(|row| row.to_vec()).collect();
    assert_eq!(rows, transposed);
}

#[test]
fn a_duplicate_vertex_id_is_refused_naming_both_lines() {
    let e = g2o::read("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_XY 0 3 3\n").unwrap_err();
    assert_eq!(e.line, 3);
    assert_eq!(
        e.kind,
        G2oErrorKind::DuplicateVertex {
            id: 0,
            first_line: 1
        }
    );
}

#[test]
fn an_edge_to_a_missing_vertex_is_refused_on_its_line() {
    let text = format!("{POSES}{}", edge(0, 7, "1", UNIT));
    let e = g2o::read(&text).unwrap_err();
    assert_eq!(e.line, 4);
    assert_eq!(
        e.to_string(),
        "line 4: EDGE_SE2 names vertex 7, which the file never defines"
    );
}

#[test]
fn an_empty_file_is_refused() {
    for text in [
        "",
        "\n\n",
        "# only a comment\n",
        "PARAMS_SE2OFFSET 0 0 0 0\n",
    ] {
        let e = g2o::read(text).unwrap_err();
        assert_eq!(e.kind, G2oErrorKind::Empty, "{text:?}");
        assert_eq!(e.to_string(), "the file defines no vertices");
        assert_eq!(g2o::read_from(text.as_bytes()).unwrap_err(), e);
    }
}

#[test]
fn a_100_mb_line_is_refused_without_holding_it() {
    // From a stream (what `springs solve` reads): refused once it passes
    // MAX_LINE_BYTES, never buffered past it, and not read to its end.
    let len = 100 * 1024 * 1024;
    let head = b"VERTEX_SE2 0 0 0 0\n# ";
    let tail = b"\nVERTEX_SE2 1 1 0 0\n";
    let stream = std::io::Read::chain(
        std::io::Read::chain(&head[..], std::io::repeat(b'x').take_bytes(len)),
        &tail[..],
    );
    let e = g2o::read_from(std::io::BufReader::new(stream)).unwrap_err();
    assert_eq!(e.line, 2);
    assert_eq!(
        e.kind,
        G2oErrorKind::LineTooLong {
            limit: MAX_LINE_BYTES
        }
    );
    assert!(
        e.to_string()
            .contains("the line is longer than 1048576 bytes"),
        "{e}"
    );
}

trait TakeBytes: std::io::Read + Sized {
    fn take_bytes(self, n: u64) -> std::io::Take<Self> {
        self.take(n)
    }
}
impl<R: std::io::Read> TakeBytes for R {}

#[test]
fn a_disconnected_graph_is_refused_naming_the_unanchored_part() {
    // 0–1–2 and 3–4: the converter anchors pose 0, notes the loose part, and
    // the solver names a variable of it.
    let text = format!(
        "{POSES}VERTEX_SE2 3 5 5 0\nVERTEX_SE2 4 6 5 0\n{}{}{}",
        edge(0, 1, "1", UNIT),
        edge(1, 2, "1", UNIT),
        edge(3, 4, "1", UNIT)
    );
    let c = g2o::to_factor_graph(&g2o::read(&text).unwrap()).unwrap();
    assert!(
        c.conversion
            .notes
            .iter()
            .any(|n| n.contains("no prior or FIX") && n.contains("vertex 3")),
        "{:?}",
        c.conversion.notes
    );
    let e = levenberg_marquardt(&c.graph, c.values, &LmConfig::default()).unwrap_err();
    assert_eq!(e, SolverError::MissingPrior { key: Key::Pose(3) });
    assert_eq!(c.conversion.ids.id(Key::Pose(3)), Some(3));
}

#[test]
fn a_file_with_no_prior_is_anchored_at_its_first_pose_and_says_so() {
    let text = format!("{POSES}{}{}", edge(0, 1, "1", UNIT), edge(1, 2, "1", UNIT));
    let c = g2o::to_factor_graph(&g2o::read(&text).unwrap()).unwrap();
    assert_eq!(c.conversion.anchored, Some(0));
    assert!(c
        .conversion
        .notes
        .iter()
        .any(|n| n.contains("anchored the first pose")));
    let s = levenberg_marquardt(&c.graph, c.values, &LmConfig::default()).unwrap();
    assert!(s.report.final_cost() < 1e-20);
}

#[test]
fn a_false_closure_of_a_million_metres_is_survived() {
    let clean = apartment(42);
    let spec = FalseClosure {
        error: 1e6,
        ..FalseClosure::default()
    };
    let l2 = |scene: &springs_scenes::scene::Scene| {
        levenberg_marquardt(scene.graph(), scene.initial.clone(), &LmConfig::default()).unwrap()
    };
    // L2 believes it: the map is wrecked but finite, and the solver says
    // where it stopped.
    let (bad, k) =
        with_false_closure(&clean, &spec, Kernel::L2, KernelScope::LoopClosures).unwrap();
    let s = l2(&bad);
    assert!(s.values.all_finite());
    assert!(s.report.final_cost().is_finite());
    let rmse = bad.trajectory_rmse(&s.values).unwrap();
    println!(
        "1e6 m lie, L2: RMSE {rmse:.3e} m, {:?}",
        s.report.termination
    );
    assert!(rmse > 1e3, "L2 moved only {rmse} m");
    // Cauchy and Geman–McClure switch it off: the map is as good as with no
    // lie at all, and the lie's weight is ~0.
    let clean_rmse = clean.trajectory_rmse(&l2(&clean).values).unwrap();
    for kernel in [
        Kernel::cauchy(2.3849).unwrap(),
        Kernel::geman_mcclure(1.0).unwrap(),
    ] {
        let (bad, k2) =
            with_false_closure(&clean, &spec, kernel, KernelScope::LoopClosures).unwrap();
        assert_eq!(k, k2);
        let s = l2(&bad);
        assert_ne!(s.report.termination, Termination::MaxIterations);
        let rmse = bad.trajectory_rmse(&s.values).unwrap();
        println!(
            "1e6 m lie, {}: RMSE {rmse:.4} m (clean {clean_rmse:.4})",
            kernel.name()
        );
        assert!(
            (rmse - clean_rmse).abs() < 0.01,
            "{}: {rmse} vs {clean_rmse}",
            kernel.name()
        );
        assert!(bad.weight(k2, &s.values).unwrap() < 1e-9);
    }
}

/// A fresh file name in Cargo's temporary folder for integration tests. Not
/// `std::process::id()` nor `std::env::temp_dir()`: they panic on
/// wasm32-wasip1, where these tests run too.
fn temp_path(what: &str) -> std::path::PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("springs-{what}-{nanos}.g2o"))
}

#[test]
fn a_byte_order_mark_is_skipped_by_every_reader() {
    // The mark on the first line, which is an edge: it used to stick to the
    // tag, so the edge was skipped as an unknown "\u{feff}EDGE_SE2".
    let text = format!("\u{feff}{}{POSES}", edge(0, 1, "1", UNIT));
    let from_str = g2o::read(&text).unwrap();
    assert_eq!(from_str.edges.len(), 1);
    assert!(
        from_str.unknown_tags.is_empty(),
        "{:?}",
        from_str.unknown_tags
    );
    assert_eq!(from_str.edge_lines, [1]);
    let from_stream = g2o::read_from(text.as_bytes()).unwrap();
    assert_eq!(from_stream, from_str);
    let path = temp_path("bom");
    std::fs::write(&path, &text).unwrap();
    let from_file = g2o::read_file(&path);
    let _ = std::fs::remove_file(&path);
    assert_eq!(from_file.unwrap(), from_str);
    // Only a leading mark is skipped: one further down is part of its tag.
    let later = format!("{POSES}\u{feff}{}", edge(0, 1, "1", UNIT));
    assert_eq!(g2o::read(&later).unwrap().unknown_line_count(), 1);
}

#[test]
fn control_characters_from_a_file_are_escaped_in_every_message() {
    // An unknown tag holding a terminal title sequence and a clear screen.
    let tag = "PWN\u{1b}]0;owned\u{7}\u{1b}[2J";
    let text = format!("{POSES}{tag} 1 2 3\n{}", edge(0, 1, "1", UNIT));
    let converted = g2o::to_factor_graph(&g2o::read(&text).unwrap()).unwrap();
    let note = converted
        .conversion
        .notes
        .iter()
        .find(|n| n.contains("PWN"))
        .expect("a note for the unknown tag");
    assert!(!note.chars().any(g2o::needs_escape), "{note:?}");
    assert!(
        note.contains("PWN\\u{1b}]0;owned\\u{7}\\u{1b}[2J"),
        "{note}"
    );
    // A NUL and an ESC in a number field, quoted by the error.
    let text = format!("{POSES}EDGE_SE2 0 1 1\u{0}\u{1b}[31m 0 0 {UNIT}\n");
    let e = g2o::read(&text).unwrap_err().to_string();
    assert!(!e.chars().any(g2o::needs_escape), "{e:?}");
    assert!(e.contains("'1\\u{0}\\u{1b}[31m'"), "{e}");
}

#[test]
fn a_file_over_the_size_limit_is_refused_with_its_size() {
    // A sparse file: 300 MiB long, no disk used, refused before reading.
    let path = temp_path("huge");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(300 << 20).unwrap();
    drop(f);
    let e = g2o::read_file(&path);
    let _ = std::fs::remove_file(&path);
    let e = e.unwrap_err();
    assert_eq!(
        e.kind,
        G2oErrorKind::FileTooLarge {
            size: Some(300 << 20),
            limit: g2o::MAX_FILE_BYTES
        }
    );
    assert_eq!(
        e.to_string(),
        "the file is 314572800 bytes; files over 268435456 bytes (256 MiB) are refused"
    );
}
