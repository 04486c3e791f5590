//! Small SE(2) graphs shared by the integration tests.
#![allow(dead_code)]

use nalgebra::Vector2;
use springs_solver::factors::{Between, PosePrior, RangeBearing};
use springs_solver::{FactorGraph, LieGroup, Noise, Se2, Values};

/// A square loop of `n` poses with odometry, one loop closure, a prior and
/// two landmarks, measured exactly from `truth` and started from a
/// perturbed copy.
pub fn square_loop(n: usize) -> (FactorGraph, Values, Values) {
    let mut truth = Values::new();
    for i in 0..n {
        let a = i as f64 / n as f64 * std::f64::consts::TAU;
        truth.poses.push(Se2::new(
            3.0 * a.cos(),
            3.0 * a.sin(),
            a + std::f64::consts::FRAC_PI_2,
        ));
    }
    truth.landmarks = vec![Vector2::new(0.5, 0.2), Vector2::new(4.0, 1.0)];
    let odo = Noise::from_sigmas([0.05, 0.05, 0.02]).unwrap();
    let mut g = FactorGraph::new();
    g.add(
        PosePrior::new(
            0,
            truth.poses[0].to_vector().into(),
            Noise::isotropic(0.01).unwrap(),
        )
        .unwrap(),
    );
    for i in 0..n {
        let j = (i + 1) % n;
        let z = truth.poses[i]
            .inverse()
            .compose(&truth.poses[j])
            .to_vector();
        g.add(Between::new(i, j, z.into(), odo).unwrap());
    }
    let rb = Noise::from_sigmas([0.1, 0.02]).unwrap();
    for (i, x) in truth.poses.iter().enumerate() {
        for (l, m) in truth.landmarks.iter().enumerate() {
            if (i + l) % 2 == 0 {
                let d = x.inverse_transform_point(m);
                g.add(RangeBearing::new(i, l, d.norm(), d.y.atan2(d.x), rb).unwrap());
            }
        }
    }
    let mut init = truth.clone();
    for (i, x) in init.poses.iter_mut().enumerate() {
        let k = i as f64;
        *x = x.retract(&nalgebra::Vector3::new(
            0.1 * (k * 1.3).sin(),
            -0.08 * (k * 0.7).cos(),
            0.05 * (k * 2.1).sin(),
        ));
    }
    for m in &mut init.landmarks {
        *m += Vector2::new(0.3, -0.2);
    }
    (g, init, truth)
}
