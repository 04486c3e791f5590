//! Beyond the chapter: the incremental smoother's drive.

use springs_widgets::incremental::IncrementalFigure;
use tiny_skia::Pixmap;

use super::Case;

pub const CASES: &[Case] = &[
    Case::new("incremental/start", || at_step(0, 960, 480, 1.0)),
    Case::new("incremental/mid_drive", || at_step(30, 960, 480, 1.0)),
    Case::new("incremental/loop_closed_dpr2", || {
        at_step(55, 1920, 960, 2.0)
    }),
    Case::new("incremental/narrow", || at_step(55, 420, 760, 1.0)),
];

/// `steps` poses in, each with made-up times (the page measures real ones:
/// a golden must not depend on a clock).
fn at_step(steps: usize, w: u32, h: u32, dpr: f64) -> Pixmap {
    let mut fig = IncrementalFigure::apartment().expect("the Apartment drives");
    for k in 0..steps {
        fig.step().expect("a step");
        let t = 0.05 + 0.002 * k as f64;
        fig.record_times(t, 0.3 + 0.01 * k as f64).expect("times");
    }
    fig.render(w, h, dpr).expect("a valid canvas")
}
