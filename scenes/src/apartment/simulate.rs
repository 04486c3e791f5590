//! The simulated world and what Rusty's sensors report about it.
//!
//! * **Odometry** between consecutive true poses, `δ = xₜ₋₁⁻¹ xₜ`, reported
//!   as `(δx + nₓ, δy + nᵧ, (1 + b)·δθ + n_θ)`: Gaussian noise on every
//!   component and a turn bias `b` that does not average away.
//! * **Loop closure** `x₅₄⁻¹ x₀` plus Gaussian noise: home recognised.
//! * **Sightings**: pose t sees reflector j when it is within range, inside
//!   the field of view, and in line of sight (see [`FloorPlan`]). Each
//!   visible pair is one range–bearing measurement with Gaussian noise —
//!   which pairs are visible depends on the geometry alone, never on the
//!   seed, so every seed gives the same graph structure.
//!
//! Each kind of measurement draws from its own random stream, so changing
//! one noise level leaves the others' draws untouched.

use nalgebra::Vector2;
use springs_solver::geometry::{atan2, wrap_angle};
use springs_solver::{LieGroup, Se2};

use super::config::{ApartmentConfig, SensorConfig};
use super::floor_plan::FloorPlan;
use super::floor_plan::LayoutError;
use super::route::{Route, RouteError};
use crate::rng::Rng;

/// One range–bearing measurement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sighting {
    pub pose: usize,
    pub landmark: usize,
    pub range: f64,
    pub bearing: f64,
}

/// Ground truth and measurements, before any factor graph exists.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    pub poses: Vec<Se2>,
    /// Reflectors, numbered in the order Rusty first sees them.
    pub landmarks: Vec<Vector2<f64>>,
    /// `odometry[t]` is the reported motion from pose t to pose t + 1.
    pub odometry: Vec<[f64; 3]>,
    /// The reported `x_last⁻¹ x₀`.
    pub loop_closure: [f64; 3],
    /// By pose, then in floor-plan order of the reflectors.
    pub sightings: Vec<Sighting>,
}

const ODOMETRY_STREAM: u64 = 1;
const LOOP_STREAM: u64 = 2;
const SIGHTING_STREAM: u64 = 3;

/// The waypoints of Rusty's route (see the floor-plan sketch): east along
/// the south lane, north through room C's doorway, clockwise once around
/// the room, south out of the doorway, west along the north lane, home.
pub fn waypoints(config: &ApartmentConfig) -> Vec<Vector2<f64>> {
    let (l, r) = (&config.layout, &config.route);
    let h = 0.5 * l.corridor_width;
    let (bottom, top) = (h + r.room_margin, h + l.room_depth - r.room_margin);
    let (west, east) = (l.room_west + r.room_margin, l.room_east - r.room_margin);
    let (enter, leave) = (l.door_c - r.door_offset, l.door_c + r.door_offset);
    [
        (r.home, -r.lane),
        (enter, -r.lane),
        (enter, bottom),
        (west, bottom),
        (west, top),
        (east, top),
        (east, bottom),
        (leave, bottom),
        (leave, r.lane),
        (r.home, r.lane),
    ]
    .iter()
    .map(|&(x, y)| Vector2::new(x, y))
    .collect()
}

/// True when a sensor at `pose` detects reflector `j` of the plan (false
/// for a reflector the plan does not have).
pub fn visible(plan: &FloorPlan, sensor: &SensorConfig, pose: &Se2, j: usize) -> bool {
    let Some(m) = plan.reflectors.get(j) else {
        return false;
    };
    let reach = sensor.reach.get(j).copied().unwrap_or(1.0);
    let d = pose.inverse_transform_point(m);
    let range = d.norm();
    range <= reach * sensor.max_range
        && atan2(d.y, d.x).abs() <= sensor.half_fov
        && plan.returns_to(j, &pose.translation())
        && plan.line_of_sight(&pose.translation(), m, sensor.clearance)
}

/// Why a configuration cannot be simulated.
#[derive(Clone, Debug, PartialEq)]
pub enum SimulationError {
    Layout(LayoutError),
    Route(RouteError),
    /// Fewer than two poses.
    TooFewPoses {
        poses: usize,
    },
    /// The route would leave the floor: a lane outside the corridor, or a
    /// loop that does not fit inside room C.
    OffTheFloor {
        what: &'static str,
    },
}

