//! # The Apartment loop
//!
//! The scene that opens the chapter. Rusty drives east along the Apartment
//! corridor, ducks into room C through its doorway, goes once around the
//! room, and comes home along the other side of the corridor: 55 poses,
//! 12 corner reflectors, 176 range–bearing sightings, 54 odometry factors
//! whose turns are biased by 3.5 %, one true loop closure (home, x₅₄, is
//! where he started, x₀) and a prior on x₀ — 232 factors over
//! 55·3 + 12·2 = 189 unknowns.
//!
//! ```text
//! factor                 residual                          σ (factor)
//! prior x₀               x₀ ⊟ x̄₀                           0.01 on x, y, θ
//! odometry xₜ–xₜ₊₁        (xₜ⁻¹ xₜ₊₁) ⊟ δₜ                   0.04 on dx, dy, dθ
//! loop closure x₅₄–x₀    (x₅₄⁻¹ x₀) ⊟ δ_home               0.05 on dx, dy, dθ
//! sighting xₜ–mⱼ         (‖ᵇm‖, ∠ᵇm) − (r, β)              0.18 m, 0.085 rad
//! ```
//!
//! The σ's are the chapter's factrs listing (the odometry's 0.04 applied to
//! each component). The simulated wheels and sensors are better than the
//! factors assume — which is why the fitted graph's mean residual is below
//! one sigma — and there is the bias
//! the factors know nothing about:
//!
//! ```text
//!                 assumed (factor)     actual (simulation)
//! odometry        0.04, 0.04, 0.04     0.0057 m, 0.0335 m, 0.0092 rad   + turns over-reported by 3.5 %
//! loop closure    0.05                 0.041
//! range, bearing  0.18 m, 0.085 rad    0.1297 m, 0.0843 rad
//! ```
//!
//! A 90° corner is over-reported by 0.055 rad, 1.4 of the assumed σ: the
//! bias hides inside the odometry's noise model, one corner at a time, and
//! adds up to 1.71 m of drift by the time Rusty is home (the chapter: 1.66).
//!
//! Which pose sees which reflector is pure geometry — range (24.85 m for
//! the largest reflector, [`SensorConfig::reach`] of that for the others),
//! field of view (±1.32 rad about the heading), line of sight on the
//! [floor plan](FloorPlan) and the reflector's aperture about the normal
//! of the wall it hangs on ([`Mount`]) — so the graph structure, and with
//! it every number of the ordering table, is the same for every seed. Most
//! reflectors hang on the corridor's south wall, so they are seen from a
//! long stretch of corridor on the way out and again on the way home:
//! eliminating one first welds all those poses into a clique, which is why
//! landmarks-first is the worst ordering here.
//!
//! The numbers in [`config`](ApartmentConfig) were calibrated against the
//! chapter by `examples/calibrate_search/` (the config's doc says how);
//! `examples/calibrate.rs` and `springs chapter` print every figure beside
//! the book's and flag the ones still outside their tolerance.

//! The initial estimate is dead reckoning ([`Start`]): chained odometry,
//! each landmark placed by its first sighting.
//!
//! ```
//! use springs_scenes::apartment::apartment;
//! use springs_scenes::scene::FactorKind;
//! let scene = apartment(42);
//! assert_eq!(scene.graph().len(), 232);
//! assert_eq!(scene.num_unknowns(), 189);
//! assert_eq!(scene.count(FactorKind::Sighting), 176);
//! ```

mod config;
mod floor_plan;
mod route;
mod simulate;
mod start;

use std::fmt;

pub use config::{ApartmentConfig, NoiseConfig, RouteConfig, SensorConfig, SensorSigmas};
pub use floor_plan::{FloorPlan, Layout, LayoutError, Mount, Wall};
pub use route::{Route, RouteError};
pub use simulate::{simulate, visible, waypoints, Sighting, Simulation, SimulationError};
pub use start::{initial_estimate, Start, StartError};

use springs_solver::factors::{Between, FactorError, PosePrior, RangeBearing};
use springs_solver::noise::NoiseError;
use springs_solver::{Noise, Values};

use crate::scene::{FactorKind, Scene};

/// The book's default seed.
pub const DEFAULT_SEED: u64 = 42;

/// How much further the [`bad start`](apartment_bad_start) over-reports
/// every turn, on top of the wheels' own bias.
pub const BAD_START_TURN_BIAS: f64 = 0.8;

