//! Bad input gets a typed error with a message — never a panic.

mod common;

use nalgebra::{Matrix3, Vector2};
use springs_solver::factors::{Bearing, Between, FactorError, LinearFactor, PosePrior};
use springs_solver::noise::NoiseError;
use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig};
use springs_solver::{FactorGraph, Key, Noise, Se2, SolverError, Values};

#[test]
fn an_empty_graph_is_refused() {
    let e =
        levenberg_marquardt(&FactorGraph::new(), Values::new(), &LmConfig::default()).unwrap_err();
    assert_eq!(e, SolverError::EmptyGraph);
}

#[test]
fn a_factor_naming_a_missing_variable_is_refused() {
    let mut g = FactorGraph::new();
    g.add(PosePrior::new(0, [0.0; 3], Noise::isotropic(0.1).unwrap()).unwrap());
    g.add(Between::new(0, 5, [1.0, 0.0, 0.0], Noise::isotropic(0.1).unwrap()).unwrap());
    let v = Values {
        poses: vec![Se2::new(0.0, 0.0, 0.0); 2],
        ..Values::new()
    };
    let e = levenberg_marquardt(&g, v, &LmConfig::default()).unwrap_err();
    assert_eq!(
        e,
        SolverError::MissingVariable {
            factor: 1,
            key: Key::Pose(5)
        }
    );
    assert!(e.to_string().contains("x5"));
}

#[test]
fn a_graph_without_a_prior_says_the_gauge_is_free() {
    let (g, init, _) = common::square_loop(6);
    let mut free = FactorGraph::new();
    for f in &g.factors()[1..] {
        free.add(f.clone());
    }
    for e in [
        levenberg_marquardt(&free, init.clone(), &LmConfig::default()).unwrap_err(),
        gauss_newton(&free, init, &GnConfig::default()).unwrap_err(),
    ] {
        assert!(matches!(e, SolverError::MissingPrior { .. }), "{e}");
        assert!(e.to_string().contains("prior"));
    }
}

#[test]
fn a_disconnected_part_without_a_prior_is_named() {
    let mut g = FactorGraph::new();
    let n = Noise::isotropic(0.1).unwrap();
    g.add(PosePrior::new(0, [0.0; 3], n).unwrap());
    g.add(Between::new(0, 1, [1.0, 0.0, 0.0], n).unwrap());
    g.add(Between::new(2, 3, [1.0, 0.0, 0.0], n).unwrap());
    let v = Values {
        poses: vec![Se2::new(0.0, 0.0, 0.0); 4],
        ..Values::new()
    };
    let e = levenberg_marquardt(&g, v, &LmConfig::default()).unwrap_err();
    assert_eq!(e, SolverError::MissingPrior { key: Key::Pose(2) });
}

#[test]
fn an_untouched_variable_is_named() {
    let mut g = FactorGraph::new();
    g.add(LinearFactor::new(&[0], &[1.0], 1.0, 1.0).unwrap());
    let e = levenberg_marquardt(
        &g,
        Values::from_scalars(vec![0.0, 0.0]),
        &LmConfig::default(),
    )
    .unwrap_err();
    assert_eq!(
        e,
        SolverError::Unconstrained {
            key: Key::Scalar(1)
        }
    );
}

#[test]
fn non_finite_measurements_and_bad_information_are_refused() {
    let n = Noise::isotropic(0.1).unwrap();
    assert!(matches!(
        Between::new(0, 1, [f64::NAN, 0.0, 0.0], n),
        Err(FactorError::NonFinite { field: "dx", .. })
    ));
    assert!(matches!(
        PosePrior::new(0, [0.0, f64::INFINITY, 0.0], n),
        Err(FactorError::NonFinite { field: "y", .. })
    ));
    assert_eq!(
        Between::new(3, 3, [0.0; 3], n),
        Err(FactorError::SelfLoop { key: Key::Pose(3) })
    );
    assert_eq!(
        Noise::from_information(Matrix3::zeros()),
        Err(NoiseError::NotPositiveDefinite { pivot: 0 })
    );
    assert!(matches!(
        LinearFactor::new(&[0], &[1.0], 0.0, -1.0),
        Err(FactorError::Noise(NoiseError::NotPositiveDefinite { .. }))
    ));
    assert!(LinearFactor::new(&[0, 1, 2], &[1.0, 1.0, 1.0], 0.0, 1.0).is_err());
}

