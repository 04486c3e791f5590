//! The `springs` binary end to end: exit codes and messages.

use std::process::Command;

fn springs(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_springs"))
        .args(args)
        .output()
        .expect("the springs binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn temp_file(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("springs-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

const SQUARE: &str = "\
VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1.1 0 1.5
VERTEX_SE2 2 1 0.9 3.1
VERTEX_SE2 3 0.1 1 -1.6
EDGE_SE2 0 1 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 1 2 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 2 3 1 0 1.5707963 100 0 0 100 0 400
EDGE_SE2 3 0 1 0 1.5707963 100 0 0 100 0 400
";

/// The number after `"key":` in the flat JSON `solve --json` prints.
fn json_number(json: &str, key: &str) -> f64 {
    let at = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("no {key} in {json}"));
    let rest = &json[at + key.len() + 3..];
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    rest[..end]
        .trim()
        .parse()
        .unwrap_or_else(|e| panic!("{key}: {e} in {json}"))
}

/// `(initial_cost, final_cost)` of `springs solve <path> --init file --json`
/// (from the file's own values: the default chordal start would already be
/// at the square's minimum).
fn costs(path: &str) -> (f64, f64) {
    let (code, stdout, stderr) = springs(&["solve", path, "--init", "file", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    (
        json_number(&stdout, "initial_cost"),
        json_number(&stdout, "final_cost"),
    )
}

#[test]
fn solve_lowers_j_and_writes_the_solution_back() {
    let path = temp_file("square-j.g2o", SQUARE);
    let out = temp_file("square-j-out.g2o", "");
    let (initial, fin) = costs(&path);
    // The square's guess is off by 0.1 m and 0.1 rad here and there, at
    // σ = 0.1 m and 0.05 rad: J starts in the tens.
    assert!(initial > 1.0, "J₀ = {initial}");
    assert!(fin < 1e-3 * initial, "J {initial} → {fin}");
    let (code, _, stderr) = springs(&["solve", &path, "--init", "file", "--out", &out]);
    assert_eq!(code, 0, "{stderr}");
    // The file written is the solution: solving it again starts where the
    // first solve ended, not where the input started.
    let (again, _) = costs(&out);
    assert!(
        (again - fin).abs() <= 1e-6 * initial,
        "the written file starts at J = {again}, the solve ended at {fin}"
    );
}

#[test]
fn solve_reports_and_writes_the_result() {
    let path = temp_file("square.g2o", SQUARE);
    let out = temp_file("square-out.g2o", "");
    let (code, stdout, stderr) = springs(&["solve", &path, "--out", &out]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("prior of σ = 1e-3"), "{stdout}");
    assert!(stdout.contains("J = "), "{stdout}");
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        written
            .lines()
            .filter(|l| l.starts_with("VERTEX_SE2"))
            .count(),
        4
    );
    let (code, stdout, _) = springs(&[
        "solve", &path, "--json", "--method", "gn", "--kernel", "huber:1",
    ]);
    assert_eq!(code, 0);
    assert!(
        stdout.starts_with('{') && stdout.contains("\"final_cost\":"),
        "{stdout}"
    );
}

#[test]
fn bad_input_exits_1_naming_file_and_line() {
    let path = temp_file(
        "bad.g2o",
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 abc 0 1\n",
    );
    let (code, _, stderr) = springs(&["solve", &path]);
    assert_eq!(code, 1);
    assert!(
        stderr.contains("bad.g2o") && stderr.contains("line 3"),
        "{stderr}"
    );
    let (code, _, stderr) = springs(&["solve", "/no/such/file.g2o"]);
    assert_eq!(code, 1);
    assert!(stderr.contains("/no/such/file.g2o"), "{stderr}");
}

#[test]
fn bad_arguments_exit_2() {
    for args in [
        vec!["solve"],
        vec!["solve", "x.g2o", "--kernel", "tukey"],
        vec!["solve", "x.g2o", "--method", "newton"],
        vec!["solve", "x.g2o", "--bogus"],
        vec!["frobnicate"],
        vec![],
    ] {
        let (code, _, stderr) = springs(&args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert!(!stderr.is_empty());
    }
    let (code, stdout, _) = springs(&["solve", "--help"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("--kernel"));
}

#[test]
fn order_prints_the_ordering_table() {
    let (code, stdout, stderr) = springs(&["order", "--preset", "hub"]);
    assert_eq!(code, 0, "{stderr}");
    let line = |name: &str| {
        stdout
            .lines()
            .find(|l| l.starts_with(name))
            .unwrap()
            .to_string()
    };
    assert!(
        line("landmarks-first").split_whitespace().nth(1) == Some("351"),
        "{stdout}"
    );
    assert!(
        line("poses-first").split_whitespace().nth(1) == Some("216"),
        "{stdout}"
    );
    let (code, stdout, _) = springs(&["order", "--preset", "loop", "--json"]);
    assert_eq!(code, 0);
    assert!(stdout.starts_with('[') && stdout.contains("\"nnz_l\""));
    let (code, _, stderr) = springs(&["order", "--preset", "moon"]);
    assert_eq!(code, 2, "{stderr}");
    let path = temp_file("order.g2o", SQUARE);
    let (code, stdout, _) = springs(&["order", &path]);
    assert_eq!(code, 0);
    assert!(stdout.contains("min-degree"));
}

#[test]
fn chapter_prints_every_number_beside_ours() {
    let (code, stdout, stderr) = springs(&["chapter"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("worked example: final J"), "{stdout}");
    // Only the ordering table's structural rows may still miss (issue 16
    // item 4's calibration; scenes/tests/chapter.rs lists the rows).
    for line in stdout.lines().filter(|l| l.contains("EXACT — MISMATCH")) {
        assert!(
            line.contains("nnz(L)") || line.contains("fill edges"),
            "{line}"
        );
    }
    let last = stdout.lines().last().unwrap_or_default();
    assert!(
        last.starts_with("exercise 5: Huber doubles at ")
            && last.contains(" m; GM fails from the bad start at ")
            && last.ends_with(" m"),
        "{last}"
    );
    let (code, stdout, _) = springs(&["chapter", "--json"]);
    assert_eq!(code, 0);
    assert!(stdout.starts_with('[') && stdout.contains("\"ratio\""));
}

#[test]
fn render_writes_a_png_of_every_figure() {
    for figure in ["smoother", "sparsity", "orderings", "kernels"] {
        let out = temp_file(&format!("{figure}.png"), "");
        let (code, stdout, stderr) = springs(&[
            "render", figure, "--out", &out, "--width", "400", "--height", "300", "--dpr", "1",
        ]);
        assert_eq!(code, 0, "{figure}: {stderr}");
        assert!(stdout.contains("400 × 300"), "{stdout}");
        let bytes = std::fs::read(&out).unwrap();
        assert!(bytes.starts_with(b"\x89PNG"), "{figure}");
    }
    let out = temp_file("x.png", "");
    let (code, _, _) = springs(&[
        "render",
        "sparsity",
        "--scene",
        "hub",
        "--ordering",
        "landmarks-first",
        "--out",
        &out,
    ]);
    assert_eq!(code, 0);
    assert_eq!(springs(&["render", "teapot", "--out", &out]).0, 2);
    assert_eq!(
        springs(&["render", "sparsity", "--scene", "moon", "--out", &out]).0,
        2
    );
    assert_eq!(springs(&["render", "kernels"]).0, 2);
    assert_eq!(
        springs(&["render", "kernels", "--out", &out, "--width", "99999"]).0,
        2
    );
}

/// `--theme dark` draws the dark palette: the corner pixel is its
/// background (the PNG is read back through the widgets' own tiny-skia).
#[test]
fn render_theme_dark_paints_the_dark_background() {
    use springs_widgets::canvas::{DARK, LIGHT};
    for (theme, ground) in [("dark", DARK.background), ("light", LIGHT.background)] {
        for figure in ["smoother", "kernels"] {
            let out = temp_file(&format!("{figure}-{theme}.png"), "");
            let (code, _, stderr) = springs(&[
                "render", figure, "--out", &out, "--width", "400", "--height", "300", "--dpr", "1",
                "--theme", theme,
            ]);
            assert_eq!(code, 0, "{figure} {theme}: {stderr}");
            let png = tiny_skia::Pixmap::load_png(&out).expect("a PNG");
            let corner = png.pixel(png.width() - 1, png.height() - 1).unwrap();
            let got = (corner.red(), corner.green(), corner.blue());
            assert_eq!(
                got,
                (ground.red(), ground.green(), ground.blue()),
                "{figure} {theme}"
            );
        }
    }
    let out = temp_file("sepia.png", "");
    let (code, _, stderr) = springs(&["render", "kernels", "--out", &out, "--theme", "sepia"]);
    assert_eq!(code, 2);
    assert!(stderr.contains("theme must be light or dark"), "{stderr}");
}

#[test]
fn scene_writes_a_g2o_file_that_solve_reads() {
    let out = temp_file("apartment.g2o", "");
    let (code, stdout, stderr) = springs(&["scene", "apartment", "--seed", "42", "--out", &out]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("55 poses, 12 landmarks, 232 edges"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        text.lines()
            .filter(|l| l.starts_with("EDGE_SE2_XY"))
            .count(),
        176
    );
    let (code, stdout, stderr) = springs(&["solve", &out]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        !stdout.contains("note: no FIX"),
        "the scene's own prior is kept: {stdout}"
    );
    assert_eq!(springs(&["scene", "moon", "--out", &out]).0, 2);
    assert_eq!(springs(&["scene", "apartment"]).0, 2);
}

/// `tests/datasets/NAME` in the repository.
fn dataset(name: &str) -> String {
    format!("{}/../tests/datasets/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_default_solve_escapes_mitbs_local_minimum_and_says_it_converged() {
    let mitb = dataset("MITb.g2o");
    let (code, out, err) = springs(&["solve", &mitb, "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"init\":\"chordal\""), "{out}");
    assert!(out.contains("\"method\":\"dogleg\""), "{out}");
    assert!(out.contains("\"converged\":true"), "{out}");
    let j = json_number(&out, "final_cost");
    assert!(j <= 262.663969, "J = {j}");

    // The chapter's LM from the file's values: the cap, said plainly.
    let (code, out, _) = springs(&["solve", &mitb, "--init", "file", "--method", "lm"]);
    assert_eq!(code, 0);
    let last = out
        .lines()
        .rev()
        .find(|l| l.contains("converged"))
        .unwrap_or("");
    assert!(
        last.starts_with("not converged: stopped on the cap of 100 trials"),
        "{out}"
    );
    let (code, _, err) = springs(&["solve", &mitb, "--init", "lago"]);
    assert_eq!(code, 2);
    assert!(err.contains("--init: unknown start 'lago'"), "{err}");
}

#[test]
fn certify_certifies_mitbs_default_map_and_refuses_its_gauss_newton_minimum() {
    let mitb = dataset("MITb.g2o");
    let (code, out, err) = springs(&["certify", &mitb]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("\ncertified:") || out.starts_with("certified:"),
        "{out}"
    );
    let (code, out, err) = springs(&["certify", &mitb, "--init", "file", "--method", "gn"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("not certified: a lower minimum may exist"),
        "{out}"
    );
}

#[test]
fn solve_certify_says_whether_the_map_is_the_global_optimum() {
    let mitb = dataset("MITb.g2o");
    let (code, out, err) = springs(&["solve", &mitb, "--certify"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\ncertified: no map has J below "), "{out}");
    let (code, out, err) = springs(&[
        "solve",
        &mitb,
        "--certify",
        "--init",
        "file",
        "--method",
        "gn",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("\nnot certified: a lower minimum may exist"),
        "{out}"
    );
    let (code, out, _) = springs(&["solve", &mitb, "--certify", "--json"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("\"certificate\":\"certified: no map has J below "),
        "{out}"
    );
}

#[test]
fn json_graphs_are_written_read_and_refused_like_g2o() {
    let as_json = temp_file("apartment.json", "");
    let as_g2o = temp_file("apartment.g2o", "");
    for out in [&as_json, &as_g2o] {
        let (code, stdout, stderr) = springs(&["scene", "apartment", "--out", out]);
        assert_eq!(code, 0, "{stderr}");
        assert!(stdout.contains("landmarks"), "{stdout}");
    }
    assert!(std::fs::read_to_string(&as_json)
        .unwrap()
        .starts_with("{\n  \"version\": 1,"));
    // The same graph: the same J, bit for bit, at the start and the end.
    let (j0, j1) = costs(&as_json);
    assert_eq!((j0.to_bits(), j1.to_bits()), {
        let (g0, g1) = costs(&as_g2o);
        (g0.to_bits(), g1.to_bits())
    });
    let (code, stdout, _) = springs(&["order", &as_json, "--json"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("\"nnz_l\""), "{stdout}");
    // --out RESULT.json: the solved estimate, read back at the solve's J.
    let result = temp_file("apartment-solved.json", "");
    let (code, _, stderr) = springs(&["solve", &as_g2o, "--init", "file", "--out", &result]);
    assert_eq!(code, 0, "{stderr}");
    let (again, _) = costs(&result);
    assert!((again - j1).abs() <= 1e-9 * j1, "{again} vs {j1}");
    // Bad JSON: exit 1, the file and where in it.
    let text = std::fs::read_to_string(&as_json).unwrap();
    let cases = [
        (text.replacen("]]}", "]]", 1), "line "),
        (
            text.replacen("\"information\":[[", "\"information\":[[-", 1),
            ": factors[0].information: not positive definite",
        ),
        (
            text.replacen("\"theta\"", "\"heading\"", 1),
            "unknown field `heading`",
        ),
    ];
    for (bad, expected) in cases {
        assert_ne!(bad, text, "{expected}");
        let path = temp_file("bad.json", &bad);
        let (code, _, stderr) = springs(&["solve", &path]);
        assert_eq!(code, 1, "{stderr}");
        assert!(stderr.contains("bad.json: "), "{stderr}");
        assert!(stderr.contains(expected), "{stderr}\nexpected {expected}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
}
