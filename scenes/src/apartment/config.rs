//! Every number the Apartment generator uses, with the calibrated defaults.
//!
//! The defaults were chosen so that seed 42, solved by Levenberg–Marquardt
//! with its default configuration, reproduces the chapter's figures (see
//! `examples/calibrate.rs`, which prints each one beside the chapter's,
//! and `springs chapter`, which flags the ones outside their tolerance). The
//! geometry fixes the *structure* — which pose sees which reflector, and so
//! every nnz(L) in the ordering table — independently of the seed; the
//! noise fixes the numbers.
//!
//! The default Apartment, in metres: a corridor 17.42 long and 1.25 wide;
//! room C north of it from x = 6.40 to 14.90 and 3.76 deep, entered through
//! a 1.87 m doorway centred at x = 10.45; room A's 1.12 m doorway in the
//! south wall at x = 5.00. Rusty keeps 0.41 m right of the corridor's
//! centre line, starts and ends at x = 0.27, goes round room C 0.46 m off
//! its walls, and rounds every corner with a 0.14 m radius; 55 poses at
//! equal spacing along the path. Six reflectors hang on the corridor's
//! south wall facing north (one by home, five from x = 5.92 to 9.77), one
//! on its north wall at x = 3.31, one on each of its ends; three on room
//! C's east wall. Each is seen within its aperture (0.60 to 1.57 rad off
//! its wall's normal, [`Mount`]). The sensor sees 24.85 m (the largest
//! reflector; the others reach [`SensorConfig::reach`] of that) within
//! ±1.32 rad of the heading.
//!
//! ## How the defaults were found
//!
//! `examples/calibrate_search/`, in two stages. **structure**: simulated
//! annealing over the floor plan, the route and the sensor on a 1 cm /
//! 0.01 rad grid, scored on the ordering table alone (symbolic
//! elimination, no solve: about 2 000 candidates a second). **noise**: a
//! random local search over every parameter but the turn bias (the
//! chapter's 3.5 %) and the factors' assumed σ's (its factrs listing),
//! taking only steps that keep the graph's integers as close to the
//! chapter's as they were (which pose sees which reflector may change
//! where they hold), scored
//! on every calibrated row of the chapter's table — the sum of each row's
//! excess over 3 %, LM's step count against 7, and w15.1's own claims
//! (Huber's two starts equal, Geman–McClure trapped by the bad start and not
//! by dead reckoning, GNC escaping). Seed 42 throughout: the same unit
//! draws, scaled by the σ's. The rows the search has not reached yet are
//! listed in `scenes/tests/chapter.rs` (`NOT_YET`). The ordering table's
//! rows cannot be reached by moving this geometry: the floor plan lets the
//! sensor see 191 pose–reflector pairs in all, for 176 sightings, and
//! `examples/structure_search/`, searching the incidence itself, found
//! the table reachable only with sightings the plan does not allow (see
//! [`crate::chapter`]) — with the reflectors in the corners. Hung anywhere
//! on the walls, each facing one side with its own aperture ([`Mount`]),
//! they reach it: stage 1 over the mounts found the default's structure,
//! where every exact row of the table holds, and stage 2 its noise (last
//! annealed: `CALIBRATE_HOT=0.02 … noise 60000 15`, loss 1.273 → 1.234,
//! after the false closure was re-chosen by `closure`: x2 to x31, 340°).
//!
//! Why the rest is hard to reach (`calibrate_search fit` measures it): the
//! geometry sits on a corner of the region in which every sighting holds
//! (most lengths cannot move a millimetre one way without changing one),
//! so the rows move only by jumps from one structure to the next; and seed
//! 42's sightings draw a 3.73σ range and a 3.69σ bearing error, so "the
//! worst single factor at 2.6σ" wants the bearing σ near 0.070 — after
//! which the mean residual falls further below the chapter's 0.88σ. A fit
//! of the actual σ's to those two rows with the drift and J alone brings
//! them near 3 % (2.70σ, 0.852σ) only with the lateral odometry σ at 0 and
//! the loop closure's at 0.18 m. The sightings carry almost all of J (the
//! odometry's residuals the poses absorb), so "worst at 2.6σ" and "J
//! 116.5" pull the sighting σ's apart: range 0.13 and bearing 0.066 give
//! 2.59σ and J 87.2; adding heading noise up to the factors' own 0.04 rad
//! (and 0.04 m on x and y) brings J only to 105–109 (worst 2.62–2.63σ),
//! and dead reckoning's drift to 3.39 m, twice the chapter's 1.66. Which
//! sighting draws the large errors hardly matters: relisting the floor
//! plan's reflectors (30 random swaps on the previous calibration, which
//! reorders the draws among the sightings) left the worst factor between
//! 3.27σ and 3.50σ. The worst factor is one draw: x₂₃'s bearing to m8,
//! 7.55 m off, drawn 3.69σ, is still 3.24σ at the minimum; without it
//! the worst would be x₃₄'s range to m3 (its 3.73σ draw absorbed to
//! 2.55σ).
//!
//! Dead reckoning's RMSE and room C's moves are the route's. With every
//! noise off, the 3.5 % bias alone drifts 1.21 m with an RMSE of 0.478 m,
//! 0.394 of the drift where the chapter's is 0.350 (0.581 of 1.66); the
//! odometry noise that brings the drift to 1.71 m keeps that ratio
//! (0.393–0.399 with σx from 0.0057 to 0.035 and σy to 0.04), so the RMSE
//! stays 13–16 % high while the drift holds. In room C dead reckoning is
//! 0.35–0.55 m off, but the smoothed map is 0.16–0.35 m off there too, in
//! much the same direction — x₁₅ … x₂₂, room C's west half, see no
//! reflector — so its poses move 0.275 m, not "about 0.4". Two more noise
//! parameters were tried and dropped: a heading σ growing with each turn
//! and a range σ growing with distance; stage 2 left them near 0 (1e-4
//! per radian, 6e-4 per metre) and the same rows outside.

