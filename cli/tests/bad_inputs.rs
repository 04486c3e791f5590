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
fn a_100_mb_line_is_refused_at_the_limit() {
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
        stderr.contains("line 2: the line is longer than 1048576 bytes"),
        "{stderr}"
    );
}

/// `springs ARGS…`, killed (and the test failed) if it has not finished
/// after `seconds`: a hang must fail the test, not stall the suite.
fn springs_within(args: &[&str], seconds: u64) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_springs"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the springs binary runs");
    let started = std::time::Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if started.elapsed().as_secs() >= seconds {
            let _ = child.kill();
            panic!("springs {args:?} still running after {seconds} s");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let out = child.wait_with_output().expect("output");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_byte_order_mark_loses_no_edge() {
    let path = dir().join("bom.g2o");
    let text = format!("\u{feff}{E01}{POSES}{E12}EDGE_PRIOR_SE2 0 0 0 0 1 0 0 1 0 1\n");
    std::fs::write(&path, &text).unwrap();
    let out = dir().join("bom-out.g2o");
    let p = path.to_str().unwrap();
    let (code, stdout, stderr) =
        springs_within(&["solve", p, "--json", "--out", out.to_str().unwrap()], 60);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("\"factors\":3,"), "{stdout}");
    assert!(!stdout.contains("skipped"), "{stdout}");
    // The result keeps the mark, and its edge.
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(written.starts_with(&format!("\u{feff}{E01}")), "{written}");
}

#[cfg(unix)]
#[test]
fn an_endless_line_is_refused_at_once() {
    let (code, _, stderr) = springs_within(&["solve", "/dev/zero"], 20);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("/dev/zero: line 1: the line is longer than 1048576 bytes"),
        "{stderr}"
    );
}

#[test]
fn a_file_over_256_mib_is_refused_with_its_size() {
    let path = dir().join("huge.g2o");
    std::fs::File::create(&path)
        .unwrap()
        .set_len(300 << 20)
        .unwrap();
    let (code, _, stderr) = springs_within(&["solve", path.to_str().unwrap()], 20);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains(
            "the file is 314572800 bytes; files over 268435456 bytes (256 MiB) are refused"
        ),
        "{stderr}"
    );
}

/// 20,000 poses in a chain, each also measured from pose 0, the hub: under
/// the chronological order the hub goes first and L is dense (60,000
/// unknowns, nnz(L) = 1.8·10⁹).
fn hub_file() -> PathBuf {
    let path = dir().join("hub20000.g2o");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    for i in 0..20_000 {
        writeln!(f, "VERTEX_SE2 {i} {} 0 0", i as f64 * 0.1).unwrap();
    }
    for i in 1..20_000 {
        writeln!(f, "EDGE_SE2 {} {i} 0.1 0 0 100 0 0 100 0 100", i - 1).unwrap();
    }
    for i in 2..20_000 {
        let dx = i as f64 * 0.1;
        writeln!(f, "EDGE_SE2 0 {i} {dx} 0 0 10 0 0 10 0 10").unwrap();
    }
    f.flush().unwrap();
    path
}

#[test]
fn a_solve_over_the_memory_budget_is_refused_with_its_estimate() {
    let path = hub_file();
    let p = path.to_str().unwrap();
    let (code, stdout, stderr) = springs_within(
        &[
            "solve",
            p,
            "--ordering",
            "chronological",
            "--memory-limit",
            "4G",
        ],
        60,
    );
    assert_eq!(code, 1, "{stdout}{stderr}");
    for want in [
        "the solve would take about 16.4 GiB",
        "nnz(L) = 1800030000 under the chronological ordering",
        "over the memory budget of 4.0 GiB (4294967296 bytes); refused before factorizing",
        "The amd ordering would fit",
        "hint: run with --ordering amd",
    ] {
        assert!(stderr.contains(want), "wanted '{want}' in\n{stderr}");
    }
    // Nothing fits in 1 MiB.
    let (code, _, stderr) = springs_within(&["solve", p, "--memory-limit", "1M"], 60);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("No ordering fits"), "{stderr}");
    let _ = std::fs::remove_file(&path);
}

