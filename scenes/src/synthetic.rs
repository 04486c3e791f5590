//! # A synthetic loop of any size
//!
//! [`synthetic_loop`]`(n, seed)` simulates a robot driving once around a
//! closed, gently lobed track (`r(φ) = R(1 + 0.15 sin 3φ)`, `R = n/2π` m, so
//! poses are about 1 m apart) past landmarks, and returns the [`Scene`]:
//! graph, dead-reckoned initial values, truth and ledger. It is the graph of
//! exercise 7 ("ordering, measured"): it grows linearly with `n`, every
//! landmark is local, and only the loop closes it, so nnz(L) under each
//! ordering can be plotted against size.
//!
//! | part | rule |
//! |---|---|
//! | poses | `xᵢ` at `φᵢ = 2πi/n`, heading along the track |
//! | odometry | `xᵢ–xᵢ₊₁`, σ = (0.02 m, 0.02 m, 1e-4 rad) — a good gyro, see below |
//! | landmarks | one per [`LANDMARK_EVERY`] = 3 poses, alternately left and right of the track, 2.5 ± 0.5 m off it |
//! | sightings | range–bearing from every pose within [`SENSOR_RANGE`] = 3.5 m (≈ 5 poses per landmark), σ = (0.05 m, 0.01 rad) |
//! | loop closures | `x_{n−1−k}–x_k` for k < [`LOOP_CLOSURES`] = 3: the return to the start |
//! | prior | on `x₀`, at its true value, σ = (0.01 m, 0.01 m, 0.001 rad) |
//!
//! Landmarks near the start are also seen on the way back, so the loop
//! closes through them as well. Factors are in the order a robot makes them:
//! the prior, then per pose its odometry and sightings, then the closures —
//! so the chronological ordering is the robot's.
//!
//! **Why so good a gyro.** Dead reckoning's heading error is a random walk,
//! σ_θ·√n at the end of the loop, and the loop's radius grows with n, so the
//! position error of the initial values grows like σ_θ·n^{3/2}. With
//! σ_θ = 1e-4 rad per metre the 10,000-pose loop starts ≈ 24 m RMSE from the
//! truth and LM from dead reckoning converges in ≈ 30 iterations; with a more
//! ordinary 2e-3 rad it starts 440 m off and LM, bending a 10 km arc in
//! tangent-space steps, crawls for hundreds of iterations. (The
//! landmarks do not help there: each is seen only locally.)
//!
//! Generation is O(n): each landmark checks only the poses within ±4 of the
//! one it was placed by. Randomness comes from [`Rng`]
//! streams of `seed`: the same `(n, seed)` gives the same scene, bit for bit,
//! on every platform.
//!
//! ```
//! use springs_scenes::synthetic::synthetic_loop;
//! let s = synthetic_loop(500, 7);
//! assert_eq!(s.initial.poses.len(), 500);
//! assert_eq!(s.initial.landmarks.len(), 500 / 3);
//! assert_eq!(s, synthetic_loop(500, 7));
//! ```

use std::f64::consts::TAU;

use nalgebra::Vector2;
use springs_solver::geometry::{atan2, sin_cos};
use springs_solver::{Se2, Values};

use crate::presets::builder::{Builder, Sigmas};
use crate::rng::Rng;
use crate::scene::{FactorKind, Scene};

/// One landmark is placed for every this many poses.
pub const LANDMARK_EVERY: usize = 3;
/// A pose sights every landmark within this range, in metres.
pub const SENSOR_RANGE: f64 = 3.5;
/// Loop closures between the last poses and the first.
pub const LOOP_CLOSURES: usize = 3;

/// Distance of a landmark from the track: 2.5 ± 0.5 m.
const OFFSET: f64 = 2.5;
const OFFSET_JITTER: f64 = 0.5;
/// Along-track jitter of a landmark, ± metres.
const ALONG_JITTER: f64 = 0.5;
/// Poses either side of a landmark's own pose that may see it.
const WINDOW: usize = 4;
/// Purpose of the stream that places landmarks (the builder uses 1 and 2).
const PLACEMENT_STREAM: u64 = 3;

