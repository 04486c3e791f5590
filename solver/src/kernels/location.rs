//! The price of redescending, in one unknown: w15.4's robust location
//! problem.
//!
//! A few inliers `zᵢ` near 0 and one outlier `o` at a distance, all with
//! σ = 1, so `x − zᵢ` is already a whitened residual. The estimate
//! minimizes the total cost
//!
//! ```text
//! C(x) = Σᵢ ρ(x − zᵢ)        (the outlier is one of the zᵢ)
//! ```
//!
//! A convex ρ gives C one minimum. A redescending ρ, once the outlier is
//! far enough out, gives C a second one sitting on the outlier: there the
//! inliers are all saturated and only the outlier still pulls.
//!
//! **IRLS** in one unknown is exact: the weighted normal equation
//! `Σ wᵢ (x − zᵢ) = 0` is solved by the weighted mean,
//!
//! ```text
//! x ← Σ wᵢ zᵢ / Σ wᵢ,        wᵢ = w(x − zᵢ) at the current x,
//! ```
//!
//! and for every kernel here (w non-increasing in e) each step is a
//! majorize–minimize step, so C never increases and IRLS settles in the
//! basin it starts in.
//!
//! **Graduated non-convexity** ([`Location::gnc`]) starts from the
//! least-squares mean, whatever the start, takes μ₀ from the largest
//! residual there, and at each μ runs IRLS on the surrogate from the
//! previous estimate ([`GncFamily`] has the schedule). Its frames are what
//! w15.4 animates.
//!
//! ```
//! use springs_solver::kernels::{GncFamily, IrlsConfig, Kernel, Location, Scale};
//! let problem = Location::demo(12.0).unwrap();
//! let gm = Kernel::geman_mcclure(1.0).unwrap();
//! // Started next to the outlier, IRLS on Geman–McClure stays with it…
//! let path = problem.irls(&gm, 9.0, &IrlsConfig::default());
//! assert!((path.last().unwrap() - 12.0).abs() < 0.1);
//! // …while GNC from the same start ends among the inliers.
//! let frames = problem.gnc(GncFamily::GemanMcClure, Scale::new(1.0).unwrap(), 9.0, &IrlsConfig::default());
//! assert!(frames.last().unwrap().estimate.abs() < 0.5);
//! ```

use std::fmt;

use super::{GncFamily, Kernel, Scale, MU_STEP};

/// The figure's inliers, in σ: five readings with mean 0.
pub const DEMO_INLIERS: [f64; 5] = [-1.2, -0.5, 0.1, 0.6, 1.0];

/// The largest |z| accepted, in σ (keeps every square finite).
pub const MAX_ABS: f64 = 1e6;

/// At most this many observations.
pub const MAX_POINTS: usize = 64;

/// How long IRLS runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrlsConfig {
    pub max_iterations: usize,
    /// Stop when a step moves x by less than `tolerance · (1 + |x|)`.
    pub tolerance: f64,
}

impl Default for IrlsConfig {
    fn default() -> Self {
        IrlsConfig {
            max_iterations: 200,
            tolerance: 1e-10,
        }
    }
}

/// Why a location problem was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum LocationError {
    /// No inliers, or more than `MAX_POINTS` (64) observations.
    Count { points: usize },
    /// An observation that is not finite or beyond ±`MAX_ABS` (10⁶σ).
    BadValue { index: usize, value: f64 },
}

impl fmt::Display for LocationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LocationError::Count { points } => write!(
                f,
                "a location problem needs 1 to {} inliers plus the outlier, not {points} points",
                MAX_POINTS - 1
            ),
            LocationError::BadValue { index, value } => write!(
                f,
                "observation {index} is {value}: it must be a finite number within ±{MAX_ABS}σ"
            ),
        }
    }
}

impl std::error::Error for LocationError {}