#[test]
fn every_numeric_option_refuses_nan_and_infinities_by_name() {
    let path = dir().join("nan-options.g2o");
    std::fs::write(&path, format!("{POSES}{E01}{E12}")).unwrap();
    let p = path.to_str().unwrap();
    let png = dir().join("nan.png");
    let png = png.to_str().unwrap();
    let g2o = dir().join("nan-scene.g2o");
    let g2o = g2o.to_str().unwrap();
    for bad in ["nan", "NaN", "inf", "-inf"] {
        let kernel = format!("huber:{bad}");
        let cases: Vec<(Vec<&str>, &str)> = vec![
            (vec!["solve", p, "--lambda0", bad], "--lambda0"),
            (vec!["solve", p, "--tolerance", bad], "--tolerance"),
            (
                vec!["solve", p, "--max-iterations", bad],
                "--max-iterations",
            ),
            (vec!["solve", p, "--memory-limit", bad], "--memory-limit"),
            // Refused before the file is read (it does not exist).
            (
                vec!["solve", "no-such-file.g2o", "--memory-limit", bad],
                "--memory-limit",
            ),
            (vec!["solve", p, "--kernel", &kernel], "--kernel"),
            (
                vec!["render", "kernels", "--out", png, "--dpr", bad],
                "--dpr",
            ),
            (
                vec!["render", "kernels", "--out", png, "--width", bad],
                "--width",
            ),
            (
                vec!["render", "kernels", "--out", png, "--height", bad],
                "--height",
            ),
            (
                vec!["render", "smoother", "--out", png, "--seed", bad],
                "--seed",
            ),
            (vec!["order", p, "--seed", bad], "--seed"),
            (vec!["scene", "loop", "--out", g2o, "--seed", bad], "--seed"),
        ];
        for (args, name) in cases {
            let (code, _, stderr) = springs_within(&args, 60);
            assert_eq!(code, 2, "{args:?}: {stderr}");
            let first = stderr.lines().next().unwrap_or_default();
            assert!(first.contains(name), "{args:?}: {stderr}");
        }
    }
}

#[test]
fn out_refuses_its_input_and_keeps_comments_and_unknown_lines() {
    let path = dir().join("keep.g2o");
    let text = format!(
        "# my robot, my comments\n{POSES}\nUNKNOWN_TAG 1 2 3 # kept\n{E01}{E12}# the end\n"
    );
    std::fs::write(&path, &text).unwrap();
    let p = path.to_str().unwrap();
    // The input itself: refused (exit 2), the file untouched.
    let (code, _, stderr) = springs_within(&["solve", p, "--out", p], 60);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("is the input file"), "{stderr}");
    assert!(stderr.contains("--force"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    // With --force: rewritten in place, only vertex lines changed.
    let (code, _, stderr) = springs_within(&["solve", p, "--out", p, "--force"], 60);
    assert_eq!(code, 0, "{stderr}");
    let written = std::fs::read_to_string(&path).unwrap();
    let (old, new): (Vec<&str>, Vec<&str>) = (text.lines().collect(), written.lines().collect());
    assert_eq!(old.len(), new.len(), "{written}");
    for (a, b) in old.iter().zip(&new) {
        if a.starts_with("VERTEX_SE2") {
            assert!(b.starts_with("VERTEX_SE2"), "{b}");
        } else {
            assert_eq!(a, b);
        }
    }
    // No temporary file is left beside it.
    let leftovers: Vec<_> = std::fs::read_dir(dir())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn control_characters_from_a_file_are_never_echoed_raw() {
    let path = dir().join("escapes.g2o");
    let tag = "PWN\u{1b}]0;owned\u{7}\u{1b}[2J\u{0}";
    std::fs::write(&path, format!("{POSES}{tag} 1\n{E01}{E12}")).unwrap();
    let p = path.to_str().unwrap();
    for json in [false, true] {
        let args: &[&str] = if json {
            &["solve", p, "--json"]
        } else {
            &["solve", p]
        };
        let (code, stdout, stderr) = springs_within(args, 60);
        assert_eq!(code, 0, "{stderr}");
        let raw = |s: &str| {
            s.chars()
                .any(|c| c == '\u{1b}' || c == '\0' || c == '\u{7}')
        };
        assert!(!raw(&stdout) && !raw(&stderr), "{stdout:?}");
        // Shown escaped (in JSON the escape's backslash is itself escaped).
        let shown = if json { "PWN\\\\u{1b}" } else { "PWN\\u{1b}" };
        assert!(stdout.contains(shown), "{stdout}");
    }
    // And in an error: a NUL and an ESC inside a number.
    let bad = format!("{POSES}EDGE_SE2 0 1 1\u{0}\u{1b}[31m 0 0 1 0 0 1 0 1\n");
    std::fs::write(&path, bad).unwrap();
    let (code, _, stderr) = springs_within(&["solve", p], 60);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        !stderr.contains('\u{1b}') && !stderr.contains('\0'),
        "{stderr:?}"
    );
    assert!(stderr.contains("'1\\u{0}\\u{1b}[31m'"), "{stderr}");
}
