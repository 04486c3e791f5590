//! "Chain" — see [`chain`].

use springs_solver::geometry::{sin_cos, wrap_angle};
use springs_solver::{Se2, Values};

use super::builder::{Builder, Sigmas};
use crate::scene::{FactorKind, Scene};

const SEED: u64 = 0x4348_4149; // "CHAI"

const SIGMAS: Sigmas = Sigmas {
    odometry: [0.05, 0.05, 0.02],
    sighting: [0.05, 0.02],
    prior: [0.01, 0.01, 0.005],
};

/// How far the initial values start from dead reckoning (x, y, θ).
const START_JITTER: [f64; 3] = [0.1, 0.1, 0.05];

/// "Chain": odometry alone, with a prior — the tridiagonal case.
///
/// `n` poses along a gently curving path 1 m apart, odometry `xᵢ–xᵢ₊₁`, a
/// prior on `x₀` (at the truth, where dead reckoning starts). Ω is block
/// tridiagonal, and eliminating chronologically creates no fill at all: when
/// `xᵢ` goes, its only live neighbour is `xᵢ₊₁`, already adjacent. So
/// nnz(L) = nnz(Ω) = 6n + 9(n − 1).
///
/// A chain has no redundancy, so its optimum is dead reckoning itself
/// ([`Scene::dead_reckoning`]); the initial values are dead reckoning
/// jittered by σ = (0.1 m, 0.1 m, 0.05 rad) per pose, so that an optimizer
/// has work to do. `chain(0)` is an empty scene (no variables, no factors —
/// a solver refuses it as empty); `chain(1)` is a single pose with its prior.
pub fn chain(n: usize) -> Scene {
    // Heading turns by 0.1·sin(i/5) rad per step: a gentle S, never a loop.
    let mut poses = Vec::with_capacity(n);
    let mut x = Se2::new(0.0, 0.0, 0.0);
    for i in 0..n {
        poses.push(x);
        let turn = 0.1 * sin_cos(i as f64 / 5.0).0;
        let step = Se2::new(1.0, 0.0, wrap_angle(turn));
        x = springs_solver::LieGroup::compose(&x, &step);
    }
    let truth = Values {
        poses,
        landmarks: Vec::new(),
        scalars: Vec::new(),
    };
    let mut b = Builder::new("Chain", truth, SEED, SIGMAS);
    if n > 0 {
        b.prior(0);
    }
    for i in 1..n {
        b.between(i - 1, i, FactorKind::Odometry);
    }
    b.finish_jittered(START_JITTER, SEED)
}
