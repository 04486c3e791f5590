//! # The JSON graph format
//!
//! The same graphs as the g2o and TORO files ([`crate::g2o`]), as JSON:
//! poses, landmarks, factors (SE(2) between, point in a pose's frame, pose
//! prior) and fixed ids. [`read`] checks a document and gives the g2o
//! reader's [`PoseGraphFile`](crate::g2o::PoseGraphFile), so the
//! converter ([`g2o::to_factor_graph`](crate::g2o::to_factor_graph): ids to
//! keys, the gauge, the noise models) is the one g2o files go through;
//! [`write_json`] is the way back, and numbers survive both bit for bit.
//!
//! ```json
//! {
//!   "version": 1,
//!   "poses": [
//!     {"id":0,"x":0.0,"y":0.0,"theta":0.0},
//!     {"id":1,"x":1.0,"y":0.0,"theta":0.1}
//!   ],
//!   "landmarks": [
//!     {"id":2,"x":1.0,"y":1.0}
//!   ],
//!   "factors": [
//!     {"type":"between","from":0,"to":1,"measurement":[1.0,0.0,0.1],
//!      "information":[[100.0,0.0,0.0],[0.0,100.0,0.0],[0.0,0.0,1000.0]]},
//!     {"type":"point","pose":1,"landmark":2,"measurement":[0.0,1.0],
//!      "information":[[10.0,0.0],[0.0,10.0]]},
//!     {"type":"prior","pose":0,"measurement":[0.0,0.0,0.0],
//!      "information":[[1e6,0.0,0.0],[0.0,1e6,0.0],[0.0,0.0,1e6]]}
//!   ],
//!   "fixed": []
//! }
//! ```
//!
//! * `version` (required) is 1. `poses` is required; `landmarks`, `factors`
//!   and `fixed` may be left out (empty). Any other field is refused.
//! * Ids are `u64`, shared by poses and landmarks, each defined once.
//! * `measurement` is in g2o's order: `between` `[dx, dy, dθ]` (`z ≈
//!   x_from⁻¹ x_to`, `EDGE_SE2`), `point` `[x, y]` in the pose's body frame
//!   (`EDGE_SE2_XY`), `prior` `[x, y, θ]` (`EDGE_PRIOR_SE2`).
//! * `information` is the whole matrix, row by row, ordered as the
//!   measurement; it must be exactly symmetric and positive definite.
//! * As for g2o, a graph with no `prior` and nothing `fixed` is anchored by
//!   the converter with a σ = 1e-3 prior on its first pose.
//!
//! Every refusal names where: serde_json's line and column for text that is
//! not JSON or not this shape (`line 3 column 17: missing field `theta``),
//! the factor for a factor of the wrong shape (`factors[2]: invalid length
//! 2, expected an array of length 3`), the field path for a value that is
//! refused (`factors[3].information: not symmetric ([0][1] ≠ [1][0])`).
//! Nothing panics on any input.
//!
//! ```
//! use springs_scenes::{g2o, json};
//!
//! let file = g2o::read("\
//! VERTEX_SE2 0 0 0 0
//! VERTEX_SE2 1 1.0 0.0 0.1
//! EDGE_SE2 0 1 1.0 0.0 0.1  100 0 0 100 0 1000
//! ")?;
//! let text = json::write_json(&file);
//! let back = json::read(&text)?;
//! assert_eq!(back.poses, file.poses);
//! assert_eq!(back.edges, file.edges);
//!
//! let bad = text.replace("[0.0,100.0,0.0]", "[1.0,100.0,0.0]");
//! let err = json::read(&bad).unwrap_err();
//! assert!(err.to_string().starts_with("factors[0].information: not symmetric"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod read;
mod schema;
mod write;

pub use error::{JsonGraphError, Problem};
pub use read::{from_doc, read, read_file};
pub use schema::{FactorDoc, GraphDoc, LandmarkDoc, PoseDoc, VERSION};
pub use write::write_json;

/// Whether `path` names a JSON graph (by its extension, `.json` in any
/// case); everything else is read as g2o or TORO.
pub fn is_json_path(path: impl AsRef<std::path::Path>) -> bool {
    path.as_ref()
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}
