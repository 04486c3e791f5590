//! Every analytic Jacobian against central differences of the ⊞
//! perturbation ([`check_jacobians`]), at generic and near-degenerate
//! points, and the checker's own refusals.

#[path = "common/every_factor.rs"]
mod every_factor;

use every_factor::{noise2, noise3, values, HEADINGS};
use nalgebra::Vector2;
use springs_solver::factors::{check_jacobians, Between, JacobianMismatch, RangeBearing};
use springs_solver::{Factor, Key, Noise, Se2, Values};

#[test]
fn every_factor_jacobian_matches_central_differences() {
    every_factor::check_every_factor();
}

#[test]
fn the_check_fails_where_a_jacobian_is_not_finite() {
    // A range–bearing factor with its landmark on the pose: the bearing's
    // Jacobian divides by the range, 0.
    let v = Values {
        poses: vec![Se2::new(1.0, 2.0, 0.3)],
        landmarks: vec![Vector2::new(1.0, 2.0)],
        scalars: vec![],
    };
    let f: Factor = RangeBearing::new(0, 0, 1.0, 0.2, noise2()).unwrap().into();
    let e = check_jacobians(&f, &v).unwrap_err();
    assert!(
        matches!(
            e,
            JacobianMismatch::Entry {
                factor: "range–bearing",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().starts_with("range–bearing: ∂r["), "{e}");
}

#[test]
fn the_check_names_a_variable_the_values_lack() {
    let f: Factor = Between::new(0, 3, [1.0, 0.0, 0.0], noise3())
        .unwrap()
        .into();
    let e = check_jacobians(&f, &values(HEADINGS[0])).unwrap_err();
    assert_eq!(
        e,
        JacobianMismatch::MissingVariable {
            variable: Key::Pose(3)
        }
    );
    assert_eq!(e.to_string(), "the values hold no x3");
}

#[test]
fn jacobians_hold_at_the_measurement_itself() {
    // At a zero residual the between factor's J_r⁻¹(0) = I branch is used.
    let v = values([0.2, 0.5, -0.4]);
    let rel = Se2::new(0.3, -1.2, 0.2).inverse_transform_point(&Vector2::new(2.1, 0.4));
    let f: Factor = Between::new(0, 1, [rel.x, rel.y, 0.3], noise3())
        .unwrap()
        .into();
    assert_eq!(check_jacobians(&f, &v), Ok(()));
    let r: Factor = RangeBearing::new(0, 0, 1e-3, 0.0, noise2()).unwrap().into();
    assert_eq!(check_jacobians(&r, &v), Ok(()));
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
