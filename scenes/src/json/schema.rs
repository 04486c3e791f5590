//! The JSON graph format's shapes, as serde reads and writes them. Unknown
//! fields are refused, as the g2o reader refuses trailing fields: they
//! usually mean another layout that would otherwise be misread.

use serde::{Deserialize, Serialize};

/// The version this reader and writer speak.
pub const VERSION: u32 = 1;

/// The whole document. `F` is how a factor arrives before it is read on its
/// own: a `serde_json::Value` from text, a JavaScript value in the wasm
/// facade (`Smoother.fromGraph`).
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraphDoc<F = serde_json::Value> {
    pub version: u32,
    pub poses: Vec<PoseDoc>,
    #[serde(default)]
    pub landmarks: Vec<LandmarkDoc>,
    /// Each factor is read on its own ([`FactorDoc`]), so that a shape error
    /// inside one is named by its index (an internally tagged enum is
    /// buffered, and serde_json's position would be past it).
    #[serde(default)]
    pub factors: Vec<F>,
    #[serde(default)]
    pub fixed: Vec<u64>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseDoc {
    pub id: u64,
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandmarkDoc {
    pub id: u64,
    pub x: f64,
    pub y: f64,
}

/// A factor, tagged by `"type"`. `measurement` is in the g2o edge's order
/// (`[dx, dy, dθ]`, `[x, y]`, `[x, y, θ]`); `information` is the full
/// matrix, row by row, and must be symmetric.
#[derive(Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum FactorDoc {
    /// `EDGE_SE2`: `z ≈ x_from⁻¹ x_to`.
    Between {
        from: u64,
        to: u64,
        measurement: [f64; 3],
        information: [[f64; 3]; 3],
    },
    /// `EDGE_SE2_XY`: the landmark in the pose's body frame.
    Point {
        pose: u64,
        landmark: u64,
        measurement: [f64; 2],
        information: [[f64; 2]; 2],
    },
    /// `EDGE_PRIOR_SE2`: an absolute prior on a pose.
    Prior {
        pose: u64,
        measurement: [f64; 3],
        information: [[f64; 3]; 3],
    },
}
