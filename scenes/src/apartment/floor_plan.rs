//! The Apartment's floor plan: walls as line segments, and corner
//! reflectors at the corners a robot can see.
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
//! twelve reflectors are the corners of that outline a robot can see from
//! the corridor or room C: four corridor corners, the four jambs of the two
//! doorways, and the four corners of room C.
//!
//! Line of sight is the segment from the sensor to the reflector, stopped
//! `clearance` short of the reflector (which sits on the walls that meet at
//! its corner), crossing no wall.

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
}

/// Why a layout is not a floor plan.
#[derive(Clone, Debug, PartialEq)]
pub enum LayoutError {
    /// A dimension that is not a finite number > 0.
    NotPositive { what: &'static str, value: f64 },
    /// Two features overlap or touch along the wall they share, so a
    /// corner would vanish or two reflectors would coincide.
    Overlap { what: &'static str },
}

impl std::fmt::Display for LayoutError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LayoutError::NotPositive { what, value } => {
                write!(f, "the {what} is {value}; it must be a finite number > 0")
            }
            LayoutError::Overlap { what } => write!(f, "{what}"),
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
        Ok(())
    }
}

/// The walls and the reflectors of a [`Layout`].
#[derive(Clone, Debug, PartialEq)]
pub struct FloorPlan {
    pub walls: Vec<Wall>,
    pub reflectors: Vec<Vector2<f64>>,
}

fn v(x: f64, y: f64) -> Vector2<f64> {
    Vector2::new(x, y)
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
        let segments = [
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
        let reflectors = vec![
            v(0.0, -h),
            v(0.0, h),
            v(len, -h),
            v(len, h),
            v(a0, -h),
            v(a1, -h),
            v(c0, h),
            v(c1, h),
            v(l.room_west, h),
            v(l.room_west, top),
            v(l.room_east, top),
            v(l.room_east, h),
        ];
        FloorPlan {
            walls: segments.iter().map(|&(a, b)| Wall { a, b }).collect(),
            reflectors,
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
        FloorPlan::new(&Layout {
            corridor_length: 10.0,
            corridor_width: 2.0,
            room_west: 6.0,
            room_east: 10.0,
            room_depth: 4.0,
            door_c: 7.0,
            door_c_width: 1.0,
            door_a: 3.0,
            door_a_width: 1.0,
        })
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
