//! "One landmark, seen by all" — see [`hub`].

use nalgebra::Vector2;
use springs_solver::Values;

use super::builder::{ring, Builder, Sigmas};
use crate::scene::{FactorKind, Scene};

/// Poses on the ring.
pub const HUB_POSES: usize = 8;

const SEED: u64 = 0x4855_4221; // "HUB!"

const SIGMAS: Sigmas = Sigmas {
    odometry: [0.05, 0.05, 0.03],
    sighting: [0.05, 0.02],
    prior: [0.01, 0.01, 0.005],
};

/// "One landmark, seen by all": the preset on which the Schur trick is the
/// worst ordering.
///
/// Eight poses on a ring of radius 3 m, odometry `xᵢ–xᵢ₊₁` (7), the loop
/// closure `x₇–x₀`, a prior on `x₀`, and one landmark at the centre sighted
/// (range–bearing) from every pose. N = 8·3 + 2 = 26 unknowns.
///
/// ```text
/// landmark first:  eliminating m₀ welds all 8 poses into a clique:
///                  28 pose pairs − 8 ring edges = 20 fill edges, L dense:
///                  nnz(L) = N(N+1)/2 = 351
/// landmark last:   x₀ … x₅ each add one edge to x₇ (x₁–x₇ … x₅–x₇) = 5 fill,
///                  nnz(L) = 6·30 + 21 + 12 + 3 = 216     (minimum degree: the same)
/// ```
///
/// Factor order: prior, then per
/// pose its odometry from the previous pose and its sighting, then the loop
/// closure.
pub fn hub() -> Scene {
    let truth = Values {
        poses: ring(HUB_POSES, 3.0),
        landmarks: vec![Vector2::zeros()],
        scalars: Vec::new(),
    };
    let mut b = Builder::new("One landmark, seen by all", truth, SEED, SIGMAS);
    b.prior(0);
    b.sighting(0, 0);
    for i in 1..HUB_POSES {
        b.between(i - 1, i, FactorKind::Odometry);
        b.sighting(i, 0);
    }
    b.between(HUB_POSES - 1, 0, FactorKind::LoopClosure);
    b.finish()
}