use super::floor_plan::{Layout, Mount};

/// The route through the floor plan.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteConfig {
    /// Number of poses, x₀ … x₅₄.
    pub poses: usize,
    /// Rusty keeps to the right: outbound at `y = −lane`, home at `y = +lane`.
    pub lane: f64,
    /// Where home is along the corridor (start and end x).
    pub home: f64,
    /// He enters room C this far west of the doorway's centre and leaves
    /// this far east of it.
    pub door_offset: f64,
    /// Distance kept from room C's walls while going round it.
    pub room_margin: f64,
    /// Radius of every rounded corner.
    pub corner_radius: f64,
}

/// The range–bearing sensor and what it can see.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorConfig {
    /// Reflectors farther than this are not detected, metres.
    pub max_range: f64,
    /// Corner reflectors differ in size, and a smaller one returns too
    /// little to be detected as far: reflector j (in the floor plan's
    /// order, [`FloorPlan::reflectors`](super::FloorPlan)) is detected up
    /// to `reach[j] · max_range`.
    pub reach: [f64; 12],
    /// Half the field of view about the heading, radians.
    pub half_fov: f64,
    /// Line of sight is tested up to this short of the reflector, metres.
    pub clearance: f64,
}

/// Standard deviations of every measurement.
#[derive(Clone, Debug, PartialEq)]
pub struct SensorSigmas {
    /// Prior on x₀: σ on x, y and θ.
    pub prior: f64,
    /// Odometry σ on (dx, dy, dθ).
    pub odometry: [f64; 3],
    /// Loop closure σ on (dx, dy, dθ).
    pub loop_closure: f64,
    /// Sighting σ on range (m) and bearing (rad).
    pub range: f64,
    pub bearing: f64,
}

/// Noise: what the factors assume (the chapter's factrs listing) and what
/// the simulated sensors actually do.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseConfig {
    /// The σ's written into the factors.
    pub assumed: SensorSigmas,
    /// The σ's the simulation draws with (the prior's is unused: x₀ is
    /// known exactly).
    pub actual: SensorSigmas,
    /// Turns are over-reported by this fraction: `dθ_measured = (1 + b)·dθ`.
    pub turn_bias: f64,
}

/// The whole Apartment generator.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ApartmentConfig {
    pub layout: Layout,
    pub route: RouteConfig,
    pub sensor: SensorConfig,
    pub noise: NoiseConfig,
}

impl ApartmentConfig {
    /// True for a point inside room C (north of the corridor).
    pub fn in_room_c(&self, p: &nalgebra::Vector2<f64>) -> bool {
        let l = &self.layout;
        p.y > 0.5 * l.corridor_width && p.x > l.room_west && p.x < l.room_east
    }

    /// The mean of `per_pose` over the poses whose true position
    /// (`truth`) is in room C (0 when none is).
    pub fn room_c_mean(&self, per_pose: &[f64], truth: &springs_solver::Values) -> f64 {
        let room: Vec<f64> = per_pose
            .iter()
            .zip(&truth.poses)
            .filter(|(_, x)| self.in_room_c(&x.translation()))
            .map(|(d, _)| *d)
            .collect();
        room.iter().sum::<f64>() / room.len().max(1) as f64
    }
}

impl Default for Layout {
    fn default() -> Self {
        Layout {
            corridor_length: 17.42,
            corridor_width: 1.25,
            room_west: 6.4,
            room_east: 14.9,
            room_depth: 3.76,
            door_c: 10.45,
            door_c_width: 1.87,
            door_a: 5.0,
            door_a_width: 1.12,
            // Each reflector: its wall, how far along it, the side it faces and
            // its aperture (a Mount).
            reflectors: [
                (0, 0.416000, -1.0, 1.15),
                (2, 0.067568, 1.0, 1.18),
                (3, 0.030354, 1.0, 1.57),
                (4, 0.517187, -1.0, 1.56),
                (3, 0.355358, 1.0, 1.57),
                (3, 0.109890, 1.0, 1.55),
                (3, 0.227598, 1.0, 1.55),
                (1, 0.272000, 1.0, 1.08),
                (3, 0.172850, 1.0, 1.57),
                (10, 0.500000, -1.0, 0.60),
                (10, 0.095745, -1.0, 1.14),
                (10, 0.270557, -1.0, 1.57),
            ]
            .map(|(wall, along, side, acceptance)| Mount {
                wall,
                along,
                side,
                acceptance,
            }),
        }
    }
}

impl Default for RouteConfig {
    fn default() -> Self {
        RouteConfig {
            poses: 55,
            lane: 0.41,
            home: 0.27,
            door_offset: 0.08,
            room_margin: 0.46,
            corner_radius: 0.14,
        }
    }
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig {
            max_range: 24.85,
            reach: [
                0.91, 0.64, 0.6, 0.62, 0.66, 0.63, 0.86, 0.63, 0.53, 0.54, 0.61, 0.94,
            ],
            half_fov: 1.32,
            clearance: 0.05,
        }
    }
}

impl Default for NoiseConfig {
    fn default() -> Self {
        NoiseConfig {
            assumed: SensorSigmas {
                prior: 0.01,
                odometry: [0.04, 0.04, 0.04],
                loop_closure: 0.05,
                range: 0.18,
                bearing: 0.085,
            },
            actual: SensorSigmas {
                prior: 0.01,
                odometry: [0.0057, 0.0335, 0.0092],
                loop_closure: 0.041,
                range: 0.1297,
                bearing: 0.0843,
            },
            turn_bias: 0.035,
        }
    }
}
