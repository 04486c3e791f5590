//! The searched numbers of an [`ApartmentConfig`], and one random step.

use springs_scenes::apartment::{ApartmentConfig, FloorPlan};
use springs_scenes::rng::Rng;

/// What a parameter is, which says how a step moves it and where it may go.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A length or angle of the floor plan, route or sensor: within ±35 %
    /// of the defaults (so the Apartment stays the apartment the figures
    /// draw).
    Geometry,
    /// A reflector's reach, a fraction of the sensor's range: in [0.5, 1]
    /// (the sensor's range is the largest reflector's).
    Reach,
    /// Where a reflector hangs, metres along the walls laid end to end:
    /// anywhere (modulo the outline), and now and then dropped anywhere.
    Place,
    /// Which side of its wall a reflector faces: a step flips it.
    Side,
    /// A reflector's aperture: in [0.2, π/2] (seen from the side of the
    /// wall it faces only).
    Aperture,
    /// An actual noise σ: stage 2 only, within ±35 % of the defaults.
    Noise,
}

/// Reads a parameter's value.
type Get = Box<dyn Fn(&ApartmentConfig) -> f64>;
/// Writes a parameter's value.
type Set = Box<dyn Fn(&mut ApartmentConfig, f64)>;

/// One searched number of the configuration.
pub struct Param {
    pub name: String,
    pub get: Get,
    pub set: Set,
    /// Grid the value is snapped to.
    pub grid: f64,
    /// Standard deviation of one step.
    pub step: f64,
    pub kind: Kind,
}

impl Param {
    fn new(
        name: impl Into<String>,
        kind: Kind,
        grid: f64,
        step: f64,
        get: impl Fn(&ApartmentConfig) -> f64 + 'static,
        set: impl Fn(&mut ApartmentConfig, f64) + 'static,
    ) -> Self {
        Param {
            name: name.into(),
            get: Box::new(get),
            set: Box::new(set),
            grid,
            step,
            kind,
        }
    }
}

impl Param {
    /// Whether `v` is a value this parameter may take (`base`: the
    /// defaults the ±35 % are of).
    pub fn allows(&self, v: f64, base: &ApartmentConfig) -> bool {
        match self.kind {
            Kind::Reach => (0.5..=1.0).contains(&v),
            Kind::Aperture => (0.2..=std::f64::consts::FRAC_PI_2).contains(&v),
            Kind::Place => true,
            Kind::Geometry | Kind::Noise | Kind::Side => {
                let b = (self.get)(base);
                v > 0.0 && (v - b).abs() <= 0.35 * b
            }
        }
    }
}

/// A plain field of the configuration as a parameter.
macro_rules! field {
    ($name:expr, $kind:expr, $c:ident => $place:expr, $grid:expr, $step:expr) => {
        Param::new(
            $name,
            $kind,
            $grid,
            $step,
            move |$c: &ApartmentConfig| $place,
            move |$c: &mut ApartmentConfig, v| $place = v,
        )
    };
}

/// Reflector `j`'s place as metres along `c`'s walls laid end to end
/// (in [`FloorPlan::walls`]'s order): one number, so a step can slide a
/// reflector off one wall onto the next.
pub fn outline_at(c: &ApartmentConfig, j: usize) -> f64 {
    let walls = FloorPlan::new(&c.layout).walls;
    let m = c.layout.reflectors[j];
    let before: f64 = walls[..m.wall].iter().map(|w| w.length()).sum();
    before + m.along * walls[m.wall].length()
}

/// Hangs reflector `j` `at` metres along `c`'s walls (modulo their length).
pub fn hang_at(c: &mut ApartmentConfig, j: usize, at: f64) {
    let walls = FloorPlan::new(&c.layout).walls;
    let total: f64 = walls.iter().map(|w| w.length()).sum();
    let mut s = at.rem_euclid(total);
    for (k, w) in walls.iter().enumerate() {
        let len = w.length();
        if s <= len || k + 1 == walls.len() {
            c.layout.reflectors[j].wall = k;
            c.layout.reflectors[j].along = (s / len).clamp(0.0, 1.0);
            return;
        }
        s -= len;
    }
}

