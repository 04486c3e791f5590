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
//! The default Apartment, in metres: a corridor 17.21 long and 1.61 wide;
//! room C north of it from x = 7.06 to 14.12 and 5.74 deep, entered through
//! a 1.29 m doorway centred at x = 9.86; room A's 0.88 m doorway in the
//! south wall at x = 6.24. Rusty keeps 0.61 m right of the corridor's
//! centre line, starts and ends at x = 0.34, goes round room C 0.55 m off
//! its walls, and rounds every corner with a 0.26 m radius; 55 poses at
//! equal spacing along the path. The twelve reflectors stand in the
//! outline's corners, with no aperture of their own ([`Mount`] acceptance
//! π): the walls alone decide who sees them. The sensor sees 10.13 m (the
//! largest reflector; the others reach [`SensorConfig::reach`] of that)
//! within ±1.29 rad of the heading.
//!
//! ## How the defaults were found
//!
//! `examples/calibrate_search.rs`, in two stages. **structure**: simulated
//! annealing over the floor plan, the route and the sensor on a 1 cm /
//! 0.01 rad grid, scored on the ordering table alone (symbolic
//! elimination, no solve: about 2 000 candidates a second). **noise**: a
//! random local search over every parameter but the turn bias (the
//! chapter's 3.5 %) and the factors' assumed σ's (its factrs listing),
//! taking only steps that leave every structural number as it was, scored
//! on every calibrated row of the chapter's table — the sum of each row's
//! excess over 3 %, LM's step count against 7, and w15.1's own claims
//! (Huber's two starts equal, Geman–McClure trapped by the bad start and not
//! by dead reckoning, GNC escaping). Seed 42 throughout: the same unit
//! draws, scaled by the σ's. The rows the search has not reached yet are
//! listed in `scenes/tests/chapter.rs` (`NOT_YET`). The ordering table's
//! rows cannot be reached by moving this geometry: the floor plan lets the
//! sensor see 191 pose–reflector pairs in all, for 176 sightings, and
//! `examples/structure_search.rs`, searching the incidence itself, found
//! the table reachable only with sightings the plan does not allow (see
//! [`crate::chapter`]). Reflectors hung anywhere on the walls, each facing
//! one side with its own aperture ([`Mount`]), reach it: stage 1 over the
//! mounts found `examples/structure_mounts.txt`, where every exact row of
//! the table holds — but its noise is not calibrated yet, so the default
//! keeps the corners.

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
}

impl Default for Layout {
    fn default() -> Self {
        Layout {
            corridor_length: 17.21,
            corridor_width: 1.61,
            room_west: 7.06,
            room_east: 14.12,
            room_depth: 5.74,
            door_c: 9.86,
            door_c_width: 1.29,
            door_a: 6.24,
            door_a_width: 0.88,
            // The corners of the outline, with no aperture of their own: the
            // corridor's four, the two doorways' jambs, room C's four.
            reflectors: [
                (0, 0.0),
                (0, 1.0),
                (3, 1.0),
                (1, 1.0),
                (2, 1.0),
                (3, 0.0),
                (6, 1.0),
                (7, 0.0),
                (8, 0.0),
                (8, 1.0),
                (10, 0.0),
                (10, 1.0),
            ]
            .map(|(wall, along)| Mount {
                wall,
                along,
                side: 1.0,
                acceptance: std::f64::consts::PI,
            }),
        }
    }
}

impl Default for RouteConfig {
    fn default() -> Self {
        RouteConfig {
            poses: 55,
            lane: 0.61,
            home: 0.34,
            door_offset: 0.11,
            room_margin: 0.55,
            corner_radius: 0.26,
        }
    }
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig {
            max_range: 10.13,
            reach: [
                0.84, 0.8, 1.0, 0.99, 0.83, 0.82, 0.86, 0.86, 0.94, 0.92, 0.78, 0.78,
            ],
            half_fov: 1.29,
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
                odometry: [0.0302, 0.0305, 0.0084],
                loop_closure: 0.053,
                range: 0.1586,
                bearing: 0.0639,
            },
            turn_bias: 0.035,
        }
    }
}
