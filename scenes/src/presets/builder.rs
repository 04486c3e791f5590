//! The one place presets and synthetic worlds turn a ground truth into
//! noisy measurements, a ledger and dead-reckoned initial values.
//!
//! Measurements are drawn around the truth so that whitened residuals at the
//! truth are standard normal:
//!
//! ```text
//! odometry / loop closure   z = (xᵢ⁻¹ xⱼ) · Exp(ε),  ε ~ N(0, diag σ²)   ⇒ r(truth) = −ε
//! range–bearing             z = (‖ᵇm‖ + n_r, atan2(ᵇmᵧ, ᵇmₓ) + n_b),  ᵇm = xᵢ⁻¹ m
//! ```
//!
//! Initial values are what a robot would believe: poses chained from the
//! measured odometry (`x̂ⱼ = x̂ᵢ · zᵢⱼ`, starting at the true `x₀`), each
//! landmark placed from its first sighting off the dead-reckoned pose.

use nalgebra::{Vector2, Vector3};
use springs_solver::factors::{Between, PosePrior, RangeBearing};
use springs_solver::geometry::{atan2, sin_cos, wrap_angle};
use springs_solver::{LieGroup, Noise, Se2, Values};

use crate::rng::Rng;
use crate::scene::{FactorKind, Scene};

/// Standard deviations of every measurement a builder draws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sigmas {
    /// Odometry and loop closures: (x, y) in metres, θ in radians.
    pub odometry: [f64; 3],
    /// Range (metres) and bearing (radians).
    pub sighting: [f64; 2],
    /// The prior on the first pose.
    pub prior: [f64; 3],
}

/// Purposes of the independent random streams (see [`Rng::stream`]).
const ODOMETRY_STREAM: u64 = 1;
const SIGHTING_STREAM: u64 = 2;
const JITTER_STREAM: u64 = 4;

/// A scene being drawn. Its inputs are its callers' constants, so a refused
/// noise or factor is a bug here: it panics, with the error's `Display`
/// rather than `expect`'s `Debug`, which would compile the derived `Debug`
/// of the noise and factor errors into the figures' WebAssembly (README,
/// "The bundle's bytes").
pub(crate) struct Builder {
    scene: Scene,
    truth: Values,
    dead: Vec<Option<Se2>>,
    landmarks: Vec<Option<Vector2<f64>>>,
    odometry_rng: Rng,
    sighting_rng: Rng,
    sigmas: Sigmas,
    odometry_noise: Noise<3>,
    sighting_noise: Noise<2>,
    prior_noise: Noise<3>,
}

impl Builder {
    /// A builder over `truth` (the first pose is known exactly: dead
    /// reckoning starts there). Sigmas are the caller's constants; they must
    /// be positive and finite.
    pub(crate) fn new(name: &str, truth: Values, seed: u64, sigmas: Sigmas) -> Self {
        let noise3 = |s: [f64; 3]| {
            Noise::from_sigmas(s).unwrap_or_else(|e| panic!("preset sigmas are positive: {e}"))
        };
        let mut dead = vec![None; truth.poses.len()];
        if let Some(first) = dead.first_mut() {
            *first = truth.poses.first().copied();
        }
        Builder {
            scene: Scene::new(name, Values::new()),
            landmarks: vec![None; truth.landmarks.len()],
            dead,
            truth,
            odometry_rng: Rng::stream(seed, ODOMETRY_STREAM),
            sighting_rng: Rng::stream(seed, SIGHTING_STREAM),
            odometry_noise: noise3(sigmas.odometry),
            sighting_noise: Noise::from_sigmas(sigmas.sighting)
                .unwrap_or_else(|e| panic!("preset sigmas are positive: {e}")),
            prior_noise: noise3(sigmas.prior),
            sigmas,
        }
    }

    /// A prior on pose `i` at its true value.
    pub(crate) fn prior(&mut self, i: usize) -> usize {
        let x = self.truth.poses[i];
        let f = PosePrior::new(i, [x.x(), x.y(), x.theta()], self.prior_noise)
            .unwrap_or_else(|e| panic!("true poses are finite: {e}"));
        self.scene.add(f, FactorKind::Prior)
    }

