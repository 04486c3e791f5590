//! The synthetic loop: generated fast and deterministically at any size,
//! shaped as documented, and solved by LM under every ordering.

mod presets_support;

use std::time::Instant;

use presets_support::{elimination, same_solution_under_every_ordering, solve};
use springs_scenes::scene::FactorKind;
use springs_scenes::synthetic::{synthetic_loop, LOOP_CLOSURES};
use springs_solver::optimizer::{LmConfig, Termination};
use springs_solver::ordering::Ordering;

#[test]
fn ten_thousand_poses_generate_quickly() {
    let t = Instant::now();
    let s = synthetic_loop(10_000, 1);
    let elapsed = t.elapsed();
    let sightings = s.count(FactorKind::Sighting);
    eprintln!(
        "synthetic_loop(10000): {elapsed:?} (this profile), {} landmarks, {} factors \
         ({sightings} sightings), {} unknowns",
        s.initial.landmarks.len(),
        s.graph().len(),
        s.num_unknowns()
    );
    assert_eq!(s.initial.poses.len(), 10_000);
    assert_eq!(s.initial.landmarks.len(), 3_333);
    assert_eq!(s.count(FactorKind::Prior), 1);
    assert_eq!(s.count(FactorKind::Odometry), 9_999);
    assert_eq!(s.count(FactorKind::LoopClosure), LOOP_CLOSURES);
    // A handful of sightings per landmark, every landmark seen.
    let mut per_landmark = vec![0usize; s.initial.landmarks.len()];
    for info in s.factors() {
        if let Some(l) = info.landmark() {
            per_landmark[l] += 1;
        }
    }
    let (lo, hi) = (
        per_landmark.iter().min().copied().unwrap_or(0),
        per_landmark.iter().max().copied().unwrap_or(0),
    );
    eprintln!(
        "sightings per landmark: {lo}..={hi}, mean {:.2}",
        sightings as f64 / 3333.0
    );
    assert!(lo >= 1 && hi <= 9, "{lo}..={hi}");
    assert!(elapsed.as_secs_f64() < 5.0, "{elapsed:?}");
}

#[test]
fn same_seed_same_scene() {
    assert_eq!(synthetic_loop(300, 5), synthetic_loop(300, 5));
    assert_ne!(synthetic_loop(300, 5), synthetic_loop(300, 6));
}

#[test]
fn small_sizes_do_not_break() {
    for n in 0..12 {
        let s = synthetic_loop(n, 3);
        assert_eq!(s.initial.poses.len(), n);
        assert_eq!(s.factors().len(), s.graph().len());
        if n > 0 {
            let sol = solve(&s, &LmConfig::default());
            assert!(
                sol.report.final_cost() <= sol.report.initial_cost,
                "n = {n}"
            );
        }
    }
}

#[test]
fn lm_solves_a_loop_and_orderings_agree() {
    let s = synthetic_loop(300, 11);
    let sol = solve(&s, &LmConfig::default());
    let before = s.trajectory_rmse(&s.initial).unwrap();
    let after = s.trajectory_rmse(&sol.values).unwrap();
    eprintln!(
        "synthetic_loop(300): {} trials, J {:.10e} → {:.10e}, RMSE {before:.3} → {after:.3} m",
        sol.report.iterations(),
        sol.report.initial_cost,
        sol.report.final_cost()
    );
    assert!(matches!(
        sol.report.termination,
        Termination::Converged | Termination::SmallStep
    ));
    assert!(after < before);
    same_solution_under_every_ordering(&s, 1e-9);
    // Exercise 7's shape: min-degree beats both naive orders.
    let md = elimination(&s, &Ordering::MinimumDegree).nnz_l;
    let chrono = elimination(&s, &Ordering::Chronological).nnz_l;
    let lf = elimination(&s, &Ordering::LandmarksFirst).nnz_l;
    eprintln!(
        "synthetic_loop(300) nnz(L): min-degree {md}, chronological {chrono}, landmarks-first {lf}"
    );
    assert!(md <= lf && md < chrono);
}

#[test]
fn ten_thousand_poses_solve() {
    let s = synthetic_loop(10_000, 1);
    let t = Instant::now();
    let sol = solve(&s, &LmConfig::default());
    let elapsed = t.elapsed();
    let before = s.trajectory_rmse(&s.initial).unwrap();
    let after = s.trajectory_rmse(&sol.values).unwrap();
    eprintln!(
        "synthetic_loop(10000): LM {elapsed:?} (this profile), {} trials, J {:.10e} → {:.10e}, \
         {:?}, nnz(L) {}, RMSE {before:.3} → {after:.3} m",
        sol.report.iterations(),
        sol.report.initial_cost,
        sol.report.final_cost(),
        sol.report.termination,
        sol.report.nnz_l
    );
    assert!(matches!(
        sol.report.termination,
        Termination::Converged | Termination::SmallStep
    ));
    assert!(after < 0.5 * before, "{before} → {after}");
}
