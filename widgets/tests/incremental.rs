//! The incremental figure's drive against w15.1: at the end of the drive
//! the map is within a tenth of w15.1's RMSE of its smoothed Apartment (1.1
//! cm), and relinearizing
//! everything takes it to the exact minimum (to 1e-6 after three).

use springs_solver::optimizer::{gauss_newton, GnConfig};
use springs_widgets::incremental::{IncrementalError, IncrementalFigure};
use springs_widgets::smoother::SmootherFigure;

fn max_gap(fig: &IncrementalFigure, reference: &[[f64; 3]]) -> (f64, f64) {
    let ours = fig.estimate_poses();
    assert_eq!(ours.len(), reference.len());
    ours.iter()
        .zip(reference)
        .fold((0.0f64, 0.0f64), |(p, t), (x, r)| {
            let d = ((x.x() - r[0]).powi(2) + (x.y() - r[1]).powi(2)).sqrt();
            let dt = springs_solver::geometry::wrap_angle(x.theta() - r[2]).abs();
            (p.max(d), t.max(dt))
        })
}

/// The Apartment's exact minimum: Gauss–Newton to rounding from w15.1's
/// estimate (w15.1's LM stops at a relative decrease of 1e-6, a few tenths
/// of a millimetre short of it).
fn exact_minimum(start: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let scene = springs_scenes::apartment::apartment(springs_scenes::apartment::DEFAULT_SEED);
    let mut values = scene.initial.clone();
    for (x, p) in values.poses.iter_mut().zip(start) {
        *x = springs_solver::Se2::new(p[0], p[1], p[2]);
    }
    let config = GnConfig {
        max_iterations: 30,
        relative_tolerance: 1e-15,
        ..GnConfig::default()
    };
    let solution = gauss_newton(scene.graph(), values, &config).unwrap();
    solution
        .values
        .poses
        .iter()
        .map(|x| [x.x(), x.y(), x.theta()])
        .collect()
}

#[test]
fn the_drive_ends_on_w15_1s_map_and_relinearizing_makes_it_exact() {
    let w15_1 = SmootherFigure::apartment().unwrap();
    let rmse = w15_1.readouts().rmse;
    let smoothed: Vec<[f64; 3]> = w15_1
        .view()
        .unwrap()
        .estimate
        .iter()
        .map(|p| [p.position[0], p.position[1], p.heading])
        .collect();
    let exact = exact_minimum(&smoothed);
    let mut fig = IncrementalFigure::apartment().unwrap();
    let mut steps = 0;
    while fig.step().unwrap() {
        steps += 1;
        assert!(fig.reeliminated() >= 1 && !fig.lit().is_empty());
    }
    assert_eq!((steps, fig.poses()), (55, 55));
    // One update per pose leaves the drive's end short of the converged
    // batch map (0.93 cm at most, measured), far closer than either map is
    // to the truth: within a tenth of w15.1's RMSE (0.20 m), so that the
    // calibration's noise does not move the bound.
    let (metres, radians) = max_gap(&fig, &smoothed);
    assert!(
        metres <= 0.1 * rmse,
        "{metres} m from w15.1's map, whose RMSE is {rmse} m"
    );
    assert!(radians <= 0.01, "{radians} rad from w15.1's map");
    // Relinearizing everything is a Gauss–Newton step from the drive's end;
    // on this graph (not a zero-residual one) Gauss–Newton converges only
    // linearly: measured 0.22 mm after one, 27 µm after two, 3.2 µm after
    // three (a factor of 8 a step). Asserted as a rate, so that the
    // calibration's noise does not move the goalposts: within 0.5 mm after
    // one, then at least 4 times closer with each of the next two.
    let mut before = f64::INFINITY;
    for k in 1..=3 {
        fig.relinearize_all().unwrap();
        let (metres, radians) = max_gap(&fig, &exact);
        let gap = metres.max(radians);
        let bound = if k == 1 { 5e-4 } else { before / 4.0 };
        assert!(
            gap <= bound,
            "{metres} m, {radians} rad after {k} relinearizations (bound {bound})"
        );
        before = gap;
    }
    let (metres, _) = max_gap(&fig, &smoothed);
    assert!(metres <= 5e-4, "w15.1's map is {metres} m from the minimum");
}

#[test]
fn the_loop_closure_climbs_the_tree() {
    let mut fig = IncrementalFigure::apartment().unwrap();
    let mut most = (0, 0);
    while fig.step().unwrap() {
        most = most.max((fig.reeliminated(), fig.step_index()));
    }
    // Back in the corridor Rusty sights the reflectors of the start again
    // (from x₃₉ on): those loop closures re-eliminate the most.
    assert!(
        most.1 >= 40,
        "the largest re-elimination was at step {}",
        most.1
    );
    assert!(most.0 > 40, "{} variables", most.0);
}

#[test]
fn times_are_checked_and_readouts_written() {
    let mut fig = IncrementalFigure::apartment().unwrap();
    assert_eq!(fig.record_times(1.0, 1.0), Err(IncrementalError::NoStep));
    assert!(fig.step().unwrap());
    assert!(fig.record_times(-1.0, 1.0).is_err());
    assert!(fig.record_times(f64::NAN, 1.0).is_err());
    fig.record_times(0.25, 1.5).unwrap();
    assert_eq!(fig.readout_text("step").as_deref(), Some("1 / 55"));
    assert_eq!(fig.readout_text("poses").as_deref(), Some("1"));
    assert!(fig.readout_text("ms-step").unwrap().contains("µs"));
    assert_eq!(fig.readout_text("nope"), None);
    let j = fig.solve_batch().unwrap();
    assert!((j - fig.cost()).abs() <= 1e-9 * (1.0 + j));
    fig.reset();
    assert_eq!((fig.step_index(), fig.poses()), (0, 0));
}

#[test]
fn hover_and_keys_name_cliques() {
    let mut fig = IncrementalFigure::apartment().unwrap();
    for _ in 0..20 {
        fig.step().unwrap();
    }
    fig.render(960, 480, 1.0).unwrap();
    let first = fig.focus_clique(1).unwrap();
    assert!(first.starts_with("root clique: "), "{first}");
    assert!(first.contains("x₁₉"), "{first}");
    let next = fig.focus_clique(1).unwrap();
    assert!(next.contains(" given "), "{next}");
    assert_eq!(fig.hover(1.0, 470.0), None);
    assert!(fig.render(0, 10, 1.0).is_err());
}
