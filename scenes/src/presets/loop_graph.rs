//! "Loop graph" — see [`loop_graph`].

use springs_solver::{Se2, Values};

use super::builder::{ring, Builder, Sigmas};
use crate::scene::{FactorKind, Scene};

/// Poses on the loop.
pub const LOOP_POSES: usize = 20;
/// Landmarks around it.
pub const LOOP_LANDMARKS: usize = LOOP_POSES / 2;

const SEED: u64 = 0x4C4F_4F50; // "LOOP"

const SIGMAS: Sigmas = Sigmas {
    odometry: [0.05, 0.05, 0.02],
    sighting: [0.05, 0.02],
    prior: [0.01, 0.01, 0.005],
};

/// The poses that sight landmark `j`.
pub fn loop_observers(j: usize) -> Vec<usize> {
    let n = LOOP_POSES;
    let mut poses = vec![(2 * j) % n, (2 * j + 1) % n];
    if j.is_multiple_of(2) {
        poses.push((2 * j + 2) % n);
    }
    poses
}

/// "Loop graph": a pose loop whose landmarks are each seen from two or three
/// consecutive poses — the shape on which the Schur trick wins (exercise 4).
///
/// Twenty poses on a ring of radius 4 m, odometry `xᵢ–xᵢ₊₁` (19), the loop
/// closure `x₁₉–x₀`, a prior on `x₀`; ten landmarks on a ring of radius 6 m,
/// landmark `mⱼ` outside pose `x₂ⱼ₊₁`, sighted from `x₂ⱼ, x₂ⱼ₊₁` and, for even
/// j, also `x₂ⱼ₊₂` (indices mod 20).
///
/// Why landmarks-first wins here: eliminating `mⱼ` first only joins poses at
/// most two steps apart — at most one fill edge `x₂ⱼ–x₂ⱼ₊₂` per landmark, and
/// the pose loop left behind is a narrow band. Eliminating poses first
/// (chronological: poses in time, then landmarks) drags every landmark
/// along: eliminating `xᵢ` joins its landmarks to `xᵢ₊₁` and to `x₁₉` (the
/// loop closure), so by the end every landmark is tied to the last pose and
/// to each other — a dense landmark block at the bottom of L. The rule of
/// thumb "landmarks first" is about this shape: few observers per landmark.
/// On [`hub`](super::hub) one landmark has eight observers and the rule
/// fails.
///
/// Factor order: prior, then per pose its odometry
/// from the previous pose and its sightings (by landmark), then the loop
/// closure.
pub fn loop_graph() -> Scene {
    let poses = ring(LOOP_POSES, 4.0);
    let landmarks = (0..LOOP_LANDMARKS)
        .map(|j| {
            let x: Se2 = poses[2 * j + 1];
            x.translation() * 1.5
        })
        .collect();
    let truth = Values {
        poses,
        landmarks,
        scalars: Vec::new(),
    };
    let mut seen_from: Vec<Vec<usize>> = vec![Vec::new(); LOOP_POSES];
    for j in 0..LOOP_LANDMARKS {
        for i in loop_observers(j) {
            seen_from[i].push(j);
        }
    }
    let mut b = Builder::new("Loop graph", truth, SEED, SIGMAS);
    b.prior(0);
    for (i, landmarks) in seen_from.iter().enumerate() {
        if i > 0 {
            b.between(i - 1, i, FactorKind::Odometry);
        }
        for &j in landmarks {
            b.sighting(i, j);
        }
    }
    b.between(LOOP_POSES - 1, 0, FactorKind::LoopClosure);
    b.finish()
}