impl std::fmt::Display for SimulationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimulationError::Layout(e) => write!(f, "floor plan: {e}"),
            SimulationError::Route(e) => write!(f, "route: {e}"),
            SimulationError::TooFewPoses { poses } => {
                write!(f, "the route needs at least 2 poses, not {poses}")
            }
            SimulationError::OffTheFloor { what } => {
                write!(f, "the route leaves the floor: {what}")
            }
        }
    }
}

impl std::error::Error for SimulationError {}

/// The route must stay on the floor: lanes inside the corridor, home
/// inside it, the doorway passes inside the doorway, the loop inside room C.
fn check_route(config: &ApartmentConfig) -> Result<(), SimulationError> {
    let (l, r) = (&config.layout, &config.route);
    let h = 0.5 * l.corridor_width;
    let off = |what| Err(SimulationError::OffTheFloor { what });
    if !(r.lane > 0.0 && r.lane < h) {
        return off("each lane must lie strictly between the corridor's centre line and a wall");
    }
    if !(r.home > 0.0 && r.home < l.door_c - r.door_offset) {
        return off("home must lie in the corridor, west of room C's doorway");
    }
    if !(r.door_offset >= 0.0 && r.door_offset < 0.5 * l.door_c_width) {
        return off("the passes through room C's doorway must lie inside the doorway");
    }
    if !(r.room_margin > 0.0 && 2.0 * r.room_margin < l.room_depth.min(l.room_east - l.room_west)) {
        return off("the loop round room C must fit inside the room");
    }
    Ok(())
}

/// Runs the world forward for one seed.
pub fn simulate(config: &ApartmentConfig, seed: u64) -> Result<Simulation, SimulationError> {
    config.layout.validate().map_err(SimulationError::Layout)?;
    if config.route.poses < 2 {
        return Err(SimulationError::TooFewPoses {
            poses: config.route.poses,
        });
    }
    check_route(config)?;
    let route = Route::new(&waypoints(config), config.route.corner_radius)
        .map_err(SimulationError::Route)?;
    let poses = route.sample(config.route.poses);
    let plan = FloorPlan::new(&config.layout);

    // Which pairs are visible, then number the reflectors by first sighting.
    let pairs: Vec<(usize, usize)> = poses
        .iter()
        .enumerate()
        .flat_map(|(t, x)| {
            (0..plan.reflectors.len())
                .filter(|&j| visible(&plan, &config.sensor, x, j))
                .map(move |j| (t, j))
        })
        .collect();
    let mut order: Vec<usize> = Vec::new();
    for &(_, j) in &pairs {
        if !order.contains(&j) {
            order.push(j);
        }
    }
    let mut rank = vec![usize::MAX; plan.reflectors.len()];
    for (k, &j) in order.iter().enumerate() {
        rank[j] = k;
    }
    let landmarks: Vec<Vector2<f64>> = order.iter().map(|&j| plan.reflectors[j]).collect();

    let n = &config.noise;
    let a = &n.actual;
    let mut rng = Rng::stream(seed, ODOMETRY_STREAM);
    let odometry = poses
        .windows(2)
        .map(|w| {
            let d = w[0].inverse().compose(&w[1]);
            [
                d.x() + rng.normal(a.odometry[0]),
                d.y() + rng.normal(a.odometry[1]),
                (1.0 + n.turn_bias) * d.theta() + rng.normal(a.odometry[2]),
            ]
        })
        .collect();

    let mut rng = Rng::stream(seed, LOOP_STREAM);
    let (first, last) = (poses[0], poses[poses.len() - 1]);
    let home = last.inverse().compose(&first);
    let loop_closure = [
        home.x() + rng.normal(a.loop_closure),
        home.y() + rng.normal(a.loop_closure),
        home.theta() + rng.normal(a.loop_closure),
    ];

    let mut rng = Rng::stream(seed, SIGHTING_STREAM);
    let sightings = pairs
        .iter()
        .map(|&(t, j)| {
            let d = poses[t].inverse_transform_point(&plan.reflectors[j]);
            Sighting {
                pose: t,
                landmark: rank[j],
                range: d.norm() + rng.normal(a.range),
                bearing: wrap_angle(atan2(d.y, d.x) + rng.normal(a.bearing)),
            }
        })
        .collect();

    Ok(Simulation {
        poses,
        landmarks,
        odometry,
        loop_closure,
        sightings,
    })
}
