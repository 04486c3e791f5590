//! w15.1 — the loop-closure smoother, drawn as springs.
//!
//! Every factor is a spring between the two things it ties together: pose to
//! pose for odometry and loop closures, pose to landmark for sightings. Its
//! colour and width follow its whitened residual `e = ‖r̃‖` in σ, so where the
//! graph is under tension shows at a glance, and the worst spring carries its
//! number ("e = 35σ"). Truth and dead reckoning sit faint behind the estimate;
//! an inset plots J per Levenberg–Marquardt trial on a log scale.
//!
//! The picture is [`render_smoother`] of a [`SmootherView`] (plain data).
//! The figure's state behind it — the Apartment, the settings, the solve
//! (LM, or graduated non-convexity stage by stage) and its replay, the
//! readouts — is [`SmootherFigure`]; a reader's own g2o/TORO file is a
//! [`FileSolve`]. The wasm facade and the CLI both drive these.
//!
//! ```
//! use springs_widgets::smoother::{demo, hit_test, render_smoother};
//! let state = demo::small_loop();
//! let pixmap = render_smoother(&state, 720, 440, 1.0);
//! assert_eq!((pixmap.width(), pixmap.height()), (720, 440));
//! // Same pixels every time: rendering is a pure function of the state.
//! assert_eq!(pixmap.data(), render_smoother(&state, 720, 440, 1.0).data());
//! // Nothing under a corner of the map.
//! assert_eq!(hit_test(&state, 720, 440, 1.0, 3.0, 3.0), None);
//! ```

mod callouts;
pub mod demo;
mod figure;
mod hit;
mod inset;
mod layers;
mod layout;
mod legend;
mod map;
mod render;
mod view;

pub use figure::{
    FileError, FileSolve, Readouts, Settings, SmootherError, SmootherFigure, StartName, BACK_ENDS,
    MAX_LIE, MAX_SEED,
};
pub use hit::{hit_test, HIT_SLOP};
pub use layers::SmootherFrames;
pub use layout::{layout, SmootherLayout, MAP_MARGIN};
pub use render::render_smoother;
/// The menu's entries, typed in the solver.
pub use springs_solver::optimizer::{BackEndKind, Parameter, Unit};
pub use view::{Layers, Pose, SmootherView, Spring, SpringKind, Trial};
