//! The false loop closure on the Apartment: the lie, changing it without
//! changing topology, and what each kernel makes of it.

use springs_scenes::apartment::{apartment, initial_estimate, Start, DEFAULT_SEED};
use springs_scenes::chapter::{smooth, table_kernels};
use springs_scenes::outliers::{
    false_closure, inject_false_closure, set_false_closure_error, with_false_closure, FalseClosure,
    KernelScope, OutlierError, DEFAULT_DIRECTION, DEFAULT_LIE,
};
use springs_scenes::scene::{FactorKind, SceneError};
use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{LevenbergMarquardt, LmConfig, Workspace};
use springs_solver::ordering::Ordering;
use springs_solver::Kernel;

#[test]
fn the_lie_is_its_size_in_sigmas_at_the_truth() {
    let mut s = apartment(DEFAULT_SEED);
    let k = inject_false_closure(&mut s, &FalseClosure::default()).unwrap();
    assert_eq!(k, 232, "appended after the 232 factors of the clean graph");
    assert_eq!(false_closure(&s), Some(k));
    assert_eq!(s.factors()[k].kind, FactorKind::FalseLoopClosure);
    assert_eq!(s.factors()[k].label, "false loop closure x2–x31");
    let truth = s.truth.clone().unwrap();
    let e = s.graph().factors()[k].error(&truth);
    assert!((e - DEFAULT_LIE / 0.05).abs() < 1e-9, "{e}");
    for metres in [0.0, 0.3, 2.5, -1.0] {
        set_false_closure_error(&mut s, metres, DEFAULT_DIRECTION).unwrap();
        let e = s.graph().factors()[k].error(&truth);
        assert!((e - metres.abs() / 0.05).abs() < 1e-9, "{metres}: {e}");
    }
}

#[test]
fn the_lie_points_where_it_is_told() {
    use springs_solver::geometry::LieGroup;
    use springs_solver::FactorModel;
    let clean = apartment(DEFAULT_SEED);
    let truth = clean.truth.clone().unwrap();
    for direction in [0.0, 1.0, -2.0, DEFAULT_DIRECTION] {
        let mut s = clean.clone();
        let spec = FalseClosure {
            direction,
            ..FalseClosure::default()
        };
        let k = inject_false_closure(&mut s, &spec).unwrap();
        let Some(FactorModel::Between(b)) = s.graph().factor(k).map(|f| &f.model) else {
            panic!("the false closure is a between factor");
        };
        let d = truth.poses[spec.from]
            .inverse()
            .compose(&truth.poses[spec.to]);
        let push = (b.delta.x() - d.x(), b.delta.y() - d.y());
        assert!(
            (push.0 - DEFAULT_LIE * direction.cos()).abs() < 1e-12,
            "{direction}"
        );
        assert!(
            (push.1 - DEFAULT_LIE * direction.sin()).abs() < 1e-12,
            "{direction}"
        );
        assert!((b.delta.theta() - d.theta()).abs() < 1e-12);
        assert!((s.graph().factors()[k].error(&truth) - DEFAULT_LIE / 0.05).abs() < 1e-9);
    }
    let mut s = clean.clone();
    let nan = FalseClosure {
        direction: f64::NAN,
        ..FalseClosure::default()
    };
    assert!(matches!(
        inject_false_closure(&mut s, &nan),
        Err(OutlierError::BadNumber {
            what: "direction",
            ..
        })
    ));
    assert_eq!(s.graph().len(), clean.graph().len(), "nothing was added");
}

#[test]
fn changing_the_lie_keeps_the_workspace() {
    let mut s = apartment(DEFAULT_SEED);
    inject_false_closure(&mut s, &FalseClosure::default()).unwrap();
    let mut ws = Workspace::new(s.graph(), &s.initial, &Ordering::Amd).unwrap();
    let first = LevenbergMarquardt::new(s.graph(), &mut ws, s.initial.clone(), LmConfig::default())
        .unwrap()
        .run(s.graph(), &mut ws)
        .unwrap();
    set_false_closure_error(&mut s, 0.4, DEFAULT_DIRECTION).unwrap();
    assert!(ws.matches(s.graph(), &s.initial));
    let second =
        LevenbergMarquardt::new(s.graph(), &mut ws, s.initial.clone(), LmConfig::default())
            .unwrap()
            .run(s.graph(), &mut ws)
            .unwrap();
    // A smaller lie bends the map less.
    let (a, b) = (
        s.trajectory_rmse(&first.values).unwrap(),
        s.trajectory_rmse(&second.values).unwrap(),
    );
    assert!(b < a, "{b} vs {a}");
}

