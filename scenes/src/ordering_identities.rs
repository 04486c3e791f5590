//! What the naive orderings of the chapter's table cost on a loop, in
//! closed form: the six exact rows are two integers.
//!
//! The Apartment's graph is n poses in an odometry chain, the closure
//! x_{n−1}–x₀, a prior on x₀, and S sightings of L landmarks (poses 3-D,
//! landmarks 2-D, every landmark seen, each sighting a distinct pair). Let
//! fⱼ be landmark j's first sighting pose, and for pose t ≥ 1 let mₜ be the
//! lowest pose it is joined to once the landmarks are eliminated:
//! mₜ = min(t − 1, min{fⱼ : t sees j}), and m_{n−1} = 0 (the closure).
//!
//! **Poses first** (and chronological, the same order: landmarks are
//! numbered by first sighting). Eliminating xₜ joins x_{t+1}, x_{n−1} and
//! every landmark seen by x₀…xₜ; the landmarks end as one clique. So
//!
//! ```text
//! nnz(L) = 6n + 9(2n − 3) + 6(nL − Σfⱼ) + 3L + 2L(L − 1)
//! fill   = n − 3 + nL + L(L − 1)/2 − S − Σfⱼ
//! ```
//!
//! and both depend on the first sightings alone — for the Apartment
//! (n = 55, L = 12, S = 176) 5553 − 6Σf and 602 − Σf: the chapter's 4 821
//! and 480 both say Σf = 122. The flops depend on the first sightings alone
//! too: Σₜ 3wₜ² + 12wₜ + 14 with wₜ = 6 + 2cₜ, cₜ = #{j : fⱼ ≤ t}.
//!
//! **Landmarks first.** Eliminating landmark j welds the poses that see it;
//! then, eliminating the poses in order, row t of L is every pose in
//! [mₜ, t − 1] (all of them are joined to t through poses below them, along
//! the chain). Every fill edge joins two poses, so
//!
//! ```text
//! fill   = n(n − 1)/2 − n − Σmₜ           nnz(L) = nnz(Ω) + 9·fill
//! ```
//!
//! — 1430 − Σm for the Apartment: the chapter's 10 935 and 1 002 both say
//! Σm = 428. `examples/structure_search/` searches the incidence with
//! these in hand; `tests/chapter.rs` checks them against the symbolic
//! elimination on the default Apartment.

use crate::scene::{FactorKind, Scene};

/// The two integers the naive orderings' rows depend on, and the sizes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoopIncidence {
    /// n, the poses.
    pub poses: usize,
    /// L, the landmarks.
    pub landmarks: usize,
    /// S, the sightings.
    pub sightings: usize,
    /// fⱼ, by landmark index.
    pub first: Vec<usize>,
    /// mₜ, by pose (m₀ = 0).
    pub lowest: Vec<usize>,
}

/// What the closed forms predict for one [`LoopIncidence`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Predicted {
    pub poses_first_nnz_l: usize,
    pub poses_first_fill: usize,
    pub landmarks_first_fill: usize,
    /// nnz(Ω) + 9·fill, nnz(Ω) = 15n + 3L + 6S (diagonal blocks, the
    /// chain and the closure, the sightings).
    pub landmarks_first_nnz_l: usize,
}

impl LoopIncidence {
    /// The incidence of a scene's sightings, or `None` when a landmark is
    /// never seen or a pose lies outside the scene.
    pub fn of(scene: &Scene) -> Option<Self> {
        let poses = scene.initial.poses.len();
        let mut seen: Vec<Vec<usize>> = vec![Vec::new(); scene.initial.landmarks.len()];
        for k in scene.indices_of(FactorKind::Sighting) {
            let info = scene.info(k)?;
            let (j, t) = (info.landmark()?, info.poses().next()?);
            if t >= poses {
                return None;
            }
            seen.get_mut(j)?.push(t);
        }
        Self::from_sightings(poses, &seen)
    }

    /// The incidence of `poses` poses where landmark j is seen from the
    /// poses `seen[j]` (in any order), or `None` when a landmark is never
    /// seen, a pose is out of range or there are fewer than two poses.
    pub fn from_sightings(poses: usize, seen: &[Vec<usize>]) -> Option<Self> {
        let first = seen
            .iter()
            .map(|s| s.iter().copied().min())
            .collect::<Option<Vec<usize>>>()?;
        if poses < 2 || seen.iter().flatten().any(|&t| t >= poses) {
            return None;
        }
        let mut lowest: Vec<usize> = (0..poses).map(|t| t.saturating_sub(1)).collect();
        lowest[poses - 1] = 0;
        for (s, &f) in seen.iter().zip(&first) {
            for &t in s {
                lowest[t] = lowest[t].min(f);
            }
        }
        Some(LoopIncidence {
            poses,
            landmarks: seen.len(),
            sightings: seen.iter().map(Vec::len).sum(),
            first,
            lowest,
        })
    }

    /// Σfⱼ.
    pub fn first_sum(&self) -> usize {
        self.first.iter().sum()
    }

    /// Σmₜ.
    pub fn lowest_sum(&self) -> usize {
        self.lowest.iter().sum()
    }

    /// The closed forms of the module doc.
    pub fn predicted(&self) -> Predicted {
        Predicted::of(
            self.poses,
            self.landmarks,
            self.sightings,
            self.first_sum(),
            self.lowest_sum(),
        )
    }
}

impl Predicted {
    /// The closed forms for n poses, L landmarks, S sightings, Σfⱼ and Σmₜ.
    pub fn of(n: usize, l: usize, s: usize, first_sum: usize, lowest_sum: usize) -> Self {
        let f = first_sum;
        let landmarks_first_fill = (n * (n - 1) / 2 - n).saturating_sub(lowest_sum);
        Predicted {
            poses_first_nnz_l: (6 * n + 9 * (2 * n - 3) + 6 * n * l + 3 * l + 2 * l * (l - 1))
                .saturating_sub(6 * f),
            poses_first_fill: (n - 3 + n * l + l * (l - 1) / 2).saturating_sub(s + f),
            landmarks_first_fill,
            landmarks_first_nnz_l: 15 * n + 3 * l + 6 * s + 9 * landmarks_first_fill,
        }
    }
}