/// One stage of graduated non-convexity: one μ of the schedule, shown as
/// one frame of w15.4's animation.
#[derive(Clone, Debug, PartialEq)]
pub struct GncStage {
    /// The surrogate's μ; `None` for the least-squares frames that open the
    /// animation (the start, then the mean).
    pub mu: Option<f64>,
    /// The kernel whose total cost this frame shows (L2, then surrogates).
    pub kernel: Kernel,
    /// The estimate at the end of the frame.
    pub estimate: f64,
    /// IRLS iterates within the frame, from the previous estimate to this one.
    pub path: Vec<f64>,
    /// Each observation's weight under `kernel` at `estimate` (the outlier last).
    pub weights: Vec<f64>,
}

/// Inliers and one outlier, in σ.
#[derive(Clone, Debug, PartialEq)]
pub struct Location {
    points: Vec<f64>,
}

impl Default for Location {
    /// [`DEMO_INLIERS`] and an outlier at 12σ.
    fn default() -> Self {
        Location {
            points: DEMO_INLIERS.iter().copied().chain([12.0]).collect(),
        }
    }
}

impl Location {
    /// Inliers and the outlier; every value finite within ±`MAX_ABS` (10⁶σ).
    pub fn new(inliers: &[f64], outlier: f64) -> Result<Self, LocationError> {
        let n = inliers.len() + 1;
        if inliers.is_empty() || n > MAX_POINTS {
            return Err(LocationError::Count { points: n });
        }
        let points: Vec<f64> = inliers.iter().copied().chain([outlier]).collect();
        for (index, &value) in points.iter().enumerate() {
            if !(value.is_finite() && value.abs() <= MAX_ABS) {
                return Err(LocationError::BadValue { index, value });
            }
        }
        Ok(Location { points })
    }

    /// [`DEMO_INLIERS`] and an outlier at `outlier` σ.
    pub fn demo(outlier: f64) -> Result<Self, LocationError> {
        Location::new(&DEMO_INLIERS, outlier)
    }

    /// Every observation, the outlier last.
    pub fn points(&self) -> &[f64] {
        &self.points
    }

    pub fn inliers(&self) -> &[f64] {
        &self.points[..self.points.len() - 1]
    }

    pub fn outlier(&self) -> f64 {
        self.points[self.points.len() - 1]
    }

    /// The least-squares estimate: the mean of every observation.
    pub fn mean(&self) -> f64 {
        self.points.iter().sum::<f64>() / self.points.len() as f64
    }

    /// `C(x) = Σᵢ ρ(x − zᵢ)`.
    pub fn cost(&self, kernel: &Kernel, x: f64) -> f64 {
        self.points.iter().map(|z| kernel.rho(x - z)).sum()
    }

    /// `C′(x) = Σᵢ ρ′(x − zᵢ)·sign(x − zᵢ)`.
    pub fn slope(&self, kernel: &Kernel, x: f64) -> f64 {
        self.points
            .iter()
            .map(|z| {
                let r = x - z;
                kernel.weight(r) * r
            })
            .sum()
    }

    /// Each observation's IRLS weight at `x`.
    pub fn weights(&self, kernel: &Kernel, x: f64) -> Vec<f64> {
        self.points.iter().map(|z| kernel.weight(x - z)).collect()
    }

    /// One IRLS step from `x`: the weighted mean; `None` when every weight
    /// is 0 (TLS with everything outside its threshold) or x is not finite.
    pub fn irls_step(&self, kernel: &Kernel, x: f64) -> Option<f64> {
        if !x.is_finite() {
            return None;
        }
        let (mut sw, mut swz) = (0.0, 0.0);
        for &z in &self.points {
            let w = kernel.weight(x - z);
            sw += w;
            swz += w * z;
        }
        let next = swz / sw;
        (sw > 0.0 && next.is_finite()).then_some(next)
    }

