//! Rusty's route: a polyline through waypoints with every corner rounded
//! by a circular arc, sampled at equal arc length.
//!
//! At an interior waypoint `P` with incoming direction `u`, outgoing `v`
//! and turn `φ = ∠(u, v)`, a fillet of radius `r` leaves the straight line
//! `t = r·tan(|φ|/2)` before `P` and rejoins it `t` after, so the path is
//! C¹: position and heading are continuous, and the heading of each sample
//! is the path's tangent.

use nalgebra::Vector2;
use springs_solver::geometry::atan2;
use springs_solver::Se2;

/// One piece of the route.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Piece {
    Line {
        from: Vector2<f64>,
        heading: f64,
        length: f64,
    },
    Arc {
        from: Vector2<f64>,
        heading: f64,
        radius: f64,
        /// Signed turn, + for left (counter-clockwise).
        sweep: f64,
    },
}

impl Piece {
    fn length(&self) -> f64 {
        match *self {
            Piece::Line { length, .. } => length,
            Piece::Arc { radius, sweep, .. } => radius * sweep.abs(),
        }
    }

    /// The pose `s` metres into the piece.
    fn at(&self, s: f64) -> Se2 {
        match *self {
            Piece::Line { from, heading, .. } => {
                let (sn, c) = (libm::sin(heading), libm::cos(heading));
                Se2::new(from.x + s * c, from.y + s * sn, heading)
            }
            Piece::Arc {
                from,
                heading,
                radius,
                sweep,
            } => {
                // Exp of a constant-curvature twist: the exact arc.
                let turn = sweep.signum() * s / radius;
                let chord = if turn.abs() < 1e-12 {
                    Vector2::new(s, 0.0)
                } else {
                    Vector2::new(
                        radius * libm::sin(turn.abs()),
                        sweep.signum() * radius * (1.0 - libm::cos(turn.abs())),
                    )
                };
                let start = Se2::new(from.x, from.y, heading);
                let p = start.transform_point(&chord);
                Se2::new(p.x, p.y, heading + turn)
            }
        }
    }
}

/// A rounded polyline.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    pieces: Vec<Piece>,
}

/// Why waypoints do not make a route.
#[derive(Clone, Debug, PartialEq)]
pub enum RouteError {
    /// Fewer than two waypoints.
    TooShort,
    /// Two consecutive waypoints coincide.
    Repeated { index: usize },
    /// A fillet does not fit on the segments around waypoint `index`.
    FilletTooLarge { index: usize },
    /// The corner radius or a waypoint is not a finite number (the radius
    /// must also be ≥ 0).
    NotFinite,
}

impl std::fmt::Display for RouteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RouteError::TooShort => write!(f, "a route needs at least two waypoints"),
            RouteError::Repeated { index } => {
                write!(f, "waypoints {index} and {} coincide", index + 1)
            }
            RouteError::FilletTooLarge { index } => write!(
                f,
                "the corner radius does not fit at waypoint {index}: a segment is too short"
            ),
            RouteError::NotFinite => write!(
                f,
                "the corner radius and every waypoint must be finite (and the radius ≥ 0)"
            ),
        }
    }
}

impl std::error::Error for RouteError {}

impl Route {
    /// Joins `waypoints` with straight lines, rounding every interior
    /// corner with radius `radius`.
    pub fn new(waypoints: &[Vector2<f64>], radius: f64) -> Result<Self, RouteError> {
        if waypoints.len() < 2 {
            return Err(RouteError::TooShort);
        }
        let finite = waypoints.iter().all(|w| w.x.is_finite() && w.y.is_finite());
        if !(finite && radius.is_finite() && radius >= 0.0) {
            return Err(RouteError::NotFinite);
        }
        let mut dirs = Vec::with_capacity(waypoints.len() - 1);
        for (i, w) in waypoints.windows(2).enumerate() {
            let d = w[1] - w[0];
            if d.norm() < 1e-9 {
                return Err(RouteError::Repeated { index: i });
            }
            dirs.push(d);
        }
        // Tangent length of the fillet at each waypoint (0 at the ends).
        let mut cut = vec![0.0; waypoints.len()];
        let mut sweeps = vec![0.0; waypoints.len()];
        for i in 1..waypoints.len() - 1 {
            let (u, v) = (dirs[i - 1], dirs[i]);
            let phi = atan2(u.x * v.y - u.y * v.x, u.dot(&v));
            sweeps[i] = phi;
            cut[i] = radius * libm::tan(0.5 * phi.abs());
        }
        let mut pieces = Vec::new();
        for i in 0..dirs.len() {
            let d = dirs[i];
            let len = d.norm();
            let unit = d / len;
            let straight = len - cut[i] - cut[i + 1];
            if straight < -1e-9 {
                return Err(RouteError::FilletTooLarge { index: i + 1 });
            }
            let heading = atan2(d.y, d.x);
            pieces.push(Piece::Line {
                from: waypoints[i] + unit * cut[i],
                heading,
                length: straight.max(0.0),
            });
            if i + 1 < dirs.len() && sweeps[i + 1] != 0.0 {
                pieces.push(Piece::Arc {
                    from: waypoints[i + 1] - unit * cut[i + 1],
                    heading,
                    radius,
                    sweep: sweeps[i + 1],
                });
            }
        }
        Ok(Route { pieces })
    }

    pub fn length(&self) -> f64 {
        self.pieces.iter().map(Piece::length).sum()
    }

    /// The pose `s` metres along the route (clamped to its ends).
    pub fn at(&self, s: f64) -> Se2 {
        let mut rest = s.max(0.0);
        for piece in &self.pieces {
            let l = piece.length();
            if rest <= l {
                return piece.at(rest);
            }
            rest -= l;
        }
        let last = self.pieces.last().expect("a route has at least one piece");
        last.at(last.length())
    }

    /// `n` poses at equal arc length, the first at the start and the last
    /// at the end.
    pub fn sample(&self, n: usize) -> Vec<Se2> {
        let total = self.length();
        let steps = n.saturating_sub(1).max(1) as f64;
        (0..n).map(|k| self.at(total * k as f64 / steps)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springs_solver::LieGroup;

    #[test]
    fn a_right_angle_with_a_fillet() {
        let w = [
            Vector2::new(0.0, 0.0),
            Vector2::new(2.0, 0.0),
            Vector2::new(2.0, 2.0),
        ];
        let r = Route::new(&w, 0.5).unwrap();
        let expect = 1.5 + 1.5 + 0.5 * std::f64::consts::FRAC_PI_2;
        assert!((r.length() - expect).abs() < 1e-12);
        let end = r.at(r.length());
        assert!((end.translation() - Vector2::new(2.0, 2.0)).norm() < 1e-12);
        assert!((end.theta() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // Continuity across the arc's ends.
        for s in [1.5, 1.5 + 0.25 * std::f64::consts::PI] {
            let (a, b) = (r.at(s - 1e-9), r.at(s + 1e-9));
            assert!(b.local(&a).norm() < 1e-8);
        }
    }

    #[test]
    fn bad_waypoints_are_refused() {
        let p = Vector2::new(0.0, 0.0);
        assert_eq!(Route::new(&[p], 0.1), Err(RouteError::TooShort));
        assert_eq!(
            Route::new(&[p, p], 0.1),
            Err(RouteError::Repeated { index: 0 })
        );
        let w = [p, Vector2::new(0.2, 0.0), Vector2::new(0.2, 0.2)];
        assert_eq!(
            Route::new(&w, 1.0),
            Err(RouteError::FilletTooLarge { index: 1 })
        );
    }
}