/// Why a configuration does not make an Apartment.
#[derive(Clone, Debug, PartialEq)]
pub enum ApartmentError {
    Simulation(SimulationError),
    Noise(NoiseError),
    Factor(FactorError),
    Start(StartError),
}

impl fmt::Display for ApartmentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ApartmentError::Simulation(e) => write!(f, "{e}"),
            ApartmentError::Noise(e) => write!(f, "noise: {e}"),
            ApartmentError::Factor(e) => write!(f, "factor: {e}"),
            ApartmentError::Start(e) => write!(f, "initial estimate: {e}"),
        }
    }
}

impl std::error::Error for ApartmentError {}

impl From<SimulationError> for ApartmentError {
    fn from(e: SimulationError) -> Self {
        ApartmentError::Simulation(e)
    }
}

impl From<NoiseError> for ApartmentError {
    fn from(e: NoiseError) -> Self {
        ApartmentError::Noise(e)
    }
}

impl From<FactorError> for ApartmentError {
    fn from(e: FactorError) -> Self {
        ApartmentError::Factor(e)
    }
}

impl From<StartError> for ApartmentError {
    fn from(e: StartError) -> Self {
        ApartmentError::Start(e)
    }
}

impl ApartmentConfig {
    /// Simulates the world for `seed` and builds its factor graph.
    pub fn build(&self, seed: u64) -> Result<Scene, ApartmentError> {
        let sim = simulate(self, seed)?;
        let n = &self.noise.assumed;
        let prior = Noise::isotropic(n.prior)?;
        let odometry = Noise::from_sigmas(n.odometry)?;
        let closure = Noise::isotropic(n.loop_closure)?;
        let sighting = Noise::from_sigmas([n.range, n.bearing])?;

        let truth = Values {
            poses: sim.poses.clone(),
            landmarks: sim.landmarks.clone(),
            scalars: Vec::new(),
        };
        let mut scene = Scene::new("apartment", truth.clone());
        let x0 = sim.poses[0];
        scene.add(
            PosePrior::new(0, [x0.x(), x0.y(), x0.theta()], prior)?,
            FactorKind::Prior,
        );
        for (t, d) in sim.odometry.iter().enumerate() {
            scene.add(Between::new(t, t + 1, *d, odometry)?, FactorKind::Odometry);
        }
        let last = sim.poses.len() - 1;
        scene.add(
            Between::new(last, 0, sim.loop_closure, closure)?,
            FactorKind::LoopClosure,
        );
        for z in &sim.sightings {
            scene.add(
                RangeBearing::new(z.pose, z.landmark, z.range, z.bearing, sighting)?,
                FactorKind::Sighting,
            );
        }
        let dead_reckoning = initial_estimate(&scene, Start::DeadReckoning)?;
        scene.initial = dead_reckoning.clone();
        scene.dead_reckoning = Some(dead_reckoning);
        scene.truth = Some(truth);
        Ok(scene)
    }
}

/// The Apartment loop for `seed` ([`DEFAULT_SEED`] is the book's).
///
/// It and [`apartment_bad_start`] panic with the error's `Display`, not
/// with `expect`'s `Debug`: that would compile the derived `Debug` of every
/// error inside [`ApartmentError`] into the figures' WebAssembly (README,
/// "The bundle's bytes").
pub fn apartment(seed: u64) -> Scene {
    ApartmentConfig::default().build(seed).unwrap_or_else(|e| {
        panic!("the default Apartment configuration is valid for every seed: {e}")
    })
}

/// A start that is bad whatever the lie: the same measurements chained
/// with every turn over-reported by a further [`BAD_START_TURN_BIAS`]
/// (80 %, on top of the wheels' 3.5 %). w15.1's
/// bad start is another one, [`Start::Relocalized`], which is bad only by
/// as much as the lie is.
///
/// With the false closure present and a kernel on every factor
/// ([`KernelScope::All`](crate::outliers::KernelScope::All)), L2, Huber and
/// Cauchy land from here where they land from dead reckoning — and on this
/// Apartment Geman–McClure lands near it too (0.205 m against 0.235 from
/// dead reckoning): it is w15.1's bad start that traps it.
pub fn apartment_bad_start(seed: u64) -> Values {
    initial_estimate(
        &apartment(seed),
        Start::BadOdometry {
            extra_turn_bias: BAD_START_TURN_BIAS,
        },
    )
    .unwrap_or_else(|e| panic!("the default Apartment has a prior and a full odometry chain: {e}"))
}