    /// IRLS from `start`: every iterate, `start` first. A non-finite start
    /// is replaced by the mean.
    pub fn irls(&self, kernel: &Kernel, start: f64, config: &IrlsConfig) -> Vec<f64> {
        let start = if start.is_finite() {
            start.clamp(-MAX_ABS, MAX_ABS)
        } else {
            self.mean()
        };
        let mut path = vec![start];
        let mut x = start;
        for _ in 0..config.max_iterations.min(10_000) {
            let Some(next) = self.irls_step(kernel, x) else {
                break;
            };
            path.push(next);
            let moved = (next - x).abs();
            x = next;
            if moved <= config.tolerance * (1.0 + x.abs()) {
                break;
            }
        }
        path
    }

    /// The local minima of C on `[lo, hi]`, found on a grid of `samples`
    /// points and polished by IRLS (ascending, duplicates merged).
    pub fn local_minima(&self, kernel: &Kernel, lo: f64, hi: f64, samples: usize) -> Vec<f64> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Vec::new();
        }
        let n = samples.clamp(3, 100_000);
        let x_at = |i: usize| lo + (hi - lo) * i as f64 / (n - 1) as f64;
        let c: Vec<f64> = (0..n).map(|i| self.cost(kernel, x_at(i))).collect();
        let mut minima: Vec<f64> = Vec::new();
        let merge = 1e-3 * (1.0 + (hi - lo));
        for i in 1..n - 1 {
            if c[i] < c[i - 1] && c[i] <= c[i + 1] {
                let polished = self
                    .irls(kernel, x_at(i), &IrlsConfig::default())
                    .last()
                    .copied()
                    .unwrap_or(x_at(i));
                let x = if (lo..=hi).contains(&polished) {
                    polished
                } else {
                    x_at(i)
                };
                if minima.iter().all(|m| (m - x).abs() > merge) {
                    minima.push(x);
                }
            }
        }
        // Unstable is the same order here (total_cmp ties are equal bits)
        // and a smaller copy of the sort in the figures' wasm (crate::sort).
        minima.sort_unstable_by(f64::total_cmp);
        minima
    }

    /// Graduated non-convexity towards `family`'s kernel with parameter
    /// `c`, from `start`: the frames of the animation (see the module docs).
    /// GM ends with the frame at μ = 1; TLS when every weight is within
    /// 10⁻⁴ of 0 or 1, or μ reaches its cap. At most 400 frames.
    pub fn gnc(
        &self,
        family: GncFamily,
        c: Scale,
        start: f64,
        config: &IrlsConfig,
    ) -> Vec<GncStage> {
        let start = if start.is_finite() {
            start.clamp(-MAX_ABS, MAX_ABS)
        } else {
            self.mean()
        };
        let frame = |mu: Option<f64>, kernel: Kernel, path: Vec<f64>| {
            let estimate = path.last().copied().unwrap_or(start);
            GncStage {
                mu,
                kernel,
                estimate,
                weights: self.weights(&kernel, estimate),
                path,
            }
        };
        let mean = self.mean();
        let mut frames = vec![
            frame(None, Kernel::L2, vec![start]),
            frame(None, Kernel::L2, vec![start, mean]),
        ];
        let e2_max = self
            .points
            .iter()
            .map(|z| (mean - z) * (mean - z))
            .fold(0.0, f64::max);
        let Some(mut mu) = family.initial_mu(c, e2_max) else {
            return frames;
        };
        let mut x = mean;
        while frames.len() < 400 {
            let Ok(kernel) = family.surrogate(c, mu) else {
                break;
            };
            let path = self.irls(&kernel, x, config);
            x = path.last().copied().unwrap_or(x);
            let f = frame(Some(mu), kernel, path);
            let binary = f.weights.iter().all(|w| w.min(1.0 - w) <= 1e-4);
            frames.push(f);
            let done = match family {
                GncFamily::GemanMcClure => family.is_final(mu),
                GncFamily::TruncatedLeastSquares => binary || family.is_final(mu),
            };
            if done {
                break;
            }
            mu = family.next_mu(mu, MU_STEP);
        }
        frames
    }
}
