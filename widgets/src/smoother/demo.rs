//! A small hand-built smoother state: 12 poses once around an island in a
//! room, 3 corner reflectors, one false loop closure (through the island),
//! ellipses on. The golden PNGs render
//! it (`tests/golden/cases/smoother.rs`), and the wasm tests render the same
//! cases to prove the pixels match.
//!
//! The numbers are made up but shaped like the chapter's: odometry with a
//! turn bias, an estimate early in Levenberg–Marquardt with the injected
//! closure still screaming at 35σ, and J falling from 3780 with one rejected
//! trial.

use super::{Layers, Pose, SmootherView, Spring, SpringKind, Trial};
use crate::format::subscript as sub;

const N: usize = 12;

const W: f64 = 5.2;
const H: f64 = 3.0;
const R: f64 = 0.9;

/// The pose at arc length `s` along a rounded rectangle W × H with corner
/// radius R, counter-clockwise from the bottom-left end of the bottom edge.
fn on_loop(s: f64) -> Pose {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (a, b) = (W - 2.0 * R, H - 2.0 * R);
    let q = FRAC_PI_2 * R;
    let perimeter = 2.0 * (a + b) + 4.0 * q;
    let mut s = s - perimeter * libm::floor(s / perimeter);
    // Four straights, each followed by a quarter turn.
    let legs = [
        ([R, 0.0], 0.0, a, [W - R, R]),
        ([W, R], FRAC_PI_2, b, [W - R, H - R]),
        ([W - R, H], PI, a, [R, H - R]),
        ([0.0, H - R], -FRAC_PI_2, b, [R, R]),
    ];
    for (start, heading, len, center) in legs {
        let (c, sn) = (libm::cos(heading), libm::sin(heading));
        if s <= len {
            return Pose::new(start[0] + c * s, start[1] + sn * s, heading);
        }
        s -= len;
        if s <= q {
            let phi = heading - FRAC_PI_2 + s / R;
            let p = [
                center[0] + R * libm::cos(phi),
                center[1] + R * libm::sin(phi),
            ];
            return Pose::new(p[0], p[1], wrap(heading + s / R));
        }
        s -= q;
    }
    Pose::new(R, 0.0, 0.0)
}

fn truth() -> Vec<Pose> {
    let (a, b) = (W - 2.0 * R, H - 2.0 * R);
    let perimeter = 2.0 * (a + b) + 2.0 * std::f64::consts::PI * R;
    let step = perimeter / N as f64;
    (0..N).map(|i| on_loop(0.35 + step * i as f64)).collect()
}

/// Chains the true relative motions with a 3.5% turn bias and a 2% scale
/// error: drift, not noise.
fn dead_reckoning(truth: &[Pose]) -> Vec<Pose> {
    let mut out = vec![truth[0]];
    for w in truth.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (c, s) = (libm::cos(a.heading), libm::sin(a.heading));
        let (dx, dy) = (b.position[0] - a.position[0], b.position[1] - a.position[1]);
        let (fx, fy) = (c * dx + s * dy, -s * dx + c * dy);
        let dth = wrap(b.heading - a.heading) * 1.035 + 0.02;
        let last = out[out.len() - 1];
        let (c, s) = (libm::cos(last.heading), libm::sin(last.heading));
        let (fx, fy) = (1.02 * fx, 1.02 * fy);
        out.push(Pose::new(
            last.position[0] + c * fx - s * fy,
            last.position[1] + s * fx + c * fy,
            wrap(last.heading + dth),
        ));
    }
    out
}

fn wrap(a: f64) -> f64 {
    libm::atan2(libm::sin(a), libm::cos(a))
}

/// Along-track σ, cross-track σ: uncertainty grows away from the prior at
/// pose 0 and shrinks again towards the loop closure at pose 11.
fn pose_covariance(i: usize, heading: f64) -> [[f64; 2]; 2] {
    let f = (i * (N - i)) as f64 / (N * N) as f64;
    let along = 0.03 + 0.22 * f;
    let cross = 1.7 * along;
    rotated(along * along, cross * cross, heading)
}

