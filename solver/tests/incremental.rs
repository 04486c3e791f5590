//! The Bayes tree against batch: with thresholds 0 and relinearization on
//! every update, each update is one Gauss–Newton step of the whole graph
//! from the tree's linearization point, the cliques hold exactly nnz(L) of
//! the batch factor under the tree's order, and the newest pose's marginal
//! covariance is the batch one.

mod common;

use springs_solver::factors::{Between, PosePrior};
use springs_solver::incremental::{
    IncrementalError, IncrementalParams, IncrementalSmoother, Value,
};
use springs_solver::optimizer::{gauss_newton, GnConfig};
use springs_solver::symbolic::count_elimination;
use springs_solver::{Factor, FactorGraph, Key, Marginals, Noise, Se2, Values};

/// The step at which a factor can enter: when its newest pose does (a
/// landmark enters with its first sighting).
fn step_of(f: &Factor) -> usize {
    f.keys()
        .iter()
        .filter_map(|k| match k {
            Key::Pose(i) => Some(*i),
            _ => None,
        })
        .max()
        .unwrap_or(0)
}

/// Drives `graph` pose by pose from `init`, calling `check` after each
/// update with the graph so far.
fn drive(
    graph: &FactorGraph,
    init: &Values,
    params: IncrementalParams,
    mut check: impl FnMut(usize, &mut IncrementalSmoother, &FactorGraph),
) -> IncrementalSmoother {
    let mut isam = IncrementalSmoother::new(params).unwrap();
    let mut so_far = FactorGraph::new();
    for k in 0..init.poses.len() {
        let factors: Vec<Factor> = graph
            .factors()
            .iter()
            .filter(|f| step_of(f) == k)
            .cloned()
            .collect();
        let mut values = vec![(Key::Pose(k), Value::Pose(init.poses[k]))];
        for f in &factors {
            for &key in f.keys() {
                if let Key::Landmark(l) = key {
                    if !isam.contains(key) && !values.iter().any(|(k, _)| *k == key) {
                        values.push((key, Value::Landmark(init.landmarks[l])));
                    }
                }
            }
        }
        for f in &factors {
            so_far.add(f.clone());
        }
        isam.update(&factors, &values).unwrap();
        check(k, &mut isam, &so_far);
    }
    isam
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn every_update_is_one_batch_gauss_newton_step_with_its_nnz_l_and_marginal() {
    let (graph, init, _truth) = common::square_loop(24);
    let mut checked = 0;
    drive(
        &graph,
        &init,
        IncrementalParams::exact(),
        |k, isam, so_far| {
            let theta = isam.linearization_point().clone();
            let one_step = GnConfig {
                max_iterations: 1,
                relative_tolerance: 0.0,
                ..GnConfig::default()
            };
            let batch = gauss_newton(so_far, theta.clone(), &one_step)
                .unwrap()
                .values;
            let estimate = isam.estimate();
            for (a, b) in estimate.poses.iter().zip(&batch.poses) {
                for (p, q) in [(a.x(), b.x()), (a.y(), b.y()), (a.theta(), b.theta())] {
                    assert!(close(p, q, 1e-9), "step {k}: pose {p} vs batch {q}");
                }
            }
            for (a, b) in estimate.landmarks.iter().zip(&batch.landmarks) {
                assert!(
                    (a - b).norm() <= 1e-9,
                    "step {k}: landmark {a} vs batch {b}"
                );
            }
            assert_eq!(estimate.landmarks.len(), batch.landmarks.len());

            let structure = so_far.structure(&theta).unwrap();
            let order: Vec<usize> = isam
                .elimination_order()
                .iter()
                .map(|&key| theta.id(key).unwrap())
                .collect();
            let counts = count_elimination(&structure, &order).unwrap();
            assert_eq!(isam.tree().nnz_l(), counts.nnz_l, "step {k}");

            let newest = Key::Pose(k);
            let ours = isam.marginal_covariance(newest).unwrap();
            let mut batch_marginals = Marginals::new(so_far, &theta).unwrap();
            let theirs = batch_marginals.covariance(newest).unwrap();
            for (p, q) in ours.iter().zip(theirs.iter()) {
                assert!(close(*p, *q, 1e-9), "step {k}: Σ {p} vs batch {q}");
            }
            // The newest pose sits in the root.
            let root = isam.clique_of(newest).unwrap();
            assert!(isam
                .tree()
                .cliques()
                .any(|(id, c)| id == root && c.is_root()));
            checked += 1;
        },
    );
    assert_eq!(checked, 24);
}

#[test]
fn a_landmark_marginal_off_the_root_is_the_batch_one_too() {
    let (graph, init, _truth) = common::square_loop(12);
    let mut isam = drive(&graph, &init, IncrementalParams::exact(), |_, _, _| {});
    let theta = isam.linearization_point().clone();
    let mut batch = Marginals::new(&graph, &theta).unwrap();
    for key in [
        Key::Pose(0),
        Key::Pose(5),
        Key::Landmark(0),
        Key::Landmark(1),
    ] {
        let ours = isam.marginal_covariance(key).unwrap();
        let theirs = batch.covariance(key).unwrap();
        for (p, q) in ours.iter().zip(theirs.iter()) {
            assert!(close(*p, *q, 1e-9), "{key}: Σ {p} vs batch {q}");
        }
    }
}

/// A chain of `n` poses with a prior, driven with the default parameters.
fn chain_step(isam: &mut IncrementalSmoother, k: usize, extra: &[Factor]) -> usize {
    let odo = Noise::from_sigmas([0.1, 0.1, 0.02]).unwrap();
    let mut factors: Vec<Factor> = Vec::new();
    if k == 0 {
        factors.push(
            PosePrior::new(0, [0.0; 3], Noise::isotropic(0.01).unwrap())
                .unwrap()
                .into(),
        );
    } else {
        factors.push(
            Between::new(k - 1, k, [1.0, 0.0, 0.05], odo)
                .unwrap()
                .into(),
        );
    }
    factors.extend_from_slice(extra);
    let x = Se2::new(k as f64, 0.0, 0.0);
    isam.update(&factors, &[(Key::Pose(k), Value::Pose(x))])
        .unwrap()
        .reeliminated
}

#[test]
fn odometry_re_eliminates_only_the_top_and_a_loop_closure_climbs_further() {
    let mut isam = IncrementalSmoother::new(IncrementalParams {
        relinearize_threshold: 1e9, // keep θ: only the new factors mark
        ..IncrementalParams::default()
    })
    .unwrap();
    for k in 0..60 {
        let re = chain_step(&mut isam, k, &[]);
        // The new pose, the one it follows and the root's other frontal:
        // three, whatever the length of the chain.
        assert!(re <= 3, "step {k}: {re} variables re-eliminated");
    }
    let close_loop =
        Between::new(30, 60, [30.0, 0.0, 0.0], Noise::isotropic(0.5).unwrap()).unwrap();
    let re = chain_step(&mut isam, 60, &[close_loop.into()]);
    // The closure reaches x30: its clique and everything above it, but not
    // the chain below x30.
    assert!((5..=40).contains(&re), "{re}");
}

#[test]
fn refused_updates_change_nothing() {
    let mut isam = IncrementalSmoother::new(IncrementalParams::default()).unwrap();
    chain_step(&mut isam, 0, &[]);
    let before = isam.estimate();
    let odo = Noise::isotropic(0.1).unwrap();
    let to_nowhere: Factor = Between::new(0, 5, [1.0, 0.0, 0.0], odo).unwrap().into();
    assert_eq!(
        isam.update(&[to_nowhere], &[]),
        Err(IncrementalError::MissingValue {
            factor: 0,
            key: Key::Pose(5)
        })
    );
    let x = Value::Pose(Se2::new(0.0, 0.0, 0.0));
    assert_eq!(
        isam.update(&[], &[(Key::Pose(0), x)]),
        Err(IncrementalError::DuplicateValue { key: Key::Pose(0) })
    );
    assert_eq!(
        isam.update(&[], &[(Key::Pose(1), x)]),
        Err(IncrementalError::Unconstrained { key: Key::Pose(1) })
    );
    let step: Factor = Between::new(0, 1, [1.0, 0.0, 0.0], odo).unwrap().into();
    assert_eq!(
        isam.update(
            std::slice::from_ref(&step),
            &[(Key::Pose(1), Value::Scalar(1.0))]
        ),
        Err(IncrementalError::KindMismatch { key: Key::Pose(1) })
    );
    let nan = Value::Pose(Se2::new(f64::NAN, 0.0, 0.0));
    assert_eq!(
        isam.update(&[step], &[(Key::Pose(1), nan)]),
        Err(IncrementalError::NonFiniteValue { key: Key::Pose(1) })
    );
    assert_eq!(isam.estimate(), before);
    assert_eq!(isam.num_variables(), 1);
    assert!(IncrementalSmoother::new(IncrementalParams {
        relinearize_skip: 0,
        ..IncrementalParams::default()
    })
    .is_err());
}

#[test]
fn the_defaults_drive_close_and_relinearizing_everything_reaches_the_batch_minimum() {
    let (graph, init, _truth) = common::square_loop(40);
    let mut isam = drive(&graph, &init, IncrementalParams::default(), |_, _, _| {});
    let batch = gauss_newton(&graph, init.clone(), &GnConfig::default())
        .unwrap()
        .values;
    let best = graph.cost(&batch);
    let start = graph.cost(&init);
    let driven = graph.cost(&isam.estimate());
    // The thresholds leave some linearization error, not much.
    assert!(driven < start * 1e-3, "J = {driven} from {start}");
    let report = isam.relinearize_all().unwrap();
    assert_eq!(report.reeliminated, isam.num_variables());
    isam.relinearize_all().unwrap();
    let settled = graph.cost(&isam.estimate());
    assert!(
        settled <= best + 1e-12,
        "J = {settled} against batch {best}"
    );
}
