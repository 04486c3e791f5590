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
    // GM's own clean map: the lie moved it by less than 10 %.
    let gm_clean = s.readouts().rmse;
    assert!((gm - gm_clean).abs() < 0.1 * gm_clean, "{gm} vs {gm_clean}");
}

/// The chapter's claim at its 1.6 m lie (kernel on every factor, bad start
/// relocalized through the lie): convex Huber lands on one map from both
/// starts; Geman–McClure keeps the lie from the bad start, with many
/// springs switched off.
#[test]
fn huber_ignores_the_start_and_geman_mcclure_does_not() {
    let mut s = figure();
    s.try_set_kernel("gm").unwrap();
    let gm_clean = s.readouts().rmse;
    s.try_set_inject(true).unwrap();
    let bad = *s.bad_row().unwrap();
    assert!(bad.rmse >= 2.0 * gm_clean, "{} vs {gm_clean}", bad.rmse);
    assert!(bad.switched_off > s.readouts().switched_off + 20, "{bad:?}");
    assert_eq!(bad.text("switched-off"), Some(bad.switched_off.to_string()));
    s.try_set_kernel("huber").unwrap();
    let (a, b) = (s.readouts().rmse, s.bad_row().unwrap().rmse);
    assert!((a - b).abs() < 0.01 * a, "{a} vs {b}");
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

/// Measured natively by `scenes/examples/robustness.rs` (seed 42, 1.6 m lie,
/// parameter 1, RMSE in m, clean / odometry start / bad start): L2 0.203 /
/// 0.711 / 0.711, DCS 0.173 / 0.173 / 0.173, GNC-GM 0.221 / 0.221 / 0.221.
#[test]
fn dcs_and_gnc_gm_heal_the_false_closure_from_either_start() {
    let mut s = figure();
    let l2_clean = s.readouts().rmse;
    s.try_set_inject(true).unwrap();
    assert!(s.readouts().rmse > 3.0 * l2_clean);
    for kernel in ["dcs", "gnc-gm"] {
        s.try_set_inject(false).unwrap();
        s.try_set_kernel(kernel).unwrap();
        let clean = s.readouts().rmse;
        s.try_set_inject(true).unwrap();
        let bad = *s.bad_row().expect("a setting change solves both rows");
        for (row, r) in [("odometry", *s.readouts()), ("bad", bad)] {
            assert!(
                (r.rmse - clean).abs() <= 0.1 * clean,
                "{kernel} from {row}: rmse {} vs clean {clean}",
                r.rmse
            );
            let w = r.false_weight.unwrap();
            assert!(w < 1e-4, "{kernel} from {row}: false closure weight {w}");
        }
        assert!(s.done(), "{kernel}: {}", s.status());
    }
    assert!(
        s.status()
            .starts_with("GNC converged: μ reached its final value"),
        "{}",
        s.status()
    );
}

#[test]
fn gnc_replays_stage_by_stage_from_least_squares_to_geman_mcclure() {
    let mut s = figure();
    s.try_set_inject(true).unwrap();
    let l2 = s.readouts().rmse;
    s.try_set_kernel("gnc-gm").unwrap();
    let end = *s.readouts();
    assert!(s.steps_are_stages());
    s.try_reset().unwrap();
    assert_eq!(s.readouts().iterations, 0);
    assert!(!s.done());
    assert_eq!(s.status(), "at the start, before GNC's least-squares stage");
    // Stage 0 is least squares: the L2 solution, the false closure at full weight.
    assert!(s.try_step().unwrap());
    assert!(
        (s.readouts().rmse - l2).abs() < 1e-6,
        "{} vs {l2}",
        s.readouts().rmse
    );
    assert_eq!(s.readouts().false_weight, Some(1.0));
    assert!(s.status().contains("least squares"), "{}", s.status());
    // Then the surrogates, each down-weighting the false closure further.
    let mut weight = 1.0;
    let mut stages = 1;
    while s.try_step().unwrap() {
        stages += 1;
        let w = s.readouts().false_weight.unwrap();
        assert!(
            w <= weight * (1.0 + 1e-9),
            "stage {stages}: weight {w} after {weight}"
        );
        weight = w;
    }
    assert!(stages > 3, "only {stages} stages");
    assert!(
        s.status().contains(&format!("after {stages} stages")),
        "{}",
        s.status()
    );
    assert_eq!(*s.readouts(), end);
    // The inset plots every LM trial of every stage.
    let view = s.view().unwrap();
    assert_eq!(view.trials.len(), end.iterations);
    assert!(!s.try_step().unwrap());
}

#[test]
fn the_kernel_menu_names_every_back_end() {
    let mut s = figure();
    let e = s.try_set_kernel("tukey").unwrap_err();
    assert_eq!(
        e.to_string(),
        "kernel must be one of l2, huber, cauchy, gm, dcs, gnc-gm, got 'tukey'"
    );
    // gnc-tls exists in the solver but is not on w15.1's menu.
    assert!(s.try_set_kernel("gnc-tls").is_err());
    s.try_set_kernel("dcs").unwrap();
    assert!(!s.steps_are_stages());
    s.try_set_inject(true).unwrap();
    let hint = s.focus_spring(1).unwrap();
    assert!(hint.contains(", weight "), "{hint}");
}

/// Reusing a kept workspace must not show in the result: the same settings
/// reached through a detour of earlier solves (whose workspaces the later
/// ones take) give bit-identical estimates and readouts to a fresh figure.
#[test]
fn a_reused_workspace_gives_the_fresh_solve_bit_for_bit() {
    let mut detour = figure();
    detour.try_set_inject(true).unwrap();
    detour.try_set_kernel("cauchy").unwrap();
    detour.try_set_lie(0.4).unwrap();
    detour.try_set_init("bad").unwrap();
    detour.try_set_inject(false).unwrap();
    detour.try_set_inject(true).unwrap();
    detour.try_set_kernel("gm").unwrap();
    detour.try_set_lie(2.5).unwrap();
    detour.try_set_init("odometry").unwrap();
    assert!(!detour.workspaces.is_empty(), "the detour kept workspaces");

    let mut fresh = figure();
    fresh.workspaces = Workspaces::default();
    fresh.try_set_lie(2.5).unwrap();
    fresh.workspaces = Workspaces::default();
    fresh.try_set_kernel("gm").unwrap();
    fresh.workspaces = Workspaces::default();
    fresh.try_set_inject(true).unwrap();

    assert_eq!(detour.settings, fresh.settings);
    assert_eq!(detour.readouts(), fresh.readouts());
    assert_eq!(detour.bad_row, fresh.bad_row);
    assert_eq!(detour.run.values().digest(), fresh.run.values().digest());
}

/// A deferred bad-start row: absent until solved, then exactly the row a
/// full construction gives; a setting change solves it on the way.
#[test]
fn a_deferred_bad_row_is_the_full_construction_s_once_solved() {
    let full = figure();
    let mut deferred = SmootherFigure::try_new_deferred("apartment", 42.0).unwrap();
    assert_eq!(deferred.bad_row(), None);
    assert_eq!(deferred.readouts(), full.readouts());
    assert_eq!(
        deferred.render_pixmap(120, 80, 1.0).unwrap().data(),
        full.render_pixmap(120, 80, 1.0).unwrap().data(),
        "nothing drawn depends on the bad-start row"
    );
    deferred.try_solve_bad_row().unwrap();
    assert_eq!(deferred.bad_row(), full.bad_row());
    let solved = *deferred.bad_row().unwrap();
    deferred.try_solve_bad_row().unwrap(); // solved already: nothing to do
    assert_eq!(deferred.bad_row(), Some(&solved));

    let mut changed = SmootherFigure::try_new_deferred("apartment", 42.0).unwrap();
    changed.try_set_inject(true).unwrap();
    let mut reference = figure();
    reference.try_set_inject(true).unwrap();
    assert_eq!(changed.bad_row(), reference.bad_row());
    assert!(changed.bad_row().is_some());
}

#[test]
fn tiles_write_the_weight_as_the_canvas_does() {
    let mut fig = SmootherFigure::apartment().unwrap();
    assert_eq!(fig.readouts().text("false-weight"), None);
    assert_eq!(fig.readouts().text("nope"), None);
    fig.try_set_inject(true).unwrap();
    fig.try_set_kernel("gm").unwrap();
    let r = *fig.readouts();
    let w = r.false_weight.unwrap();
    assert!(w < 0.01, "{w}");
    let text = r.text("false-weight").unwrap();
    assert!(text.contains("×10"), "{text}");
    assert_eq!(text, crate::format::weight(w));
    assert_eq!(r.text("iterations"), Some(r.iterations.to_string()));
    // The hover names the same weight the same way.
    let hovered = (0..400).find_map(|_| fig.focus_spring(1).filter(|t| t.starts_with("false")));
    let hovered = hovered.expect("the false closure can be focused");
    assert!(hovered.ends_with(&format!("weight {text}")), "{hovered}");
}
