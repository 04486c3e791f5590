//! `springs incremental`: the drive's report, and its final J against the
//! batch solve of the same file.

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

fn temp_path(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("springs-incremental-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

/// The number after `"field":` in a flat JSON object.
fn field(json: &str, name: &str) -> f64 {
    let key = format!("\"{name}\":");
    let at = json
        .find(&key)
        .unwrap_or_else(|| panic!("{name} in {json}"))
        + key.len();
    let end = json[at..]
        .find([',', '}'])
        .map(|e| at + e)
        .unwrap_or(json.len());
    json[at..end]
        .parse()
        .unwrap_or_else(|_| panic!("{name} in {json}"))
}

#[test]
fn the_apartment_driven_pose_by_pose_ends_at_the_batch_minimum() {
    // The Apartment has landmarks: they enter with their first sighting.
    let path = temp_path("apartment.g2o");
    let (code, _, stderr) = springs(&["scene", "apartment", "--out", &path]);
    assert_eq!(code, 0, "{stderr}");
    let (code, batch, stderr) = springs(&["solve", &path, "--method", "gn", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let best = field(&batch, "final_cost");

    let (code, drive, stderr) = springs(&["incremental", &path, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(field(&drive, "steps"), 55.0, "{drive}");
    // At the end of the drive, no relinearization of everything: the best
    // estimate, at or below the estimate the wildfire left. (The Apartment
    // ends on its loop closure, one update before convergence: M3500 below
    // is the test of issue 20's tolerance.)
    let j = field(&drive, "final_cost");
    assert_eq!(j, field(&drive, "best_cost"));
    assert!(j <= field(&drive, "drive_cost") + 1e-9, "{drive}");
    assert!(
        j >= best - 1e-9 && j <= best * 1.001,
        "J {j} against batch {best}"
    );
    // One Gauss–Newton step from where the thresholds left the drive.
    let j = field(&drive, "relinearized_cost");
    assert!(
        (j - best).abs() <= 1e-5 * best,
        "J {j} against batch {best}"
    );
    assert!(field(&drive, "drive_cost") >= j - 1e-9);
    for name in ["total_ms", "p99_ms", "max_ms"] {
        assert!(field(&drive, name) >= 0.0, "{name}");
    }
    assert!(field(&drive, "p99_ms") <= field(&drive, "max_ms"));

    // Thresholds 0: every step is a Gauss–Newton step of the graph so far,
    // so after the closing step and the final one J is nearer still.
    let exact = ["--threshold", "0", "--skip", "1", "--wildfire", "0"];
    let (code, drive, _) =
        springs(&[&["incremental", path.as_str(), "--json"][..], &exact].concat());
    assert_eq!(code, 0);
    let j = field(&drive, "relinearized_cost");
    assert!(
        (j - best).abs() <= 1e-7 * best,
        "J {j} against batch {best}"
    );
    let (code, text, _) = springs(&["incremental", &path]);
    assert_eq!(code, 0);
    assert!(
        text.contains("55 steps") && text.contains("final J"),
        "{text}"
    );
}

#[test]
fn m3500_driven_with_the_defaults_ends_within_1e_3_of_the_batch_minimum() {
    // Issue 20's done-when: J at the end of the drive, with no final
    // relinearization of everything, within 1e-3 of the batch minimum
    // (Gauss–Newton from the file's values, 68.9574391).
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/datasets/M3500.g2o");
    let (code, batch, stderr) =
        springs(&["solve", path, "--init", "file", "--method", "gn", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let best = field(&batch, "final_cost");
    assert!((best - 68.9574391).abs() < 1e-6, "batch minimum {best}");
    let (code, drive, stderr) = springs(&["incremental", path, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(field(&drive, "steps"), 3500.0);
    let j = field(&drive, "final_cost");
    assert!((j - best).abs() <= 1e-3, "J {j} against batch {best}");
    // GTSAM's parameters leave the drive further off (BENCHMARKS.md).
    let (code, gtsam_like, _) = springs(&[
        "incremental",
        path,
        "--threshold",
        "0.1",
        "--skip",
        "10",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert!(
        field(&gtsam_like, "final_cost") - best > 1e-3,
        "{gtsam_like}"
    );
}

#[test]
fn bad_arguments_and_files_are_refused() {
    let (code, _, stderr) = springs(&["incremental", "x.g2o", "--skip", "0"]);
    assert_eq!(code, 2, "{stderr}");
    let (code, _, stderr) = springs(&["incremental", "/no/such/file.g2o"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("/no/such/file.g2o"), "{stderr}");
    let (code, _, _) = springs(&["incremental"]);
    assert_eq!(code, 2);
}
