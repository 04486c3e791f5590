//! w15.2 — the Sparsity Scope: a factor graph, the block pattern of Ω, and
//! the pattern of L under a chosen ordering, side by side, with the
//! elimination game played one variable at a time.
//!
//! Ω's block `(j, k)` is nonzero exactly when a factor touches both `j` and
//! `k`, so Ω *is* the graph drawn as a matrix: the pose–pose band from
//! odometry, an off-band block per loop closure, the pose–landmark border,
//! and a landmark–landmark block that is always empty. Eliminating a
//! variable is a Schur complement on its block: its live neighbours become a
//! clique, every new edge of that clique is fill, and its column of L holds
//! its own block plus one block per neighbour. The figure shows each step
//! — the variable, its clique, the fill it makes, the column written — and
//! the running counts that end at nnz(L).
//!
//! - [`SparsityFigure`]: the controls checked, the selection, hovers and
//!   keyboard focus, readouts as text — the figure the page drives;
//! - [`SparsityView`]: preset × ordering × step, custom moves, readouts,
//!   [`describe`](SparsityView::describe) for hovers — what is drawn;
//! - [`render_sparsity`]: state → pixels;
//! - [`hit_test_sparsity`]: pointer (CSS px) → [`Hover`], a matrix cell or
//!   a variable.
//!
//! ```
//! use springs_widgets::sparsity::{hit_test_sparsity, render_sparsity, Preset, SparsityView};
//! let mut s = SparsityView::new(Preset::Hub).unwrap();
//! s.set_ordering("landmarks-first").unwrap();
//! let r = s.readouts();
//! assert_eq!((r.nnz_l, r.fill_edges), (351, 20));
//! s.reset();                 // the game: Ω, nothing eliminated
//! s.step_forward();          // eliminate m₀: the eight poses become a clique
//! assert_eq!(s.readouts().fill_so_far, 20);
//! let pixmap = render_sparsity(&s, 960, 420, 1.0);
//! assert_eq!(pixmap.data(), render_sparsity(&s, 960, 420, 1.0).data());
//! assert_eq!(hit_test_sparsity(&s, 960, 420, 1.0, 2.0, 2.0), None);
//! ```

mod error;
mod figure;
mod graph;
mod hit;
mod hover;
mod layout;
mod legend;
mod matrix;
mod model;
mod preset;
mod render;
mod style;
mod view;

pub use error::SparsityError;
pub use figure::SparsityFigure;
pub use hit::hit_test_sparsity;
pub use hover::{CellContent, Hover, Matrix};
pub use layout::{layout, MatrixArea, SparsityLayout};
pub(crate) use legend::fit_text;
pub use model::{BlockKind, FactorView, GraphModel, Variable};
pub use preset::{ParsePresetError, Preset};
pub use render::render_sparsity;
pub use style::block_color;
pub use view::{Readouts, SparsityView};
