//! Golden-image tests: every figure's PNGs under `tests/images/`, one test
//! per figure over its cases (`cases/`). See `harness.rs` for the failure
//! output.
//!
//! ```text
//! cargo test -p springs-widgets --test golden                  # compare
//! SPRINGS_BLESS=1 cargo test -p springs-widgets --test golden  # rewrite every golden
//! ```

mod cases;
mod harness;

use cases::Case;

fn check(cases: &[Case]) {
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|c| harness::check(c.name, &(c.draw)()).err())
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn canvas() {
    check(cases::canvas::CASES);
}

#[test]
fn smoother() {
    check(cases::smoother::CASES);
}

#[test]
fn sparsity() {
    check(cases::sparsity::CASES);
}

#[test]
fn orderings() {
    check(cases::orderings::CASES);
}

#[test]
fn kernels() {
    check(cases::kernels::CASES);
}

/// Every PNG under `tests/images/` is a case (so blessing rewrites them
/// all and none goes stale), and every case's name is unique.
#[test]
fn every_golden_png_is_a_case() {
    let mut names: Vec<&str> = cases::all().map(|c| c.name).collect();
    let count = names.len();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), count, "two cases share a name");
    let mut pngs = harness::golden_names();
    pngs.sort_unstable();
    assert_eq!(pngs, names, "tests/images/ and the cases differ");
}

#[test]
fn incremental() {
    check(cases::incremental::CASES);
}