    /// A noisy `xᵢ⁻¹xⱼ`. Odometry `i → i+1` extends the dead reckoning.
    pub(crate) fn between(&mut self, i: usize, j: usize, kind: FactorKind) -> usize {
        let (xi, xj) = (self.truth.poses[i], self.truth.poses[j]);
        let s = self.sigmas.odometry;
        let rng = &mut self.odometry_rng;
        let eps = Vector3::new(rng.normal(s[0]), rng.normal(s[1]), rng.normal(s[2]));
        let z = xi.inverse().compose(&xj).retract(&eps);
        if kind == FactorKind::Odometry && j == i + 1 && self.dead[j].is_none() {
            self.dead[j] = self.dead[i].map(|d| d.compose(&z));
        }
        let f = Between::new(i, j, [z.x(), z.y(), z.theta()], self.odometry_noise)
            .unwrap_or_else(|e| panic!("a between factor joins two different poses: {e}"));
        self.scene.add(f, kind)
    }

    /// A noisy range–bearing sighting of landmark `l` from pose `i`; the
    /// first sighting of a landmark places its initial value.
    pub(crate) fn sighting(&mut self, i: usize, l: usize) -> usize {
        let d = self.truth.poses[i].inverse_transform_point(&self.truth.landmarks[l]);
        let s = self.sigmas.sighting;
        let range = d.norm() + self.sighting_rng.normal(s[0]);
        let bearing = wrap_angle(atan2(d.y, d.x) + self.sighting_rng.normal(s[1]));
        if self.landmarks[l].is_none() {
            let (sn, c) = sin_cos(bearing);
            self.landmarks[l] =
                self.dead[i].map(|x| x.transform_point(&Vector2::new(range * c, range * sn)));
        }
        let f = RangeBearing::new(i, l, range, bearing, self.sighting_noise)
            .unwrap_or_else(|e| panic!("sightings are finite: {e}"));
        self.scene.add(f, FactorKind::Sighting)
    }

    /// The scene, with initial values perturbed away from dead reckoning:
    /// every pose but the first by `x̂ · Exp(ε)`, `ε ~ N(0, diag σ²)`. For
    /// graphs without redundancy (a chain), whose optimum *is* dead
    /// reckoning, so that an optimizer has something to do.
    pub(crate) fn finish_jittered(self, sigmas: [f64; 3], seed: u64) -> Scene {
        let mut scene = self.finish();
        let mut rng = Rng::stream(seed, JITTER_STREAM);
        for x in scene.initial.poses.iter_mut().skip(1) {
            let eps = Vector3::new(
                rng.normal(sigmas[0]),
                rng.normal(sigmas[1]),
                rng.normal(sigmas[2]),
            );
            *x = x.retract(&eps);
        }
        scene
    }

    /// The scene, with initial values (dead reckoning; truth for anything no
    /// odometry or sighting reached) and ground truth.
    pub(crate) fn finish(self) -> Scene {
        let mut scene = self.scene;
        let poses = self
            .dead
            .iter()
            .zip(&self.truth.poses)
            .map(|(d, t)| d.unwrap_or(*t))
            .collect();
        let landmarks = self
            .landmarks
            .iter()
            .zip(&self.truth.landmarks)
            .map(|(m, t)| m.unwrap_or(*t))
            .collect();
        let initial = Values {
            poses,
            landmarks,
            scalars: Vec::new(),
        };
        scene.initial = initial.clone();
        scene.dead_reckoning = Some(initial);
        scene.truth = Some(self.truth);
        scene
    }
}

/// Poses on a circle of `radius` about the origin, `n` of them evenly spaced
/// counter-clockwise from angle 0, each heading along the circle (tangent).
pub(crate) fn ring(n: usize, radius: f64) -> Vec<Se2> {
    (0..n)
        .map(|i| {
            let phi = std::f64::consts::TAU * i as f64 / n as f64;
            let (s, c) = sin_cos(phi);
            Se2::new(
                radius * c,
                radius * s,
                wrap_angle(phi + std::f64::consts::FRAC_PI_2),
            )
        })
        .collect()
}
