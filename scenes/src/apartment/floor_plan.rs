//! The Apartment's floor plan: walls as line segments, and corner
//! reflectors hung on them.
//!
//! ```text
//!   y ↑                 ┌──────── room C ────────┐
//!     │                 │                        │
//!     │                 │                        │
//!     ┌─────────────────┘    └───door───┘        └────────┐   ← corridor north wall
//!     │ home      corridor  →  east                       │
//!     └──────────┘ door A └───────────────────────────────┘   ← corridor south wall
//!     x = 0                                          x = length →
//! ```
//!
//! The corridor runs east from `x = 0` and is `width` wide about `y = 0`.
//! Room C sits north of it, entered through a doorway in the corridor's
//! north wall; a second doorway (room A's) opens in the south wall. The
//! twelve reflectors hang on those walls, each where its [`Mount`] says,
//! facing out of its wall on one side: a corner reflector (three mirrors
//! at right angles) sends a beam back only from inside its aperture, so
//! which poses see it is decided by where it hangs and which way it faces
//! as much as by the walls between.
//!
//! Line of sight is the segment from the sensor to the reflector, stopped
//! `clearance` short of the reflector (which sits on a wall, perhaps where
//! two meet), crossing no wall.

use nalgebra::Vector2;

/// A wall, as a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wall {
    pub a: Vector2<f64>,
    pub b: Vector2<f64>,
}

/// Where the walls go.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Corridor length (x from 0 to this), metres.
    pub corridor_length: f64,
    /// Corridor width, centred on y = 0.
    pub corridor_width: f64,
    /// Room C's west and east walls (x), and its depth north of the corridor.
    pub room_west: f64,
    pub room_east: f64,
    pub room_depth: f64,
    /// Room C's doorway, in the corridor's north wall: centre x and width.
    pub door_c: f64,
    pub door_c_width: f64,
    /// Room A's doorway, in the corridor's south wall: centre x and width.
    pub door_a: f64,
    pub door_a_width: f64,
    /// Where the twelve corner reflectors hang.
    pub reflectors: [Mount; 12],
}

/// Where one corner reflector hangs, and which way it looks.
///
/// A corner reflector (three mirrors meeting at a right angle) returns a
/// beam only from inside its aperture: it is detected from a sensor within
/// `acceptance` radians of the normal of the wall it is fixed to, on the
/// wall's `side`. An aperture of π sets no limit of its own — only the
/// walls decide, as for a reflector standing in a corner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mount {
    /// The wall it hangs on, by index in [`FloorPlan::walls`].
    pub wall: usize,
    /// How far along that wall, from its `a` (0) to its `b` (1).
    pub along: f64,
    /// +1: it faces left of the wall's direction (a → b); −1: right.
    pub side: f64,
    /// Half its aperture about the wall's normal, radians, in (0, π].
    pub acceptance: f64,
}

/// Why a layout is not a floor plan.
#[derive(Clone, Debug, PartialEq)]
pub enum LayoutError {
    /// A dimension that is not a finite number > 0.
    NotPositive { what: &'static str, value: f64 },
    /// Two features overlap or touch along the wall they share, so a
    /// corner would vanish or two reflectors would coincide.
    Overlap { what: &'static str },
    /// Reflector `index`'s mount: no such wall, a place off the wall's
    /// ends, a side not ±1 or an aperture not in (0, π].
    Mount { index: usize, mount: Mount },
}

impl std::fmt::Display for LayoutError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LayoutError::NotPositive { what, value } => {
                write!(f, "the {what} is {value}; it must be a finite number > 0")
            }
            LayoutError::Overlap { what } => write!(f, "{what}"),
            LayoutError::Mount { index, mount } => write!(
                f,
                "reflector {index} hangs on wall {} at {} of its length, side {}, aperture ±{} rad: \
                 the wall must be one of the plan's {WALLS}, the place in [0, 1], the side +1 or −1 \
                 and the aperture in (0, π]",
                mount.wall, mount.along, mount.side, mount.acceptance
            ),
        }
    }
}

impl std::error::Error for LayoutError {}

impl Layout {
    /// Checks that every corner of the outline is a real, distinct corner:
    /// room C lies strictly inside the corridor's length, its doorway
    /// strictly inside its south wall, and door A strictly inside the
    /// corridor's south wall.
    pub fn validate(&self) -> Result<(), LayoutError> {
        for (what, value) in [
            ("corridor length", self.corridor_length),
            ("corridor width", self.corridor_width),
            ("room depth", self.room_depth),
            ("room C doorway width", self.door_c_width),
            ("room A doorway width", self.door_a_width),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(LayoutError::NotPositive { what, value });
            }
        }
        let inside = |lo: f64, a: f64, b: f64, hi: f64| lo < a && a < b && b < hi;
        if !inside(0.0, self.room_west, self.room_east, self.corridor_length) {
            return Err(LayoutError::Overlap {
                what: "room C must lie strictly between the corridor's end walls",
            });
        }
        let (c0, c1) = (
            self.door_c - 0.5 * self.door_c_width,
            self.door_c + 0.5 * self.door_c_width,
        );
        if !inside(self.room_west, c0, c1, self.room_east) {
            return Err(LayoutError::Overlap {
                what: "room C's doorway must lie strictly inside its south wall",
            });
        }
        let (a0, a1) = (
            self.door_a - 0.5 * self.door_a_width,
            self.door_a + 0.5 * self.door_a_width,
        );
        if !inside(0.0, a0, a1, self.corridor_length) {
            return Err(LayoutError::Overlap {
                what: "room A's doorway must lie strictly inside the corridor's south wall",
            });
        }
        for (index, &mount) in self.reflectors.iter().enumerate() {
            let aperture = mount.acceptance > 0.0 && mount.acceptance <= std::f64::consts::PI;
            let place = (0.0..=1.0).contains(&mount.along);
            if !(mount.wall < WALLS && place && mount.side.abs() == 1.0 && aperture) {
                return Err(LayoutError::Mount { index, mount });
            }
        }
        Ok(())
    }
}

