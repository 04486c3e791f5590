//! w15.1: the loop-closure smoother, on the hand-built demo states.

use springs_widgets::canvas::Theme;
use springs_widgets::smoother::{demo, render_smoother, SmootherView};

use super::Case;

pub const CASES: &[Case] = &[
    // 12 poses, 3 landmarks, one false closure, ellipses on.
    Case::new("smoother/small_loop_dpr1", || {
        render_smoother(&demo::small_loop(), 720, 440, 1.0)
    }),
    // The same figure at twice the resolution.
    Case::new("smoother/small_loop_dpr2", || {
        render_smoother(&demo::small_loop(), 1440, 880, 2.0)
    }),
    // Phone width: the panel becomes a strip under the map; a hovered
    // odometry spring is highlighted and named; ellipses off.
    Case::new("smoother/narrow_hover", || {
        render_smoother(&demo::narrow_hover(), 360, 420, 1.0)
    }),
    // Under a redescending kernel the false closure is drawn faded, with
    // its weight in the callout.
    Case::new("smoother/robust_faded", || {
        render_smoother(&demo::robust_ending(), 720, 440, 1.0)
    }),
    // The dark palette: the same demo, ellipses, false closure and inset.
    Case::new("smoother/small_loop_dark", || {
        render_smoother(&dark(demo::small_loop()), 720, 440, 1.0)
    }),
    Case::new("smoother/narrow_hover_dark_dpr2", || {
        render_smoother(&dark(demo::narrow_hover()), 720, 840, 2.0)
    }),
    Case::new("smoother/robust_faded_dark", || {
        render_smoother(&dark(demo::robust_ending()), 720, 440, 1.0)
    }),
];

fn dark(view: SmootherView) -> SmootherView {
    SmootherView {
        theme: Theme::Dark,
        ..view
    }
}
