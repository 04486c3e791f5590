use super::*;

fn figure() -> SmootherFigure {
    SmootherFigure::apartment().expect("the book's scene builds")
}

// The chapter's numbers (0.197 m clean, ≥ 3× with the lie, Geman–McClure
// within 10 %) are the scenes' calibration, pinned by springs-scenes and
// by the browser test; here only the plumbing's direction is checked.
#[test]
fn clean_solve_converges() {
    let s = figure();
    let r = s.readouts();
    assert!(r.rmse.is_finite() && r.rmse < 1.0, "rmse {}", r.rmse);
    assert!(r.iterations > 0 && s.done());
    assert_eq!(r.false_weight, None);
    assert!(s.status().starts_with("converged"), "{}", s.status());
}

#[test]
fn inject_hurts_and_a_robust_kernel_heals() {
    let mut s = figure();
    let clean = s.readouts().rmse;
    s.try_set_inject(true).unwrap();
    let l2 = s.readouts().rmse;
    assert!(l2 > clean, "clean {clean}, injected {l2}");
    assert_eq!(s.readouts().false_weight, Some(1.0));
    s.try_set_kernel("gm").unwrap();
    let gm = s.readouts().rmse;
    assert!(
        (gm - clean).abs() < (l2 - clean).abs(),
        "clean {clean}, l2 {l2}, gm {gm}"
    );
    assert!(s.readouts().false_weight.unwrap() < 1e-2);
    s.try_set_inject(false).unwrap();
    assert_eq!(s.readouts().false_sigma, None);
    assert!((s.readouts().rmse - clean).abs() < 0.05);
}

#[test]
fn bad_input_is_refused_with_a_message() {
    let mut s = figure();
    let e = s.try_set_lie(12.0).unwrap_err();
    assert_eq!(e.to_string(), "lie must be between 0 and 5 m, got 12");
    assert!(s.try_set_lie(f64::NAN).is_err());
    assert!(s
        .try_set_kernel("tukey")
        .unwrap_err()
        .to_string()
        .contains("tukey"));
    assert!(s.try_set_kernel_param(0.0).is_err());
    assert!(s.try_set_init("good").is_err());
    assert!(s.render(0, 10, 1.0).is_err());
    assert!(s.render(10, 10, f64::INFINITY).is_err());
    assert!(SmootherFigure::try_new("office", 42.0).is_err());
    assert!(SmootherFigure::try_new("apartment", -1.0).is_err());
    assert!(SmootherFigure::try_new("apartment", 1.5).is_err());
    // A refused value leaves the figure as it was.
    assert_eq!(*s.settings(), Settings::default());
}

#[test]
fn reset_and_step_replay_the_solve() {
    let mut s = figure();
    let end = *s.readouts();
    s.try_reset().unwrap();
    assert_eq!(s.readouts().iterations, 0);
    assert!(s.readouts().rmse > end.rmse);
    let mut n = 0;
    while s.try_step().unwrap() {
        n += 1;
    }
    assert_eq!(n, end.iterations);
    assert_eq!(*s.readouts(), end);
}

#[test]
fn render_and_hover_name_a_spring() {
    let mut s = figure();
    s.try_set_inject(true).unwrap();
    let pixmap = s.render(600, 300, 2.0).unwrap();
    assert_eq!(pixmap.data().len(), 600 * 300 * 4);
    assert!(pixmap
        .pixels()
        .iter()
        .any(|p| p.red() != 255 || p.green() != 255));
    let first = s.focus_spring(1).unwrap();
    assert!(first.starts_with("false loop closure"), "{first}");
    assert!(s.focus_spring(-1).is_some());
    s.set_ellipses(true);
    s.render(300, 150, 1.0).unwrap();
    assert!(s.hover(-100.0, -100.0).is_none());
    assert!(s.worst().contains("false loop closure"));
}
