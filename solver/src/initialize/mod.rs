//! Starts: where an optimizer begins. Gauss–Newton and its damped cousins
//! find the minimum nearest the start, so on a pose graph the start decides
//! which minimum — and pose graphs are only as good as their headings.
//!
//! * [`Init::File`] — the values given (a g2o file's vertices).
//! * [`Init::Odometry`] — dead reckoning: chain the between factors from
//!   the prior (heading errors accumulate along the chain).
//! * [`Init::Chordal`] — headings from the chordal relaxation of the
//!   rotations, projected back onto the circle, then positions by linear
//!   least squares ([`chordal`]): global, so it needs no start of its own.
//!
//! Landmarks then start from the poses: a landmark prior's mean, else the
//! first sighting that fixes a point. Measured on the benchmark graphs
//! (tests/datasets), the chordal start is the default of
//! [`crate::optimizer::solve`]; its module doc has the numbers.
//!
//! ```
//! use springs_solver::factors::{Between, PosePrior};
//! use springs_solver::initialize::{initialize, Init};
//! use springs_solver::{FactorGraph, Noise, Se2, Values};
//! let n = Noise::from_sigmas([0.1, 0.1, 0.05]).unwrap();
//! let mut g = FactorGraph::new();
//! g.add(PosePrior::new(0, [0.0, 0.0, 0.0], n).unwrap());
//! g.add(Between::new(0, 1, [1.0, 0.0, 1.5707963267948966], n).unwrap());
//! let mut v = Values::new();
//! v.poses = vec![Se2::new(0.0, 0.0, 0.0), Se2::new(5.0, 5.0, 3.0)];
//! let start = initialize(&g, &v, Init::Chordal).unwrap();
//! assert!((start.poses[1].x() - 1.0).abs() < 1e-12);
//! assert!((start.poses[1].theta() - 1.5707963267948966).abs() < 1e-12);
//! ```

pub mod chordal;
mod landmarks;
mod linear_2d;
mod odometry;

use std::fmt;
use std::str::FromStr;

use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::variables::Values;

/// Where an optimizer starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Init {
    /// The values as given.
    File,
    /// Chained odometry from the prior.
    Odometry,
    /// The chordal relaxation of the headings, then linear positions.
    Chordal,
}

impl Init {
    pub const ALL: [Init; 3] = [Init::File, Init::Odometry, Init::Chordal];

    pub fn name(self) -> &'static str {
        match self {
            Init::File => "file",
            Init::Odometry => "odometry",
            Init::Chordal => "chordal",
        }
    }
}

impl fmt::Display for Init {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A start's name that is not one of [`Init::ALL`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseInitError(pub String);

impl fmt::Display for ParseInitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown start '{}' (file, odometry or chordal)", self.0)
    }
}

impl std::error::Error for ParseInitError {}

impl FromStr for Init {
    type Err = ParseInitError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Init::ALL
            .into_iter()
            .find(|i| i.name() == s)
            .ok_or_else(|| ParseInitError(s.to_string()))
    }
}

/// The start `init` makes from `values` for `graph`. The graph is checked
/// against the values first (every key a factor names has a value).
pub fn initialize(graph: &FactorGraph, values: &Values, init: Init) -> Result<Values, SolverError> {
    graph.validate(values)?;
    let mut start = values.clone();
    match init {
        Init::File => return Ok(start),
        Init::Odometry => odometry::chain_odometry(graph, &mut start),
        Init::Chordal => chordal::chordal_poses(graph, &mut start)?,
    }
    landmarks::place_landmarks(graph, &mut start);
    if !start.all_finite() {
        return Err(SolverError::NonFinite { what: "the start" });
    }
    Ok(start)
}
