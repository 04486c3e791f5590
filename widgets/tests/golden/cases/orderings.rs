//! w15.3: the ordering comparer on the hub and the loop, the
//! size sweep complete, times fixed (the live ones are the caller's), and
//! the agreement fixed at what a solve gives on x86-64: its last bits
//! depend on the CPU's FMA and SIMD paths in faer, the pixels must not
//! (`tests/orderings.rs` checks the solve itself).

use springs_widgets::canvas::Theme;
use springs_widgets::orderings::{render_orderings, Agreement, OrderingsView, Problem};
use springs_widgets::sparsity::Preset;
use tiny_skia::Pixmap;

use super::Case;

pub const CASES: &[Case] = &[
    Case::new("orderings/hub", hub),
    Case::new("orderings/loop_dpr2", loop_dpr2),
    Case::new("orderings/loop_narrow_in_progress", loop_narrow_in_progress),
    Case::new("orderings/loop_dark", || {
        let mut s = state(Preset::Loop, [0.0069, 0.0152, 0.0150, 0.0068], 1.8e-15);
        s.set_theme(Theme::Dark);
        render_orderings(&s, 960, 420, 1.0)
    }),
];

fn state(preset: Preset, times: [f64; 4], max_diff: f64) -> OrderingsView {
    let mut s = OrderingsView::new(Problem::Preset(preset)).unwrap();
    s.complete_series().unwrap();
    s.set_agreement(Agreement {
        max_diff,
        solved: vec![true; 4],
        iterations: vec![6; 4],
    });
    s.set_times(&times);
    s
}

fn hub() -> Pixmap {
    let s = state(Preset::Hub, [0.0021, 0.0021, 0.0022, 0.0036], 4.4e-16);
    render_orderings(&s, 960, 420, 1.0)
}

fn loop_dpr2() -> Pixmap {
    let s = state(Preset::Loop, [0.0069, 0.0152, 0.0150, 0.0068], 1.8e-15);
    render_orderings(&s, 1920, 840, 2.0)
}

/// Phone width, the sweep half done and nothing timed yet.
fn loop_narrow_in_progress() -> Pixmap {
    let mut s = OrderingsView::new(Problem::Preset(Preset::Loop)).unwrap();
    for _ in 0..3 {
        s.advance_series().unwrap();
    }
    render_orderings(&s, 420, 640, 1.0)
}
