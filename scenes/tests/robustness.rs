//! w15.1's robustness setup keeps the chapter's claims visible at its 1.6 m
//! lie (kernel on every factor, bad start relocalized through the lie), and
//! exercise 5 has answers inside the slider's range.

use springs_scenes::apartment::{apartment, initial_estimate, Start, DEFAULT_SEED};
use springs_scenes::outliers::{inject_false_closure, FalseClosure, DEFAULT_LIE};
use springs_scenes::robustness::{exercise_5, first_doubling, rmse, SolveFrom, MAX_LIE};
use springs_scenes::scene::Scene;
use springs_solver::Kernel;

fn huber() -> Kernel {
    Kernel::huber(1.0).unwrap()
}

fn gm() -> Kernel {
    Kernel::geman_mcclure(1.0).unwrap()
}

/// RMSE with the Apartment's false closure at the chapter's lie, from `from`.
fn with_lie(scene: &Scene, kernel: Kernel, from: SolveFrom) -> f64 {
    rmse(scene, kernel, Some(&FalseClosure::default()), from).unwrap()
}

#[test]
fn huber_does_not_care_where_it_starts() {
    let scene = apartment(DEFAULT_SEED);
    let a = with_lie(&scene, huber(), SolveFrom::DeadReckoning);
    let b = with_lie(&scene, huber(), SolveFrom::BadStart);
    assert!((a - b).abs() < 0.01 * a, "{a} vs {b}");
}

#[test]
fn geman_mcclure_rejects_the_lie_from_dead_reckoning_but_not_from_the_bad_start() {
    let scene = apartment(DEFAULT_SEED);
    let clean = rmse(&scene, gm(), None, SolveFrom::DeadReckoning).unwrap();
    let a = with_lie(&scene, gm(), SolveFrom::DeadReckoning);
    let b = with_lie(&scene, gm(), SolveFrom::BadStart);
    assert!((a - clean).abs() < 0.1 * clean, "{a} vs clean {clean}");
    assert!(b >= 2.0 * clean, "{b} vs clean {clean}");
}

#[test]
fn the_bad_start_believes_the_lie_and_is_dead_reckoning_without_one() {
    let mut scene = apartment(DEFAULT_SEED);
    let dr = initial_estimate(&scene, Start::DeadReckoning).unwrap();
    assert_eq!(initial_estimate(&scene, Start::Relocalized).unwrap(), dr);
    let k = inject_false_closure(&mut scene, &FalseClosure::default()).unwrap();
    let bad = initial_estimate(&scene, Start::Relocalized).unwrap();
    // The false closure holds exactly; everything before its later pose is
    // dead reckoning.
    let to = FalseClosure::default().to;
    assert!(scene.graph().factors()[k].error(&bad) < 1e-9);
    assert_eq!(bad.poses[..to], dr.poses[..to]);
    assert!(scene.graph().factors()[k].error(&dr) > 10.0);
}

#[test]
fn exercise_5_has_answers_inside_the_slider() {
    let e = exercise_5(DEFAULT_SEED).unwrap();
    let (h, g) = (e.huber.unwrap(), e.gm.unwrap());
    for d in [h, g] {
        assert!(d.lie > 0.0 && d.lie <= MAX_LIE, "{d:?}");
        assert!(d.rmse >= 2.0 * d.clean);
    }
    // GM fails from the bad start by the chapter's lie; Huber doubles before.
    assert!(g.lie <= DEFAULT_LIE + 1e-9 && h.lie < g.lie, "{e}");
    assert_eq!(
        e.to_string(),
        format!(
            "Huber doubles at {:.1} m; GM fails from the bad start at {:.1} m",
            h.lie, g.lie
        )
    );
    // From dead reckoning GM never fails.
    let scene = apartment(DEFAULT_SEED);
    assert_eq!(
        first_doubling(
            &scene,
            &FalseClosure::default(),
            gm(),
            SolveFrom::DeadReckoning
        )
        .unwrap(),
        None
    );
}