/// The walls and the reflectors of a [`Layout`].
#[derive(Clone, Debug, PartialEq)]
pub struct FloorPlan {
    pub walls: Vec<Wall>,
    /// Where each reflector is, in the layout's order.
    pub reflectors: Vec<Vector2<f64>>,
    /// The unit normal each reflector faces along, and the cosine of its
    /// aperture: it is detected from `p` when `(p − m)·facing ≥
    /// cos(aperture)·‖p − m‖`.
    pub facing: Vec<(Vector2<f64>, f64)>,
}

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
}

impl Wall {
    /// Its length, metres.
    pub fn length(&self) -> f64 {
        (self.b - self.a).norm()
    }
}

/// How many walls a plan has.
pub const WALLS: usize = 11;

/// Where `mount` puts its reflector on `walls` (exactly at a wall's end
/// for 0 and 1), and the normal it faces with the cosine of its aperture.
fn mount_on(walls: &[Wall], mount: &Mount) -> (Vector2<f64>, (Vector2<f64>, f64)) {
    let cos = libm::cos(mount.acceptance);
    let Some(w) = walls.get(mount.wall) else {
        return (Vector2::zeros(), (Vector2::zeros(), cos));
    };
    let t = mount.along;
    let at = w.a * (1.0 - t) + w.b * t;
    let u = (w.b - w.a) / w.length();
    (at, (Vector2::new(-u.y, u.x) * mount.side.signum(), cos))
}

impl FloorPlan {
    /// The plan of a layout (assumed [valid](Layout::validate)).
    pub fn new(l: &Layout) -> Self {
        let (len, h) = (l.corridor_length, 0.5 * l.corridor_width);
        let top = h + l.room_depth;
        let (c0, c1) = (
            l.door_c - 0.5 * l.door_c_width,
            l.door_c + 0.5 * l.door_c_width,
        );
        let (a0, a1) = (
            l.door_a - 0.5 * l.door_a_width,
            l.door_a + 0.5 * l.door_a_width,
        );
        let segments: [_; WALLS] = [
            // Corridor: end walls, the south wall around door A, the north
            // wall around room C and its door.
            (v(0.0, -h), v(0.0, h)),
            (v(len, -h), v(len, h)),
            (v(0.0, -h), v(a0, -h)),
            (v(a1, -h), v(len, -h)),
            (v(0.0, h), v(l.room_west, h)),
            (v(l.room_east, h), v(len, h)),
            (v(l.room_west, h), v(c0, h)),
            (v(c1, h), v(l.room_east, h)),
            // Room C.
            (v(l.room_west, h), v(l.room_west, top)),
            (v(l.room_west, top), v(l.room_east, top)),
            (v(l.room_east, top), v(l.room_east, h)),
        ];
        let walls: Vec<Wall> = segments.iter().map(|&(a, b)| Wall { a, b }).collect();
        let (reflectors, facing) = l.reflectors.iter().map(|m| mount_on(&walls, m)).unzip();
        FloorPlan {
            walls,
            reflectors,
            facing,
        }
    }

    /// True when reflector `j`'s aperture takes in a sensor at `p` (false
    /// for a reflector the plan does not have).
    pub fn returns_to(&self, j: usize, p: &Vector2<f64>) -> bool {
        match (self.reflectors.get(j), self.facing.get(j)) {
            (Some(m), Some((normal, cos_aperture))) => {
                let d = p - m;
                d.dot(normal) >= cos_aperture * d.norm()
            }
            _ => false,
        }
    }

    /// True when no wall crosses the segment from `from` to `to`, stopped
    /// `clearance` metres short of `to`.
    pub fn line_of_sight(&self, from: &Vector2<f64>, to: &Vector2<f64>, clearance: f64) -> bool {
        let d = to - from;
        let n = d.norm();
        if n <= clearance {
            return true;
        }
        let end = from + d * ((n - clearance) / n);
        !self
            .walls
            .iter()
            .any(|w| segments_cross(from, &end, &w.a, &w.b))
    }
}

/// Twice the signed area of (a, b, c): > 0 when c is left of a→b.
fn orient(a: &Vector2<f64>, b: &Vector2<f64>, c: &Vector2<f64>) -> f64 {
    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)
}

