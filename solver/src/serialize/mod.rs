//! # The data's serde forms (feature `serde`)
//!
//! Keys, [`Values`](crate::Values), [`Se2`](crate::Se2), [`Noise`](crate::Noise),
//! factors, the [`FactorGraph`](crate::FactorGraph), solve reports and their
//! trials, and [`EliminationCounts`](crate::symbolic::EliminationCounts) are
//! `Serialize` and `Deserialize`. The forms are the chapter's quantities, not
//! the storage:
//!
//! * a pose is `{"x", "y", "theta"}` (θ in (−π, π]), a rotation `{"theta"}`;
//!   a landmark is `[x, y]`;
//! * a noise model is its information matrix Λ = SᵀS, row by row
//!   (`{"information": [[…], …]}`), and reading one checks it exactly as
//!   [`Noise::from_information`](crate::Noise::from_information) does —
//!   finite, symmetric, positive definite;
//! * a factor's model is tagged by `"type"` (`pose_prior`, `between`,
//!   `range_bearing`, `bearing`, `point_observation`, `landmark_prior`,
//!   `linear`) and read back through its constructor, so a self-loop, a
//!   non-finite measurement or a bad kernel parameter is an error, not a
//!   factor.
//!
//! Poses keep their (cos θ, sin θ) inside; written as θ and read back they
//! agree to the rounding of `atan2` and `sin_cos` (about 1e-16), not bit for
//! bit. A graph file that must round-trip bit for bit is the scenes crate's
//! JSON graph format, which carries a file's own numbers.
//!
//! ```
//! use springs_solver::factors::Between;
//! use springs_solver::{FactorGraph, Noise};
//!
//! let mut graph = FactorGraph::new();
//! graph.add(Between::new(0, 1, [1.0, 0.0, 0.5], Noise::isotropic(0.1)?)?);
//! let text = serde_json::to_string(&graph)?;
//! assert!(text.contains(r#""type":"between""#));
//! let back: FactorGraph = serde_json::from_str(&text)?;
//! assert_eq!(back.len(), 1);
//! // A factor joining a pose to itself is refused on the way in.
//! let looped = text.replace(r#""to":1"#, r#""to":0"#);
//! assert!(serde_json::from_str::<FactorGraph>(&looped).is_err());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod factors;
mod geometry;
mod noise;
mod values;

pub(crate) use factors::ModelData;
pub(crate) use geometry::{AngleData, PoseData};
pub(crate) use values::ValuesData;
