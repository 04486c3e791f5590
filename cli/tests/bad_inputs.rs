//! The README's bad-input table through the binary: `springs solve FILE` on
//! each bad file exits 1 (never a panic's 101) with one message naming the
//! file, the line when there is one, and what was wrong.

use std::io::Write;
use std::path::PathBuf;
use std::process::Command;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("springs-bad-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("a temp dir");
    d
}

fn solve(path: &PathBuf) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_springs"))
        .arg("solve")
        .arg(path)
        .output()
        .expect("the springs binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const POSES: &str = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 2 0 0\n";
const E01: &str = "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
const E12: &str = "EDGE_SE2 1 2 1 0 0 1 0 0 1 0 1\n";

fn expect_refusal(name: &str, text: &str, wants: &[&str]) {
    let path = dir().join(name);
    std::fs::write(&path, text).expect("a temp file");
    let (code, stdout, stderr) = solve(&path);
    assert_eq!(code, 1, "{name}: exit {code}\n{stdout}\n{stderr}");
    let first = stderr.lines().next().unwrap_or_default();
    assert!(
        first.starts_with("springs solve: ") && first.contains(name),
        "{name}: {stderr}"
    );
    for want in wants {
        assert!(first.contains(want), "{name}: wanted '{want}' in\n{stderr}");
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn non_finite_and_huge_measurements() {
    let nan = format!("{POSES}EDGE_SE2 0 1 nan 0 0 1 0 0 1 0 1\n");
    expect_refusal("nan.g2o", &nan, &["line 4", "'dx'", "not a finite number"]);
    let inf = format!("{POSES}EDGE_SE2 0 1 1 inf 0 1 0 0 1 0 1\n");
    expect_refusal("inf.g2o", &inf, &["line 4", "'dy'", "not a finite number"]);
    let huge = format!("{POSES}{E01}EDGE_SE2 1 2 1e300 0 0 1 0 0 1 0 1\n");
    expect_refusal("huge.g2o", &huge, &["line 5", "EDGE_SE2", "too large"]);
}

#[test]
fn zero_and_indefinite_information() {
    let zero = format!("{POSES}EDGE_SE2 0 1 1 0 0 0 0 0 0 0 0\n{E12}");
    expect_refusal("zero.g2o", &zero, &["line 4", "not positive definite"]);
    let indefinite = format!("{POSES}{E01}EDGE_SE2 1 2 1 0 0 1 5 0 1 0 1\n");
    expect_refusal(
        "indef.g2o",
        &indefinite,
        &["line 5", "not positive definite"],
    );
}

#[test]
fn duplicate_and_missing_vertices_and_an_empty_file() {
    let dup = format!("{POSES}VERTEX_SE2 1 5 5 0\n{E01}");
    expect_refusal(
        "dup.g2o",
        &dup,
        &["line 4", "vertex 1 is defined twice", "line 2"],
    );
    let missing = format!("{POSES}EDGE_SE2 0 7 1 0 0 1 0 0 1 0 1\n");
    expect_refusal(
        "missing.g2o",
        &missing,
        &["line 4", "vertex 7", "never defines"],
    );
    expect_refusal("empty.g2o", "", &["defines no vertices"]);
}

#[test]
fn a_disconnected_graph_names_the_loose_part_in_the_files_ids() {
    let text = format!(
        "{POSES}VERTEX_SE2 30 5 5 0\nVERTEX_SE2 40 6 5 0\n{E01}{E12}\
         EDGE_SE2 30 40 1 0 0 1 0 0 1 0 1\n"
    );
    expect_refusal("parts.g2o", &text, &["no prior", "vertex 30 in the file"]);
}

#[test]
fn a_file_with_no_prior_is_solved_after_anchoring_its_first_pose() {
    let path = dir().join("noprior.g2o");
    std::fs::write(&path, format!("{POSES}{E01}{E12}")).expect("a temp file");
    let (code, stdout, stderr) = solve(&path);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        format!("{stdout}{stderr}").contains("anchored the first pose (vertex 0)"),
        "{stdout}{stderr}"
    );
}

#[test]
fn a_100_mb_line_is_refused_with_its_length() {
    let path = dir().join("long.g2o");
    {
        let mut f = std::io::BufWriter::new(std::fs::File::create(&path).expect("a temp file"));
        f.write_all(b"VERTEX_SE2 0 0 0 0\n# ").expect("write");
        let chunk = vec![b'x'; 1 << 20];
        for _ in 0..100 {
            f.write_all(&chunk).expect("write");
        }
        f.write_all(b"\nVERTEX_SE2 1 1 0 0\n").expect("write");
    }
    let (code, _, stderr) = solve(&path);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains(
            "line 2: the line is 104857602 bytes long; lines over 1048576 bytes are refused"
        ),
        "{stderr}"
    );
}