/// R(φ) diag(a, b) R(φ)ᵀ.
fn rotated(a: f64, b: f64, phi: f64) -> [[f64; 2]; 2] {
    let (c, s) = (libm::cos(phi), libm::sin(phi));
    let xx = a * c * c + b * s * s;
    let yy = a * s * s + b * c * c;
    let xy = (a - b) * c * s;
    [[xx, xy], [xy, yy]]
}

/// The demo state; see the module docs.
pub fn small_loop() -> SmootherView {
    let truth = truth();
    let dead_reckoning = dead_reckoning(&truth);
    // The estimate: near the truth, pulled a little towards the false
    // closure between x3 and x8 across the room.
    let bend = [
        (0.0, 0.0),
        (0.02, 0.01),
        (0.05, 0.07),
        (0.06, 0.16),
        (0.03, 0.10),
        (-0.02, 0.03),
        (-0.05, -0.04),
        (-0.06, -0.12),
        (-0.04, -0.21),
        (-0.01, -0.11),
        (0.02, -0.04),
        (0.01, -0.01),
    ];
    let estimate: Vec<Pose> = truth
        .iter()
        .zip(bend)
        .enumerate()
        .map(|(i, (p, (dx, dy)))| {
            let twist = 0.05 * libm::sin(i as f64 * 1.3);
            Pose::new(p.position[0] + dx, p.position[1] + dy, p.heading + twist)
        })
        .collect();
    // Corner reflectors in three of the room's corners.
    let landmarks_truth = vec![[-0.9, -0.9], [6.1, 3.9], [-0.9, 3.9]];
    let landmarks = vec![[-0.84, -0.83], [5.98, 3.78], [-0.78, 3.8]];

    let pos = |i: usize| estimate[i].position;
    let mut springs = vec![Spring::new(
        pos(0),
        pos(0),
        SpringKind::Prior,
        0.1,
        "prior on $x$₀",
    )];
    let odo_e = [0.4, 0.7, 1.6, 2.4, 1.1, 0.5, 0.6, 1.9, 2.8, 1.2, 0.5];
    for (i, e) in odo_e.into_iter().enumerate() {
        let label = format!("odometry $x${}→$x${}", sub(i), sub(i + 1));
        springs.push(Spring::new(
            pos(i),
            pos(i + 1),
            SpringKind::Odometry,
            e,
            &label,
        ));
    }
    let loop_label = format!("loop closure $x${}–$x${}", sub(11), sub(0));
    springs.push(Spring::new(
        pos(11),
        pos(0),
        SpringKind::LoopClosure,
        0.8,
        &loop_label,
    ));
    let false_label = format!("loop closure $x${}–$x${}", sub(3), sub(8));
    springs.push(Spring::new(
        pos(3),
        pos(8),
        SpringKind::FalseClosure,
        35.2,
        &false_label,
    ));
    let sightings: [(usize, usize, f64); 10] = [
        (10, 0, 0.3),
        (11, 0, 0.6),
        (0, 0, 0.4),
        (1, 0, 1.4),
        (4, 1, 0.9),
        (5, 1, 1.1),
        (6, 1, 2.2),
        (7, 2, 0.5),
        (8, 2, 0.7),
        (9, 2, 0.2),
    ];
    for (x, l, e) in sightings {
        let label = format!("sighting $x${}→$m${}", sub(x), sub(l));
        springs.push(Spring::new(
            pos(x),
            landmarks[l],
            SpringKind::Sighting,
            e,
            &label,
        ));
    }

    let pose_covariances = estimate
        .iter()
        .enumerate()
        .map(|(i, p)| Some(pose_covariance(i, p.heading)))
        .collect();
    let landmark_covariances = vec![
        Some(rotated(0.004, 0.012, 1.2)),
        Some(rotated(0.006, 0.02, -0.5)),
        Some(rotated(0.005, 0.015, 0.3)),
    ];
    let trials = [
        (9120.0, false),
        (1520.0, true),
        (599.0, true),
        (161.0, true),
    ]
    .into_iter()
    .chain([(117.0, true), (116.5, true)])
    .map(|(cost, accepted)| Trial { cost, accepted })
    .collect();

    // The room, and an island the robot drives around.
    let (x0, y0, x1, y1) = (-0.9, -0.9, 6.1, 3.9);
    let walls = vec![
        [[x0, y0], [x1, y0]],
        [[x1, y0], [x1, y1]],
        [[x1, y1], [x0, y1]],
        [[x0, y1], [x0, y0]],
        [[1.7, 1.5], [3.5, 1.5]],
    ];

    SmootherView {
        walls,
        truth,
        dead_reckoning,
        estimate,
        landmarks_truth,
        landmarks,
        springs,
        pose_covariances,
        landmark_covariances,
        ellipse_sigma: 2.0,
        initial_cost: Some(3780.0),
        trials,
        layers: Layers {
            ellipses: true,
            ..Layers::default()
        },
        hovered: None,
        world: None,
        theme: crate::canvas::Theme::Light,
    }
}

