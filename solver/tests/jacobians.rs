//! Every analytic Jacobian against central differences of the ⊞
//! perturbation: `∂r̃/∂τ ≈ (r̃(x ⊞ hε) − r̃(x ⊞ −hε)) / 2h`, one variable and
//! one tangent direction at a time, at generic and near-degenerate points.

use nalgebra::{Matrix2, Matrix3, Vector2};
use springs_solver::factors::{
    Bearing, Between, LandmarkPrior, LinearFactor, PointObservation, PosePrior, RangeBearing,
};
use springs_solver::{BlockIndex, Factor, Key, Noise, Se2, Values};

fn noise3() -> Noise<3> {
    // Correlated, so whitening mixes rows and a transposed block would show.
    Noise::from_information(Matrix3::new(
        400.0, 30.0, -5.0, 30.0, 250.0, 12.0, -5.0, 12.0, 900.0,
    ))
    .unwrap()
}

fn noise2() -> Noise<2> {
    Noise::from_information(Matrix2::new(30.0, 4.0, 4.0, 140.0)).unwrap()
}

/// Values at which every factor below is evaluated, with headings near 0,
/// near ±π and generic.
fn values(headings: [f64; 3]) -> Values {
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

fn factors() -> Vec<Factor> {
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

/// Retracts variable `key` by `h` along tangent direction `dir`.
fn perturbed(v: &Values, key: Key, dir: usize, h: f64) -> Values {
    let keys = v.keys();
    let index = BlockIndex::natural(&keys);
    let id = v.id(key).unwrap();
    let mut delta = vec![0.0; index.total()];
    delta[index.offset(id) + dir] = h;
    v.retract(&delta, &index)
}

fn check(factor: &Factor, v: &Values) {
    let lin = factor.linearize(v, true);
    let h = 1e-6;
    for (slot, &key) in factor.keys().iter().enumerate() {
        for dir in 0..key.dim() {
            let plus = factor.linearize(&perturbed(v, key, dir, h), false);
            let minus = factor.linearize(&perturbed(v, key, dir, -h), false);
            for row in 0..lin.dim {
                let mut diff = plus.residual[row] - minus.residual[row];
                if diff.abs() > 6.0 {
                    // A bearing that crosses the ±π cut: whiten(2π) jumps.
                    continue;
                }
                diff /= 2.0 * h;
                let analytic = lin.jacobians[slot][(row, dir)];
                let scale = 1.0 + analytic.abs().max(diff.abs());
                assert!(
                    (analytic - diff).abs() <= 1e-6 * scale,
                    "{:?}: ∂r[{row}]/∂{key}[{dir}] analytic {analytic} vs numeric {diff}",
                    factor.model
                );
            }
        }
        // Padding stays zero.
        for row in lin.dim..3 {
            assert_eq!(lin.jacobians[slot].row(row).norm(), 0.0);
        }
        for col in key.dim()..3 {
            assert_eq!(lin.jacobians[slot].column(col).norm(), 0.0);
        }
    }
}

#[test]
fn every_factor_jacobian_matches_central_differences() {
    let near_pi = std::f64::consts::PI - 1e-3;
    for headings in [
        [0.3, -1.1, 2.0],
        [0.0, 1e-9, -1e-9],
        [near_pi, -near_pi, 1e-3],
        [-0.004, 0.009, -2.5],
    ] {
        let v = values(headings);
        for f in factors() {
            check(&f, &v);
        }
    }
}

#[test]
fn jacobians_hold_at_the_measurement_itself() {
    // At a zero residual the between factor's J_r⁻¹(0) = I branch is used.
    let v = values([0.2, 0.5, -0.4]);
    let rel = Se2::new(0.3, -1.2, 0.2).inverse_transform_point(&Vector2::new(2.1, 0.4));
    let f: Factor = Between::new(0, 1, [rel.x, rel.y, 0.3], noise3())
        .unwrap()
        .into();
    check(&f, &v);
    let r: Factor = RangeBearing::new(0, 0, 1e-3, 0.0, noise2()).unwrap().into();
    check(&r, &v);
}

#[test]
fn residual_is_whitened_and_bearing_is_wrapped() {
    let v = Values {
        poses: vec![Se2::new(0.0, 0.0, 0.0)],
        landmarks: vec![Vector2::new(-1.0, -1e-9)],
        scalars: vec![],
    };
    // True bearing ≈ −π + 1e-9; measured +π − 1e-9: the wrapped difference is tiny.
    let f = RangeBearing::new(
        0,
        0,
        1.0,
        std::f64::consts::PI - 1e-9,
        Noise::isotropic(0.1).unwrap(),
    )
    .unwrap();
    let lin = f.linearize(&v, false);
    assert!(lin.residual[1].abs() < 1e-6, "{}", lin.residual[1]);
    assert!(lin.residual[0].abs() < 1e-9);
}