#[test]
fn non_finite_initial_values_are_refused() {
    let mut g = FactorGraph::new();
    g.add(LinearFactor::new(&[0], &[1.0], 1.0, 1.0).unwrap());
    let e = levenberg_marquardt(
        &g,
        Values::from_scalars(vec![f64::NAN]),
        &LmConfig::default(),
    )
    .unwrap_err();
    assert!(matches!(e, SolverError::NonFinite { .. }), "{e}");
}

#[test]
fn parallel_bearings_leave_omega_singular_at_the_landmark() {
    // Exercise 6: two poses on the x axis both see the landmark straight
    // ahead; its range along that line is undetermined.
    let mut g = FactorGraph::new();
    let p = Noise::isotropic(0.01).unwrap();
    g.add(PosePrior::new(0, [0.0; 3], p).unwrap());
    g.add(PosePrior::new(1, [1.0, 0.0, 0.01], p).unwrap()); // J > 0 at the start
    let b = Noise::from_sigmas([0.01]).unwrap();
    g.add(Bearing::new(0, 0, 0.0, b).unwrap());
    g.add(Bearing::new(1, 0, 0.0, b).unwrap());
    let v = Values {
        poses: vec![Se2::new(0.0, 0.0, 0.0), Se2::new(1.0, 0.0, 0.0)],
        landmarks: vec![Vector2::new(5.0, 0.0)],
        scalars: vec![],
    };
    let e = gauss_newton(&g, v, &GnConfig::default()).unwrap_err();
    assert!(
        matches!(
            e,
            SolverError::Singular {
                key: Key::Landmark(0),
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("m0"));
}

#[test]
fn non_symmetric_or_non_finite_information_is_refused() {
    let mut m = Matrix3::identity();
    m[(0, 2)] = 0.5; // m[(2, 0)] stays 0
    assert_eq!(
        Noise::from_information(m),
        Err(NoiseError::NotSymmetric { row: 0, col: 2 })
    );
    let mut m = Matrix3::identity();
    m[(1, 1)] = f64::NAN;
    assert_eq!(
        Noise::from_information(m),
        Err(NoiseError::NonFinite { row: 1, col: 1 })
    );
    for sigma in [0.0, -1.0, f64::INFINITY, f64::NAN, 1e-320] {
        assert!(
            matches!(
                Noise::<3>::isotropic(sigma),
                Err(NoiseError::BadSigma { index: 0, .. })
            ),
            "σ = {sigma}"
        );
    }
    let e = Noise::from_information(Matrix3::zeros()).unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
}

#[test]
fn a_measurement_of_1e300_stops_the_solve_before_any_step() {
    // Finite, so the factor takes it; ½‖r̃‖² overflows, so no step could be
    // judged. (From a file, the converter names the edge's line instead.)
    let mut g = FactorGraph::new();
    let n = Noise::isotropic(0.1).unwrap();
    g.add(PosePrior::new(0, [0.0; 3], n).unwrap());
    g.add(Between::new(0, 1, [1e300, 0.0, 0.0], n).unwrap());
    let v = Values {
        poses: vec![Se2::new(0.0, 0.0, 0.0); 2],
        ..Values::new()
    };
    for e in [
        levenberg_marquardt(&g, v.clone(), &LmConfig::default()).unwrap_err(),
        gauss_newton(&g, v, &GnConfig::default()).unwrap_err(),
    ] {
        assert!(matches!(e, SolverError::NonFinite { .. }), "{e}");
        assert!(e.to_string().contains("not a finite number"), "{e}");
    }
}
