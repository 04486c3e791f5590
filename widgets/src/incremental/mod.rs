//! Beyond the chapter — incremental smoothing on a Bayes tree, live: Rusty
//! drives the Apartment one pose per tick and iSAM2
//! ([`springs_solver::incremental`]) keeps the map up to date by
//! re-eliminating only the top of the tree above the variables a new
//! measurement touches.
//!
//! Three panels, a pure function of the state: the map (the estimate so
//! far, the newest pose with its marginal covariance), the Bayes tree
//! (cliques as boxes, root on top; the cliques this step re-eliminated are
//! lit, so the loop closure's climb up the tree shows), and a per-step time
//! trace of the incremental update against a batch re-solve of the same
//! graph. The times are measured by the caller (the page uses
//! `performance.now()`: there is no clock in wasm32) and handed in with
//! [`IncrementalFigure::record_times`].
//!
//! ```
//! use springs_widgets::incremental::IncrementalFigure;
//! let mut fig = IncrementalFigure::apartment()?;
//! while fig.step()? {
//!     fig.solve_batch()?;
//!     fig.record_times(0.2, 0.5)?;
//! }
//! assert_eq!(fig.poses(), 55);
//! assert!(fig.reeliminated() > 0);
//! let pixmap = fig.render(960, 480, 1.0)?;
//! assert_eq!(pixmap.width(), 960);
//! # Ok::<(), springs_widgets::incremental::IncrementalError>(())
//! ```

mod error;
mod figure;
mod file_drive;
mod render;
mod tree;

pub use error::IncrementalError;
pub use figure::{IncrementalFigure, StepRecord};
pub use file_drive::FileDrive;
pub use render::render_incremental;
pub use tree::{layout_tree, CliqueBox};
