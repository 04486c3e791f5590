//! Every number the Apartment generator uses, with the calibrated defaults.
//!
//! The defaults were chosen so that seed 42, solved by Levenberg–Marquardt
//! with its default configuration, reproduces the chapter's figures (see
//! `examples/calibrate.rs`, which prints each one beside the chapter's). The
//! geometry fixes the *structure* — which pose sees which reflector, and so
//! every nnz(L) in the ordering table — independently of the seed; the
//! noise and the turn bias fix the numbers.
//!
//! The default Apartment, in metres: a corridor 15.4 long and 1.62 wide;
//! room C north of it from x = 7.07 to 14.12 and 5.74 deep, entered through
//! a 1.23 m doorway centred at x = 9.87; room A's 0.94 m doorway in the
//! south wall at x = 6.13. Rusty keeps 0.61 m right of the corridor's
//! centre line, starts and ends at x = 0.32, goes round room C 0.55 m off
//! its walls, and rounds every corner with a 0.28 m radius; 55 poses at
//! equal spacing along the path make each step about 0.77 m.

use super::floor_plan::Layout;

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
            corridor_length: 15.4,
            corridor_width: 1.62,
            room_west: 7.07,
            room_east: 14.12,
            room_depth: 5.74,
            door_c: 9.87,
            door_c_width: 1.23,
            door_a: 6.13,
            door_a_width: 0.94,
        }
    }
}

impl Default for RouteConfig {
    fn default() -> Self {
        RouteConfig {
            poses: 55,
            lane: 0.61,
            home: 0.32,
            door_offset: 0.11,
            room_margin: 0.55,
            corner_radius: 0.28,
        }
    }
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig {
            max_range: 8.47,
            half_fov: 1.28,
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
                odometry: [0.0168, 0.0168, 0.0077],
                loop_closure: 0.044,
                range: 0.1645,
                bearing: 0.0631,
            },
            turn_bias: 0.035,
        }
    }
}