/// The demo at phone width: the panel becomes a strip under the map, the
/// tensest odometry spring is hovered, ellipses are off.
pub fn narrow_hover() -> SmootherView {
    let mut s = small_loop();
    s.layers.ellipses = false;
    s.hovered = s
        .springs
        .iter()
        .position(|k| k.kind == SpringKind::Odometry && k.e > 2.0);
    s
}

/// The robust ending: under Geman–McClure the map is back on the truth, and
/// the false closure still screams at 34.7σ with weight 0.00002 — drawn
/// faded, because nobody is listening.
pub fn robust_ending() -> SmootherView {
    let mut s = small_loop();
    for (est, truth) in s.estimate.iter_mut().zip(&s.truth) {
        est.position = [
            0.985 * truth.position[0] + 0.015 * est.position[0],
            0.985 * truth.position[1] + 0.015 * est.position[1],
        ];
    }
    let moved = small_loop();
    for sp in &mut s.springs {
        // Re-attach each spring to what it was attached to, moved.
        let reattach = |p: [f64; 2]| -> [f64; 2] {
            let at = |q: [f64; 2]| q[0] == p[0] && q[1] == p[1];
            if let Some(i) = moved.estimate.iter().position(|e| at(e.position)) {
                return s.estimate[i].position;
            }
            p
        };
        sp.from = reattach(sp.from);
        sp.to = reattach(sp.to);
        match sp.kind {
            SpringKind::FalseClosure => {
                sp.e = 34.7;
                sp.weight = 0.00002;
            }
            _ => sp.e *= 0.45,
        }
    }
    s.trials.extend(
        [(112.0, true), (96.4, true), (95.9, true)]
            .map(|(cost, accepted)| Trial { cost, accepted }),
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_has_the_advertised_shape() {
        let s = small_loop();
        assert_eq!((s.estimate.len(), s.landmarks.len()), (12, 3));
        let falses = s
            .springs
            .iter()
            .filter(|k| k.kind == SpringKind::FalseClosure);
        assert_eq!(falses.count(), 1);
        assert_eq!(
            s.springs[s.worst_spring().unwrap()].kind,
            SpringKind::FalseClosure
        );
    }

    #[test]
    fn dead_reckoning_drifts() {
        let s = small_loop();
        let (a, b) = (s.truth[N - 1].position, s.dead_reckoning[N - 1].position);
        let drift = libm::hypot(a[0] - b[0], a[1] - b[1]);
        assert!(drift > 0.4 && drift < 2.0, "drift {drift}");
    }
}
