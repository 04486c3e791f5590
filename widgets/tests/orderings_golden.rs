//! w15.3 golden PNGs: the ordering comparer on the hub and the loop, the
//! size sweep complete, times fixed (the live ones are the caller's), and
//! the agreement fixed at what a solve gives on x86-64: its last bits
//! depend on the CPU's FMA and SIMD paths in faer, the pixels must not
//! (`tests/orderings.rs` checks the solve itself).
//! `SPRINGS_BLESS=1` rewrites them (see `golden/harness.rs`).

#[path = "golden/harness.rs"]
mod harness;

use harness::check;
use springs_widgets::orderings::{render_orderings, Agreement, OrderingsState, Problem};
use springs_widgets::sparsity::Preset;

fn state(preset: Preset, times: [f64; 4], max_diff: f64) -> OrderingsState {
    let mut s = OrderingsState::new(Problem::Preset(preset)).unwrap();
    s.complete_series().unwrap();
    s.set_agreement(Agreement {
        max_diff,
        solved: vec![true; 4],
        iterations: vec![6; 4],
    });
    s.set_times(&times);
    s
}

#[test]
fn hub() {
    let s = state(Preset::Hub, [0.0021, 0.0021, 0.0022, 0.0036], 4.4e-16);
    check("orderings/hub", &render_orderings(&s, 960, 420, 1.0));
}

#[test]
fn loop_dpr2() {
    let s = state(Preset::Loop, [0.0069, 0.0152, 0.0150, 0.0068], 1.8e-15);
    check("orderings/loop_dpr2", &render_orderings(&s, 1920, 840, 2.0));
}

/// Phone width, the sweep half done and nothing timed yet.
#[test]
fn loop_narrow_in_progress() {
    let mut s = OrderingsState::new(Problem::Preset(Preset::Loop)).unwrap();
    for _ in 0..3 {
        s.advance_series().unwrap();
    }
    check(
        "orderings/loop_narrow_in_progress",
        &render_orderings(&s, 420, 640, 1.0),
    );
}
