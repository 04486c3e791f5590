//! # An ill-conditioned pose graph
//!
//! [`ill_conditioned`]`(config, seed)` builds a pose graph whose information
//! entries span [`IllConditioned::decades`] orders of magnitude (twelve by
//! default), like Carlone's INTEL, whose rotation information reaches
//! 2.7e12 beside translation information near 1. Levenberg–Marquardt with an
//! unscaled `λI` stalls on such a graph: a λ large enough to tame the stiff
//! directions freezes the soft ones, and λ shrinks by at most ⅓ per
//! accepted step. Damping with the (clamped) diagonal of Ω, as our LM does,
//! is invariant to that scaling.
//!
//! The robot drives a lawn-mower pattern of `rows × columns` poses (one
//! metre apart, turning at the row ends); every edge gets its own
//! information
//!
//! ```text
//! Λ = diag(10^a, 10^a, 10^b),   a, b uniform in [0, decades]
//! ```
//!
//! drawn independently per edge, so stiff and soft edges sit side by side.
//! Measurements are the true relative poses plus noise of fixed σ
//! ([`IllConditioned::sigma_t`], [`IllConditioned::sigma_theta`]) — not the
//! σ the information claims, so the minimum is far from zero cost. Loop
//! closures join each pose to the one beside it in the previous row. The
//! start is dead reckoning, chained from the odometry (optionally with a
//! heading drift, [`IllConditioned::start_turn_bias`]); the first pose has
//! a prior of σ = 1e-3, scaled with the information
//! ([`IllConditioned::information_scale`]) so that the whole cost scales.
//!
//! ```
//! use springs_scenes::ill_conditioned::{ill_conditioned, IllConditioned};
//! let s = ill_conditioned(&IllConditioned::default(), 7);
//! let (lo, hi) = springs_scenes::ill_conditioned::information_range(&s);
//! assert!(hi / lo > 1e11);
//! assert_eq!(s.initial.poses.len(), 60);
//! ```

use springs_solver::factors::{Between, PosePrior};
use springs_solver::geometry::LieGroup;
use springs_solver::{FactorModel, Noise, Se2, Values};

use nalgebra::Matrix3;

use crate::rng::Rng;
use crate::scene::{FactorKind, Scene};

/// The shape of the graph and the spread of its information.
#[derive(Clone, Debug, PartialEq)]
pub struct IllConditioned {
    pub rows: usize,
    pub columns: usize,
    /// Orders of magnitude the information entries span.
    pub decades: f64,
    /// Every information matrix is multiplied by this: the entries lie in
    /// `[scale, scale · 10^decades]`. The minimizer does not depend on it
    /// (the cost scales with it); an unscaled `λI` does.
    pub information_scale: f64,
    /// σ of the noise on every measured translation (m).
    pub sigma_t: f64,
    /// σ of the noise on every measured rotation (rad).
    pub sigma_theta: f64,
    /// Extra turn (rad) per odometry step in the start: the start chains
    /// the odometry with every heading increment over-reported by this.
    pub start_turn_bias: f64,
}

impl Default for IllConditioned {
    fn default() -> Self {
        IllConditioned {
            rows: 6,
            columns: 10,
            decades: 12.0,
            information_scale: 1.0,
            sigma_t: 0.02,
            sigma_theta: 0.01,
            start_turn_bias: 0.0,
        }
    }
}

/// The lawn-mower truth: row r runs left to right when r is even.
fn truth(rows: usize, columns: usize) -> Values {
    let mut v = Values::new();
    for r in 0..rows {
        for c in 0..columns {
            let (x, theta) = if r.is_multiple_of(2) {
                (c as f64, 0.0)
            } else {
                ((columns - 1 - c) as f64, std::f64::consts::PI)
            };
            v.poses.push(Se2::new(x, r as f64, theta));
        }
    }
    v
}

/// Index of the pose at row `r`, column `c` of the grid (x = c).
fn at(columns: usize, r: usize, c: usize) -> usize {
    r * columns
        + if r.is_multiple_of(2) {
            c
        } else {
            columns - 1 - c
        }
}

fn measure(truth: &Values, i: usize, j: usize, cfg: &IllConditioned, rng: &mut Rng) -> [f64; 3] {
    let d = truth.poses[i].inverse().compose(&truth.poses[j]);
    [
        d.x() + rng.normal(cfg.sigma_t),
        d.y() + rng.normal(cfg.sigma_t),
        d.theta() + rng.normal(cfg.sigma_theta),
    ]
}

fn information(cfg: &IllConditioned, rng: &mut Rng) -> Noise<3> {
    let a = cfg.information_scale * libm::pow(10.0, rng.uniform_in(0.0, cfg.decades));
    let b = cfg.information_scale * libm::pow(10.0, rng.uniform_in(0.0, cfg.decades));
    Noise::from_information(Matrix3::from_diagonal(&nalgebra::Vector3::new(a, a, b)))
        .unwrap_or_else(|_| Noise::unit())
}

/// The scene for `seed` (the same on every platform). Sizes below 2 × 2
/// are raised to 2 × 2.
pub fn ill_conditioned(cfg: &IllConditioned, seed: u64) -> Scene {
    let (rows, columns) = (cfg.rows.max(2), cfg.columns.max(2));
    let truth = truth(rows, columns);
    let n = truth.poses.len();
    let mut meas = Rng::stream(seed, 1);
    let mut info = Rng::stream(seed, 2);

    let odometry: Vec<[f64; 3]> = (1..n)
        .map(|j| measure(&truth, j - 1, j, cfg, &mut meas))
        .collect();
    let mut initial = Values::new();
    initial.poses.push(truth.poses[0]);
    for z in &odometry {
        let last = initial.poses[initial.poses.len() - 1];
        initial
            .poses
            .push(last.compose(&Se2::new(z[0], z[1], z[2] + cfg.start_turn_bias)));
    }

    let mut scene = Scene::new("ill-conditioned", initial);
    let p0 = truth.poses[0].to_vector();
    let prior = Noise::isotropic(1e-3 / cfg.information_scale.sqrt());
    if let Ok(noise) = prior {
        if let Ok(f) = PosePrior::new(0, [p0.x, p0.y, p0.z], noise) {
            scene.add(f, FactorKind::Prior);
        }
    }
    for (k, z) in odometry.iter().enumerate() {
        if let Ok(f) = Between::new(k, k + 1, *z, information(cfg, &mut info)) {
            scene.add(f, FactorKind::Odometry);
        }
    }
    for r in 1..rows {
        for c in 0..columns {
            let (i, j) = (at(columns, r - 1, c), at(columns, r, c));
            let z = measure(&truth, i, j, cfg, &mut meas);
            if let Ok(f) = Between::new(i, j, z, information(cfg, &mut info)) {
                scene.add(f, FactorKind::LoopClosure);
            }
        }
    }
    scene.truth = Some(truth);
    scene
}

/// The smallest and largest diagonal information entry of the scene's
/// between factors: how many orders of magnitude it really spans.
pub fn information_range(scene: &Scene) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = 0.0f64;
    for f in scene.graph().factors() {
        if let FactorModel::Between(b) = &f.model {
            let info = b.noise.information();
            for k in 0..3 {
                lo = lo.min(info[(k, k)]);
                hi = hi.max(info[(k, k)]);
            }
        }
    }
    (lo, hi)
}
