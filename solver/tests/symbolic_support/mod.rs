//! Hand-built and synthetic graph structures shared by the `symbolic_*` and
//! `ordering_*` integration tests.
#![allow(dead_code)]

use springs_solver::symbolic::GraphStructure;
use springs_solver::Key;

/// "One landmark, seen by all": poses x0..x7 (ids 0..=7), landmark m0
/// (id 8); a prior on x0, odometry x_i–x_{i+1}, a loop closure x7–x0, and
/// one sighting of m0 from every pose.
pub fn hub() -> GraphStructure {
    let mut keys: Vec<Key> = (0..8).map(Key::Pose).collect();
    keys.push(Key::Landmark(0));
    let mut factors = vec![vec![0]];
    factors.extend((0..7).map(|i| vec![i, i + 1]));
    factors.push(vec![7, 0]);
    factors.extend((0..8).map(|i| vec![i, 8]));
    GraphStructure { keys, factors }
}

/// `n` poses in a chain with a prior on the first.
pub fn chain(n: usize) -> GraphStructure {
    let mut factors = vec![vec![0]];
    factors.extend((1..n).map(|i| vec![i - 1, i]));
    GraphStructure {
        keys: (0..n).map(Key::Pose).collect(),
        factors,
    }
}

/// A loop of `poses` poses (prior, odometry, one closure back to x0) with a
/// landmark every `spacing` poses, seen from the poses within `reach` of it
/// along the loop. Poses take ids `0..poses`, landmarks follow.
pub fn landmark_loop(poses: usize, spacing: usize, reach: usize) -> GraphStructure {
    let landmarks = poses / spacing;
    let mut keys: Vec<Key> = (0..poses).map(Key::Pose).collect();
    keys.extend((0..landmarks).map(Key::Landmark));
    let mut factors = vec![vec![0]];
    for i in 0..poses {
        if i + 1 < poses {
            factors.push(vec![i, i + 1]);
        }
        for j in 0..landmarks {
            let at = j * spacing;
            let gap = at.abs_diff(i).min(poses - at.abs_diff(i));
            if gap <= reach {
                factors.push(vec![i, poses + j]);
            }
        }
    }
    factors.push(vec![poses - 1, 0]);
    GraphStructure { keys, factors }
}

/// A small deterministic generator (SplitMix64), so the random graphs are
/// the same on every machine.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
}

/// A random pose + landmark graph: an odometry chain with a prior, a few
/// random loop closures, random sightings, an occasional scalar, and the
/// variable ids shuffled so that no ordering can rely on id order.
pub fn random_graph(seed: u64, poses: usize, landmarks: usize) -> GraphStructure {
    let mut rng = Rng::new(seed);
    let scalars = rng.below(3);
    let n = poses + landmarks + scalars;
    let mut keys: Vec<Key> = (0..poses).map(Key::Pose).collect();
    keys.extend((0..landmarks).map(Key::Landmark));
    keys.extend((0..scalars).map(Key::Scalar));
    // Shuffle: id_of[natural] = shuffled id.
    let mut id_of: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        id_of.swap(i, rng.below(i + 1));
    }
    let mut shuffled = vec![Key::Scalar(0); n];
    for (natural, &id) in id_of.iter().enumerate() {
        shuffled[id] = keys[natural];
    }
    let pose = |i: usize| id_of[i];
    let landmark = |j: usize| id_of[poses + j];
    let mut factors = vec![vec![pose(0)]];
    for i in 1..poses {
        factors.push(vec![pose(i - 1), pose(i)]);
        for _ in 0..rng.below(3) {
            if landmarks > 0 {
                factors.push(vec![pose(i), landmark(rng.below(landmarks))]);
            }
        }
    }
    for _ in 0..1 + poses / 10 {
        factors.push(vec![pose(rng.below(poses)), pose(rng.below(poses))]);
    }
    for s in 0..scalars {
        factors.push(vec![id_of[poses + landmarks + s], pose(rng.below(poses))]);
    }
    GraphStructure {
        keys: shuffled,
        factors,
    }
}
