//! LM and GN on small SE(2) graphs: convergence, monotonicity, stepping,
//! and marginals against a dense inverse.

mod common;

use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{
    gauss_newton, levenberg_marquardt, GnConfig, LevenbergMarquardt, LmConfig, Workspace,
};
use springs_solver::ordering::Ordering;
use springs_solver::{Key, LieGroup, Marginals};

#[test]
fn lm_recovers_an_exactly_measured_loop() {
    let (g, init, truth) = common::square_loop(12);
    let s = levenberg_marquardt(&g, init, &LmConfig::default()).unwrap();
    assert!(
        s.report.final_cost() < 1e-12,
        "{:?}",
        s.report.cost_history()
    );
    for (a, b) in s.values.poses.iter().zip(&truth.poses) {
        assert!(a.local(b).norm() < 1e-6);
    }
    let costs = s.report.cost_history();
    assert!(
        costs.windows(2).all(|w| w[1] < w[0]),
        "accepted steps decrease J: {costs:?}"
    );
}

#[test]
fn lm_never_ends_above_its_start_and_rejects_are_reported() {
    let (g, init, _) = common::square_loop(10);
    // A huge initial step size in the model's trust: λ tiny, far start.
    let mut far = init.clone();
    for x in &mut far.poses {
        *x = x.retract(&nalgebra::Vector3::new(0.0, 0.0, 1.5));
    }
    let s = levenberg_marquardt(
        &g,
        far,
        &LmConfig {
            lambda_initial: 1e-9,
            ..LmConfig::default()
        },
    )
    .unwrap();
    assert!(s.report.final_cost() <= s.report.initial_cost);
    for t in &s.report.trials {
        if t.accepted {
            assert!(t.cost < t.cost_before);
        }
    }
}

#[test]
fn stepping_one_trial_at_a_time_equals_running() {
    let (g, init, _) = common::square_loop(8);
    let config = LmConfig::default();
    let mut ws = Workspace::new(&g, &init, &Ordering::Amd).unwrap();
    let mut lm = LevenbergMarquardt::new(&g, &mut ws, init.clone(), config.clone()).unwrap();
    let mut n = 0;
    while lm.step(&g, &mut ws).unwrap().is_some() {
        n += 1;
    }
    let stepped = lm.finish();
    let ran = levenberg_marquardt(&g, init, &config).unwrap();
    assert_eq!(stepped.values, ran.values);
    assert_eq!(n, ran.report.trials.len());
}

#[test]
fn gauss_newton_and_lm_agree() {
    let (g, init, _) = common::square_loop(9);
    let gn = gauss_newton(
        &g,
        init.clone(),
        &GnConfig {
            relative_tolerance: 1e-14,
            ..GnConfig::default()
        },
    )
    .unwrap();
    let lm = levenberg_marquardt(
        &g,
        init,
        &LmConfig {
            relative_tolerance: 1e-14,
            ..LmConfig::default()
        },
    )
    .unwrap();
    for (a, b) in gn.values.poses.iter().zip(&lm.values.poses) {
        assert!(a.local(b).norm() < 1e-7);
    }
}

#[test]
fn marginals_match_a_dense_inverse() {
    let (g, init, _) = common::square_loop(6);
    let s = levenberg_marquardt(&g, init, &LmConfig::default()).unwrap();
    let mut ws = Workspace::new(&g, &s.values, &Ordering::Amd).unwrap();
    ws.linearize(&g, &s.values).unwrap();
    let dense = ws.normal_equations().omega_dense(ws.pattern());
    let sigma = dense.try_inverse().unwrap();
    let index = ws.pattern().index().clone();
    let mut m = Marginals::new(&g, &s.values).unwrap();
    let all = m.all().unwrap();
    for (id, key) in s.values.keys().into_iter().enumerate() {
        let (o, d) = (index.offset(id), index.dim(id));
        let block = sigma.view((o, o), (d, d));
        assert!(
            (&all[id] - block).norm() < 1e-9 * (1.0 + block.norm()),
            "{key}"
        );
        assert!((m.covariance(key).unwrap() - block).norm() < 1e-9 * (1.0 + block.norm()));
    }
    let (a, b) = (Key::Pose(1), Key::Landmark(1));
    let (oa, ob) = (
        index.offset(s.values.id(a).unwrap()),
        index.offset(s.values.id(b).unwrap()),
    );
    let joint = m.joint(a, b).unwrap();
    assert!((joint - sigma.view((oa, ob), (3, 2))).norm() < 1e-9);
}
