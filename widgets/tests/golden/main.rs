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

/// w15.1's cached frames are its full renders, pixel for pixel, over a
/// drag of the lie slider with the false closure in, a hover, the
/// ellipses, a theme switch and resizes — every change that keeps or
/// redraws the cached layer.
#[test]
fn cached_frames_equal_full_renders() {
    use springs_widgets::canvas::Theme;
    use springs_widgets::smoother::{
        render_smoother, SmootherFigure, SmootherFrames, SmootherView,
    };
    let mut figure = SmootherFigure::try_new("apartment", 42.0).expect("the Apartment");
    figure.try_set_inject(true).expect("inject");
    let mut frames = SmootherFrames::default();
    let mut checked = 0;
    let mut frame = |view: SmootherView, w: u32, h: u32, dpr: f32, what: &str| {
        let cached = frames.render(&view, w, h, dpr);
        let full = render_smoother(&view, w, h, dpr);
        assert!(
            cached == full,
            "{what}: the cached frame differs from the full render"
        );
        checked += 1;
    };
    let view = |f: &SmootherFigure| f.view().expect("a view");
    for lie in [0.0, 0.8, 1.6, 2.9, 5.0] {
        figure.try_set_lie(lie).expect("lie");
        frame(view(&figure), 958, 457, 1.0, &format!("lie {lie}"));
    }
    let hovered = SmootherView {
        hovered: Some(7),
        ..view(&figure)
    };
    frame(hovered, 958, 457, 1.0, "hovered");
    figure.set_ellipses(true);
    frame(view(&figure), 958, 457, 1.0, "ellipses");
    figure.set_theme(Theme::Dark);
    frame(view(&figure), 958, 457, 1.0, "dark");
    frame(view(&figure), 1916, 914, 2.0, "dpr 2");
    frame(view(&figure), 390, 600, 1.5, "narrow");
    figure.try_set_lie(0.4).expect("lie");
    frame(view(&figure), 390, 600, 1.5, "narrow, lie 0.4");
    assert_eq!(checked, 11);
}

/// Every label every figure draws, in every case, is at least
/// [`MIN_TEXT_PX`] CSS pixels (the primitives' own cases under `canvas/`
/// aside: they test the text drawing itself).
#[test]
fn no_figure_text_is_below_12_css_px() {
    use springs_widgets::canvas::{smallest_text_drawn, MIN_TEXT_PX};
    let mut drew_text = 0;
    let small: Vec<String> = cases::all()
        .filter(|c| !c.name.starts_with("canvas/"))
        .filter_map(|c| {
            let (_, smallest) = smallest_text_drawn(c.draw);
            drew_text += usize::from(smallest.is_some());
            smallest
                .filter(|&s| s < MIN_TEXT_PX)
                .map(|s| format!("{}: a label at {s} CSS px", c.name))
        })
        .collect();
    assert!(drew_text > 20, "only {drew_text} cases drew text");
    assert!(small.is_empty(), "{}", small.join("\n"));
}

#[test]
fn incremental() {
    check(cases::incremental::CASES);
}