const SIGMAS: Sigmas = Sigmas {
    odometry: [0.02, 0.02, 0.0001],
    sighting: [0.05, 0.01],
    prior: [0.01, 0.01, 0.001],
};

/// The track point at angle `phi` for a loop of `n` poses.
fn track(phi: f64, n: usize) -> Vector2<f64> {
    let radius = n as f64 / TAU * (1.0 + 0.15 * sin_cos(3.0 * phi).0);
    let (s, c) = sin_cos(phi);
    Vector2::new(radius * c, radius * s)
}

/// True poses: on the track, heading along the chord from the previous
/// track point to the next.
fn poses(n: usize) -> Vec<Se2> {
    let phi = |i: f64| TAU * i / n as f64;
    (0..n)
        .map(|i| {
            let p = track(phi(i as f64), n);
            let ahead = track(phi(i as f64 + 1.0), n) - track(phi(i as f64 - 1.0), n);
            Se2::new(p.x, p.y, atan2(ahead.y, ahead.x))
        })
        .collect()
}

/// A landmark beside pose `a`, on side `side` (±1), jittered; and the poses
/// (sorted, without repeats) that see it.
fn place(poses: &[Se2], a: usize, side: f64, rng: &mut Rng) -> (Vector2<f64>, Vec<usize>) {
    let n = poses.len();
    let x = poses[a];
    let off = side * (OFFSET + rng.uniform_in(-OFFSET_JITTER, OFFSET_JITTER));
    let along = rng.uniform_in(-ALONG_JITTER, ALONG_JITTER);
    let m = x.transform_point(&Vector2::new(along, off));
    let mut seen: Vec<usize> = (0..=2 * WINDOW)
        .map(|k| (a + n * (WINDOW / n + 1) + k - WINDOW) % n)
        .filter(|&i| (poses[i].translation() - m).norm() <= SENSOR_RANGE)
        .collect();
    seen.sort_unstable();
    seen.dedup();
    (m, seen)
}

/// A loop of `n_poses` poses with landmarks, odometry, loop closures and a
/// prior; see the [module docs](self). Small `n` degrade gracefully: `0` is
/// an empty scene, and closures and landmarks appear as `n` allows
/// (closures need `n ≥ 2·LOOP_CLOSURES + 2`).
pub fn synthetic_loop(n_poses: usize, seed: u64) -> Scene {
    let n = n_poses;
    let truth_poses = poses(n);
    let mut rng = Rng::stream(seed, PLACEMENT_STREAM);
    let mut landmarks = Vec::with_capacity(n / LANDMARK_EVERY);
    let mut seen_from: Vec<Vec<usize>> = vec![Vec::new(); n];
    for l in 0..n / LANDMARK_EVERY {
        let side = if l.is_multiple_of(2) { 1.0 } else { -1.0 };
        let (m, seen) = place(&truth_poses, l * LANDMARK_EVERY, side, &mut rng);
        for i in seen {
            seen_from[i].push(l);
        }
        landmarks.push(m);
    }
    let truth = Values {
        poses: truth_poses,
        landmarks,
        scalars: Vec::new(),
    };
    let name = format!("Synthetic loop ({n} poses, seed {seed})");
    let mut b = Builder::new(&name, truth, seed, SIGMAS);
    if n == 0 {
        return b.finish();
    }
    b.prior(0);
    for (i, seen) in seen_from.iter().enumerate() {
        if i > 0 {
            b.between(i - 1, i, FactorKind::Odometry);
        }
        for &l in seen {
            b.sighting(i, l);
        }
    }
    if n >= 2 * LOOP_CLOSURES + 2 {
        for k in 0..LOOP_CLOSURES {
            b.between(n - 1 - k, k, FactorKind::LoopClosure);
        }
    }
    b.finish()
}