/// Closed-segment intersection test (touching counts as crossing).
fn segments_cross(p: &Vector2<f64>, q: &Vector2<f64>, a: &Vector2<f64>, b: &Vector2<f64>) -> bool {
    let (d1, d2) = (orient(a, b, p), orient(a, b, q));
    let (d3, d4) = (orient(p, q, a), orient(p, q, b));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |s: &Vector2<f64>, t: &Vector2<f64>, r: &Vector2<f64>| {
        r.x >= s.x.min(t.x) && r.x <= s.x.max(t.x) && r.y >= s.y.min(t.y) && r.y <= s.y.max(t.y)
    };
    (d1 == 0.0 && on(a, b, p))
        || (d2 == 0.0 && on(a, b, q))
        || (d3 == 0.0 && on(p, q, a))
        || (d4 == 0.0 && on(p, q, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan() -> FloorPlan {
        FloorPlan::new(&plan_layout())
    }

    fn plan_layout() -> Layout {
        Layout {
            corridor_length: 10.5,
            corridor_width: 2.0,
            room_west: 6.0,
            room_east: 10.0,
            room_depth: 4.0,
            door_c: 7.0,
            door_c_width: 1.0,
            door_a: 3.0,
            door_a_width: 1.0,
            reflectors: [Mount {
                wall: 3,
                along: 0.5,
                side: 1.0,
                acceptance: 1.0,
            }; 12],
        }
    }

    #[test]
    fn twelve_reflectors_on_the_walls() {
        let p = plan();
        assert_eq!(p.reflectors.len(), 12);
        for r in &p.reflectors {
            let on_wall = p.walls.iter().any(|w| {
                orient(&w.a, &w.b, r) == 0.0
                    && (r - w.a).norm() + (r - w.b).norm() <= (w.b - w.a).norm() + 1e-12
            });
            assert!(on_wall, "{r:?}");
        }
    }

    #[test]
    fn a_mount_hangs_on_its_wall_facing_its_side() {
        let mut layout = plan_layout();
        // Wall 2 runs east along the corridor's south wall from (0, −1) to
        // door A at x = 2.5: halfway along it, facing north (left of east)
        // into the corridor, ±0.5 rad.
        layout.reflectors[0] = Mount {
            wall: 2,
            along: 0.5,
            side: 1.0,
            acceptance: 0.5,
        };
        // And one standing in the corridor's north-east corner, the end of
        // wall 1, with no aperture of its own.
        layout.reflectors[1] = Mount {
            wall: 1,
            along: 1.0,
            side: -1.0,
            acceptance: std::f64::consts::PI,
        };
        let p = FloorPlan::new(&layout);
        assert_eq!(p.reflectors[0], v(1.25, -1.0));
        assert_eq!(p.reflectors[1], p.walls[1].b);
        // Straight in front: seen; 45° off a ±0.5 rad aperture, or
        // behind the wall: not.
        assert!(p.returns_to(0, &v(1.25, 0.5)));
        assert!(!p.returns_to(0, &v(3.0, 0.5)));
        assert!(!p.returns_to(0, &v(1.25, -2.0)));
        assert!(!p.returns_to(12, &v(1.25, 0.5)));
        // No aperture: seen from every side the walls allow.
        assert!(p.returns_to(1, &v(2.0, 0.0)) && p.returns_to(1, &v(12.0, 0.0)));
    }

    #[test]
    fn a_bad_mount_is_named() {
        for (wall, along, side, acceptance) in [
            (WALLS, 0.5, 1.0, 1.0),
            (3, 1.5, 1.0, 1.0),
            (3, f64::NAN, 1.0, 1.0),
            (3, 0.5, 0.5, 1.0),
            (3, 0.5, 1.0, 0.0),
            (3, 0.5, -1.0, 4.0),
        ] {
            let mut layout = plan_layout();
            layout.reflectors[7] = Mount {
                wall,
                along,
                side,
                acceptance,
            };
            assert!(
                matches!(layout.validate(), Err(LayoutError::Mount { index: 7, .. })),
                "{wall} {along} {side} {acceptance}"
            );
        }
        assert_eq!(plan_layout().validate(), Ok(()));
    }

    #[test]
    fn walls_block_and_doors_do_not() {
        let p = plan();
        let in_corridor = v(2.0, 0.0);
        let in_room = v(8.0, 3.0);
        // Through the wall between corridor and room C: blocked.
        assert!(!p.line_of_sight(&v(9.0, 0.0), &v(9.0, 3.0), 0.05));
        // Through the doorway: clear.
        assert!(p.line_of_sight(&v(7.0, -0.5), &v(7.0, 3.0), 0.05));
        // A corridor corner seen along the corridor: clear.
        assert!(p.line_of_sight(&in_corridor, &v(10.0, -1.0), 0.05));
        // A room corner from the corridor's far end: blocked.
        assert!(!p.line_of_sight(&in_corridor, &v(10.0, 5.0), 0.05));
        assert!(p.line_of_sight(&in_room, &v(10.0, 5.0), 0.05));
    }
}
