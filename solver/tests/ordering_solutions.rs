//! Ordering changes the cost of the solve, never its answer; and the
//! symbolic elimination's nnz(L) is the factor faer actually builds.

mod common;

use springs_solver::factors::{Between, FactorModel};
use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{levenberg_marquardt, LevenbergMarquardt, LmConfig, Workspace};
use springs_solver::ordering::Ordering;
use springs_solver::symbolic::eliminate;
use springs_solver::LieGroup;

fn orderings() -> Vec<Ordering> {
    vec![
        Ordering::MinimumDegree,
        Ordering::Amd,
        Ordering::Chronological,
        Ordering::PosesFirst,
        Ordering::LandmarksFirst,
    ]
}

#[test]
fn every_ordering_gives_the_same_solution() {
    let (g, init, _) = common::square_loop(14);
    let config = |o: Ordering| LmConfig {
        ordering: o,
        relative_tolerance: 1e-12,
        ..LmConfig::default()
    };
    let reference =
        levenberg_marquardt(&g, init.clone(), &config(Ordering::MinimumDegree)).unwrap();
    for o in orderings() {
        let s = levenberg_marquardt(&g, init.clone(), &config(o.clone())).unwrap();
        for (a, b) in s.values.poses.iter().zip(&reference.values.poses) {
            assert!(a.local(b).norm() < 1e-9, "{o:?}");
        }
        for (a, b) in s.values.landmarks.iter().zip(&reference.values.landmarks) {
            assert!((a - b).norm() < 1e-9, "{o:?}");
        }
    }
}

#[test]
fn the_factor_faer_builds_has_the_symbolic_nnz_l() {
    let (g, init, _) = common::square_loop(11);
    let structure = g.validate(&init).unwrap();
    for o in orderings() {
        let ws = Workspace::new(&g, &init, &o).unwrap();
        let order = o.variable_order(&structure).unwrap();
        let e = eliminate(&structure, &order);
        assert_eq!(ws.cholesky().nnz_l(), e.nnz_l, "{o:?}");
        assert_eq!(ws.pattern().nnz(), e.nnz_omega, "{o:?}");
    }
}

#[test]
fn changing_a_measurement_reuses_the_symbolic_factorization() {
    let (mut g, init, _) = common::square_loop(8);
    let mut ws = Workspace::new(&g, &init, &Ordering::MinimumDegree).unwrap();
    let before = LevenbergMarquardt::new(&g, &mut ws, init.clone(), LmConfig::default())
        .unwrap()
        .run(&g, &mut ws)
        .unwrap();
    // Lie about the loop closure: same topology, new numbers.
    let k = g
        .factors()
        .iter()
        .position(|f| matches!(f.model, FactorModel::Between(_)))
        .unwrap();
    if let Some(f) = g.factor_mut(k) {
        if let FactorModel::Between(b) = &mut f.model {
            let (i, j) = b.poses();
            let d = b.delta.to_vector();
            *b = Between::new(i, j, [d.x + 0.5, d.y, d.z], b.noise).unwrap();
        }
    }
    assert!(ws.matches(&g, &init));
    let after = LevenbergMarquardt::new(&g, &mut ws, init.clone(), LmConfig::default())
        .unwrap()
        .run(&g, &mut ws)
        .unwrap();
    assert!(after.report.final_cost() > before.report.final_cost());
    // Adding a factor changes the topology: the workspace refuses it.
    g.add(
        Between::new(
            0,
            4,
            [0.0; 3],
            springs_solver::Noise::isotropic(1.0).unwrap(),
        )
        .unwrap(),
    );
    assert!(!ws.matches(&g, &init));
    assert!(LevenbergMarquardt::new(&g, &mut ws, init, LmConfig::default()).is_err());
}
