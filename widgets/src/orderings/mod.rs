//! w15.3 — the ordering comparer: for one problem, the four orderings side
//! by side — nnz(L), fill edges, flops and the factorization time the
//! caller measured — as bars with their numbers; the largest difference
//! between the four solutions (machine precision: ordering never changes the
//! answer); and exercise 7's sweep, nnz(L) against size on log–log axes with
//! each ordering's fitted exponent.
//!
//! [`OrderingsFigure`] is the figure the page drives (the problem and size
//! controls, the timing batches, keyboard focus, readouts); it draws an
//! [`OrderingsView`].
//!
//! The time is the one number Rust does not make: the caller prepares a
//! [`Factorization`] per ordering ([`OrderingsView::factorization`]),
//! times [`Factorization::factorize_once`] with its own clock
//! (`performance.now()` in wasm, `Instant` natively) and hands the four
//! numbers back with [`OrderingsView::set_times`].
//!
//! ```
//! use springs_widgets::orderings::{render_orderings, OrderingsView, Problem};
//! use springs_widgets::sparsity::Preset;
//! let mut s = OrderingsView::new(Problem::Preset(Preset::Hub)).unwrap();
//! let nnz: Vec<usize> = s.rows().iter().map(|r| r.counts.nnz_l).collect();
//! assert_eq!(nnz, [216, 216, 216, 351]);
//! assert!(s.compute_agreement().unwrap() < 1e-9);
//! s.set_times(&[0.02, 0.02, 0.02, 0.03]);
//! let pixmap = render_orderings(&s, 960, 420, 1.0);
//! assert_eq!((pixmap.width(), pixmap.height()), (960, 420));
//! ```

mod agreement;
mod bars;
mod factorize;
mod figure;
mod hit;
mod layout;
mod loglog;
mod problem;
mod render;
mod series;
mod view;

pub use agreement::{agreement, compare, max_difference, solve_in, Agreement};
pub use factorize::Factorization;
pub use figure::{OrderingsFigure, MAX_REPEATS};
pub use hit::{hit_test_orderings, OrderingsHover};
pub use layout::{layout, OrderingsLayout};
pub use problem::{ParseProblemError, Problem, MAX_POSES, MIN_POSES, SYNTHETIC_SEED};
pub use render::{ordering_color, render_orderings, OrderingsFrames};
pub use series::{fit_slope, ScalingSeries, SeriesPoint, SERIES_SIZES};
/// The counts live beside `eliminate` in springs-solver; the name `Counts`
/// is the figure's.
pub use springs_solver::symbolic::{count_elimination, EliminationCounts as Counts};
pub use view::{
    OrderingRow, OrderingsError, OrderingsView, COMPARED, SOLVE_FLOP_BUDGET, TIMING_FLOP_BUDGET,
};