/// Every searched parameter, in a fixed order (a run's random steps pick
/// them by index).
pub fn params() -> Vec<Param> {
    use Kind::{Geometry, Noise};
    let mut out = vec![
        field!("corridor_length", Geometry, c => c.layout.corridor_length, 0.01, 0.2),
        field!("corridor_width", Geometry, c => c.layout.corridor_width, 0.01, 0.05),
        field!("room_west", Geometry, c => c.layout.room_west, 0.01, 0.15),
        field!("room_east", Geometry, c => c.layout.room_east, 0.01, 0.15),
        field!("room_depth", Geometry, c => c.layout.room_depth, 0.01, 0.15),
        field!("door_c", Geometry, c => c.layout.door_c, 0.01, 0.1),
        field!("door_c_width", Geometry, c => c.layout.door_c_width, 0.01, 0.05),
        field!("door_a", Geometry, c => c.layout.door_a, 0.01, 0.15),
        field!("door_a_width", Geometry, c => c.layout.door_a_width, 0.01, 0.05),
        field!("lane", Geometry, c => c.route.lane, 0.01, 0.03),
        field!("home", Geometry, c => c.route.home, 0.01, 0.05),
        field!("door_offset", Geometry, c => c.route.door_offset, 0.01, 0.03),
        field!("room_margin", Geometry, c => c.route.room_margin, 0.01, 0.05),
        field!("corner_radius", Geometry, c => c.route.corner_radius, 0.01, 0.03),
        field!("max_range", Geometry, c => c.sensor.max_range, 0.01, 0.15),
        field!("half_fov", Geometry, c => c.sensor.half_fov, 0.01, 0.03),
    ];
    let reflectors = ApartmentConfig::default().layout.reflectors.len();
    for j in 0..reflectors {
        out.push(field!(format!("reach {j}"), Kind::Reach, c => c.sensor.reach[j], 0.01, 0.04));
    }
    for j in 0..reflectors {
        out.push(Param::new(
            format!("at {j}"),
            Kind::Place,
            0.01,
            0.8,
            move |c| outline_at(c, j),
            move |c, v| hang_at(c, j, v),
        ));
        out.push(
            field!(format!("side {j}"), Kind::Side, c => c.layout.reflectors[j].side, 1.0, 0.0),
        );
        out.push(field!(
            format!("accept {j}"),
            Kind::Aperture,
            c => c.layout.reflectors[j].acceptance,
            0.01,
            0.1
        ));
    }
    out.extend([
        field!("odometry σx", Noise, c => c.noise.actual.odometry[0], 1e-4, 0.001),
        field!("odometry σy", Noise, c => c.noise.actual.odometry[1], 1e-4, 0.001),
        field!("odometry σθ", Noise, c => c.noise.actual.odometry[2], 1e-4, 0.0005),
        field!("loop σ", Noise, c => c.noise.actual.loop_closure, 1e-4, 0.002),
        field!("range σ", Noise, c => c.noise.actual.range, 1e-4, 0.005),
        field!("bearing σ", Noise, c => c.noise.actual.bearing, 1e-4, 0.003),
    ]);
    out
}

/// `CALIBRATE_STEP=k` multiplies every step's size by k (1 by default): a
/// run stuck in a small basin can take longer strides.
fn step_scale() -> f64 {
    std::env::var("CALIBRATE_STEP")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|k: &f64| k.is_finite() && *k > 0.0)
        .unwrap_or(1.0)
}

fn snap(v: f64, grid: f64) -> f64 {
    (v / grid).round() * grid
}

/// One random step from `c`: one to three of `ps` moved, each by a
/// normal step snapped to its grid and kept where its [`Kind`] allows.
pub fn propose(c: &ApartmentConfig, ps: &[&Param], rng: &mut Rng) -> ApartmentConfig {
    let base = ApartmentConfig::default();
    let mut next = c.clone();
    let moves = 1 + (rng.uniform() * 3.0) as usize;
    for _ in 0..moves {
        let p = ps[((rng.uniform() * ps.len() as f64) as usize).min(ps.len() - 1)];
        let here = (p.get)(&next);
        match p.kind {
            Kind::Side => {
                (p.set)(&mut next, -here);
                continue;
            }
            Kind::Place if rng.uniform() < 0.1 => {
                let outline: f64 = FloorPlan::new(&next.layout)
                    .walls
                    .iter()
                    .map(|w| w.length())
                    .sum();
                (p.set)(&mut next, snap(rng.uniform() * outline, p.grid));
                continue;
            }
            _ => {}
        }
        let v = snap(here + rng.normal(step_scale() * p.step), p.grid);
        if p.allows(v, &base) {
            (p.set)(&mut next, v);
        }
    }
    next
}

/// The parameters of `c` as "name value" lines (what `CALIBRATE_FROM`
/// reads back), to the micrometre: the default sits within millimetres of
/// losing a sighting (`fit` prints how close), and four decimals put a
/// run's saved best 0.02 above the loss it was saved at.
pub fn config_text(c: &ApartmentConfig) -> String {
    params()
        .iter()
        .map(|p| format!("  {:<16} {:.6}\n", p.name, (p.get)(c)))
        .collect()
}

/// `start` with the values `text` names ("name value" lines; unknown names
/// and unparsable lines are skipped).
pub fn read_config(mut start: ApartmentConfig, text: &str) -> ApartmentConfig {
    let all = params();
    for line in text.lines() {
        let Some((name, value)) = line.trim().rsplit_once(' ') else {
            continue;
        };
        if let (Some(p), Ok(v)) = (
            all.iter().find(|p| p.name == name.trim()),
            value.parse::<f64>(),
        ) {
            (p.set)(&mut start, v);
        }
    }
    start
}
