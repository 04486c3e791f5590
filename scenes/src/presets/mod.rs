//! # Presets: small graphs whose fill can be checked on paper
//!
//! Each preset is a deterministic [`Scene`]: the factor graph, noisy initial
//! values (dead reckoning, landmarks from their first sighting), the ground
//! truth it was simulated from, and a ledger naming every factor
//! ([`FactorInfo`](crate::scene::FactorInfo): kind and label such as
//! `odometry x3–x4`), so a figure can draw and label it.
//!
//! | preset | shape | the lesson |
//! |---|---|---|
//! | [`hub`] — "One landmark, seen by all" | 8-pose ring, one landmark seen by all | landmark first: nnz(L) = 351, 20 fill; last: 216, 5 |
//! | [`loop_graph`] — "Loop graph" | 20-pose ring, 10 landmarks seen by 2–3 consecutive poses | landmarks-first beats chronological (exercise 4) |
//! | [`chain`] — "Chain" | `n` poses, odometry only | no fill chronologically |
//!
//! nnz counts scalar entries of L's lower triangle, diagonal included, blocks
//! dense — the convention of [`springs_solver::symbolic::eliminate`]:
//! eliminating variable v (dimension d) with live neighbours of total
//! dimension w costs `d(d+1)/2 + d·w` entries.
//!
//! ```
//! use springs_scenes::presets;
//! use springs_solver::ordering::Ordering;
//! use springs_solver::symbolic::eliminate;
//!
//! let hub = presets::hub();
//! let s = hub.graph().structure(&hub.initial).unwrap();
//! let first = eliminate(&s, &Ordering::LandmarksFirst.variable_order(&s).unwrap());
//! let last = eliminate(&s, &Ordering::PosesFirst.variable_order(&s).unwrap());
//! assert_eq!((first.nnz_l, first.fill_edges), (351, 20));
//! assert_eq!((last.nnz_l, last.fill_edges), (216, 5));
//! ```

pub(crate) mod builder;
mod chain;
mod hub;
mod loop_graph;

pub use builder::Sigmas;
pub use chain::chain;
pub use hub::{hub, HUB_POSES};
pub use loop_graph::{loop_graph, loop_observers, LOOP_LANDMARKS, LOOP_POSES};

use crate::scene::Scene;

/// Stable names for menus and command lines, with each preset's title.
pub const NAMES: [(&str, &str); 3] = [
    ("hub", "One landmark, seen by all"),
    ("loop", "Loop graph"),
    ("chain", "Chain"),
];

/// Poses in the chain [`by_name`] returns.
pub const DEFAULT_CHAIN: usize = 10;

/// A preset by its stable name (`hub`, `loop`, `chain`); `None` for any
/// other name.
pub fn by_name(name: &str) -> Option<Scene> {
    match name {
        "hub" => Some(hub()),
        "loop" => Some(loop_graph()),
        "chain" => Some(chain(DEFAULT_CHAIN)),
        _ => None,
    }
}