#[test]
fn bad_requests_are_refused() {
    let mut s = apartment(0);
    assert_eq!(
        set_false_closure_error(&mut s, 1.0, DEFAULT_DIRECTION),
        Err(OutlierError::NoFalseClosure)
    );
    let spec = |from, to| FalseClosure {
        from,
        to,
        ..FalseClosure::default()
    };
    assert_eq!(
        inject_false_closure(&mut s, &spec(3, 99)),
        Err(OutlierError::NoSuchPose {
            pose: 99,
            poses: 55
        })
    );
    assert_eq!(
        inject_false_closure(&mut s, &spec(4, 4)),
        Err(OutlierError::SamePose { pose: 4 })
    );
    let nan = FalseClosure {
        error: f64::NAN,
        ..FalseClosure::default()
    };
    assert!(matches!(
        inject_false_closure(&mut s, &nan),
        Err(OutlierError::BadNumber { what: "error", .. })
    ));
    let zero_sigma = FalseClosure {
        sigma: 0.0,
        ..FalseClosure::default()
    };
    assert!(matches!(
        inject_false_closure(&mut s, &zero_sigma),
        Err(OutlierError::BadNumber { what: "sigma", .. })
    ));
    assert_eq!(
        s.graph().len(),
        232,
        "nothing was added by a refused request"
    );
    let mut bare = s.clone();
    bare.truth = None;
    assert_eq!(
        inject_false_closure(&mut bare, &FalseClosure::default()),
        Err(OutlierError::Scene(SceneError::NoTruth))
    );
    inject_false_closure(&mut s, &FalseClosure::default()).unwrap();
    assert!(matches!(
        set_false_closure_error(&mut s, f64::INFINITY, DEFAULT_DIRECTION),
        Err(OutlierError::BadNumber { .. })
    ));
    assert!(!OutlierError::NoFalseClosure.to_string().is_empty());
}

/// RMSE after smoothing with `kernel` on the factors `scope` names, from
/// dead reckoning or from the bad start.
fn rmse_with(kernel: Kernel, scope: KernelScope, bad_start: bool) -> f64 {
    let clean = apartment(DEFAULT_SEED);
    let (s, _) = with_false_closure(&clean, &FalseClosure::default(), kernel, scope).unwrap();
    // w15.1's bad start: the front end that believed the lie.
    let start = if bad_start {
        initial_estimate(&s, Start::Relocalized).unwrap()
    } else {
        s.initial.clone()
    };
    let y = smooth(&s, &start).unwrap().values;
    s.trajectory_rmse(&y).unwrap()
}

#[test]
fn robustness_runs_in_the_chapter_order() {
    let clean = apartment(DEFAULT_SEED);
    let clean_rmse = clean
        .trajectory_rmse(&smooth(&clean, &clean.initial).unwrap().values)
        .unwrap();
    let r: Vec<f64> = table_kernels()
        .iter()
        .map(|(_, k)| rmse_with(*k, KernelScope::LoopClosures, false))
        .collect();
    // L2 bends the most, Huber less, the redescending kernels barely.
    assert!(r[0] > r[1] && r[1] > r[2], "{r:?}");
    assert!(r[0] > 3.0 * clean_rmse);
    assert!(
        r[2] < 1.2 * clean_rmse && r[3] < 1.2 * clean_rmse,
        "{r:?} vs {clean_rmse}"
    );
}

#[test]
fn geman_mcclure_needs_a_good_start_and_huber_does_not() {
    let all = KernelScope::All;
    for (name, kernel) in table_kernels() {
        let (dr, bad) = (rmse_with(kernel, all, false), rmse_with(kernel, all, true));
        if kernel.is_convex() || name == "Cauchy" {
            assert!((dr - bad).abs() < 1e-2, "{name}: {dr} vs {bad}");
        } else {
            // Issue 16's "confident wrong map": at least twice as far off.
            assert!(bad > 2.0 * dr, "{name}: {bad} vs {dr}");
        }
    }
}
