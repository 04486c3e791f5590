//! The factors and values every Jacobian test checks: one factor of each
//! kind, some at wrap-around measurements, and headings near 0, near ±π
//! and generic. Shared by `solver/tests/jacobians.rs` and, inside wasm, by
//! `wasm/tests/node_selfcheck.rs` (through `#[path]`).

use nalgebra::{Matrix2, Matrix3, Vector2};
use springs_solver::factors::{
    check_jacobians, Bearing, Between, LandmarkPrior, LinearFactor, PointObservation, PosePrior,
    RangeBearing,
};
use springs_solver::{Factor, Noise, Se2, Values};

/// Headings of the three poses: generic, at 0 and ±1e-9, either side of
/// ±π, and either side of the SE(2) series threshold.
pub const HEADINGS: [[f64; 3]; 4] = [
    [0.3, -1.1, 2.0],
    [0.0, 1e-9, -1e-9],
    [
        std::f64::consts::PI - 1e-3,
        -(std::f64::consts::PI - 1e-3),
        1e-3,
    ],
    [-0.004, 0.009, -2.5],
];

pub fn noise3() -> Noise<3> {
    // Correlated, so whitening mixes rows and a transposed block would show.
    Noise::from_information(Matrix3::new(
        400.0, 30.0, -5.0, 30.0, 250.0, 12.0, -5.0, 12.0, 900.0,
    ))
    .unwrap()
}

pub fn noise2() -> Noise<2> {
    Noise::from_information(Matrix2::new(30.0, 4.0, 4.0, 140.0)).unwrap()
}

/// Values at which every factor below is evaluated, with headings near 0,
/// near ±π and generic.
pub fn values(headings: [f64; 3]) -> Values {
    Values {
        poses: vec![
            Se2::new(0.3, -1.2, headings[0]),
            Se2::new(2.1, 0.4, headings[1]),
            Se2::new(-1.0, 2.5, headings[2]),
        ],
        landmarks: vec![Vector2::new(3.0, 1.5), Vector2::new(-2.0, -0.7)],
        scalars: vec![0.4, -1.3],
    }
}

pub fn factors() -> Vec<Factor> {
    vec![
        PosePrior::new(0, [0.2, -1.0, 0.4], noise3())
            .unwrap()
            .into(),
        PosePrior::new(2, [-1.1, 2.4, 3.1], noise3())
            .unwrap()
            .into(),
        Between::new(0, 1, [1.5, 0.9, 0.3], noise3())
            .unwrap()
            .into(),
        Between::new(1, 2, [-0.4, 2.0, -3.0], noise3())
            .unwrap()
            .into(),
        Between::new(2, 0, [0.1, 0.1, 3.1], noise3())
            .unwrap()
            .into(),
        RangeBearing::new(0, 0, 3.0, 0.5, noise2()).unwrap().into(),
        RangeBearing::new(2, 1, 3.2, -2.9, noise2()).unwrap().into(),
        Bearing::new(1, 0, 0.4, Noise::from_sigmas([0.05]).unwrap())
            .unwrap()
            .into(),
        Bearing::new(2, 1, 3.1, Noise::from_sigmas([0.05]).unwrap())
            .unwrap()
            .into(),
        PointObservation::new(0, 1, [-2.0, 0.5], noise2())
            .unwrap()
            .into(),
        PointObservation::new(1, 0, [0.8, 1.0], noise2())
            .unwrap()
            .into(),
        LandmarkPrior::new(1, [-2.1, -0.5], noise2())
            .unwrap()
            .into(),
        LinearFactor::new(&[0, 1], &[-1.0, 2.5], 0.3, 4.0)
            .unwrap()
            .into(),
        LinearFactor::new(&[1], &[3.0], -1.0, 0.5).unwrap().into(),
    ]
}

/// Every factor of [`factors`] at every heading set of [`HEADINGS`]
/// through `check_jacobians`; panics with the first mismatch.
pub fn check_every_factor() {
    for headings in HEADINGS {
        let v = values(headings);
        for f in factors() {
            if let Err(e) = check_jacobians(&f, &v) {
                panic!("at headings {headings:?}: {e}");
            }
        }
    }
}
