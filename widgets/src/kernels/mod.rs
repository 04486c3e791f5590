//! w15.4 — the kernel influence plot, and the price of redescending.
//!
//! Top: ρ(e), the influence ρ′(e) and the weight w(e) = ρ′(e)/e of L2,
//! Huber(k), Cauchy(c) and Geman–McClure(c) (DCS and TLS on request) for e
//! from 0 to 40σ, on linear or log–log axes, with a draggable e-marker and
//! every kernel's values at it (the legend is the readout table). Bottom:
//! the 1-D location problem — five inliers and one outlier — whose total
//! cost `C(x) = Σᵢ ρ(x − zᵢ)` has one minimum under a convex kernel and
//! grows a second one on the outlier under Geman–McClure; IRLS from the
//! dragged start descends into whichever basin it starts in, and GNC's
//! frames anneal the surrogate from least squares to Geman–McClure and land
//! among the inliers from the same start. Every number is the solver's
//! (`springs_solver::kernels`); this module only draws.
//!
//! ## DOM contract (what the wasm layer maps to what)
//!
//! The controls go to [`KernelsFigure`], which checks them and holds the
//! pointer's grab; the renderer draws its [`KernelsView`].
//!
//! | control / readout | figure |
//! |---|---|
//! | `kernel-<name>` toggle | [`KernelsFigure::set_kernel`]`(name, on)` |
//! | `param` slider (k = c, σ; DCS Φ = param²) | [`KernelsFigure::set_param`] |
//! | `e` slider / marker drag / arrow keys | [`KernelsFigure::set_e`], [`KernelsFigure::press`], [`KernelsFigure::nudge`] |
//! | `outlier` slider / drag | [`KernelsFigure::set_outlier`] |
//! | `start` slider / drag | [`KernelsFigure::set_start`] |
//! | `gnc` button | [`KernelsFigure::gnc_step`] per animation tick ([`KernelsFigure::gnc_off`] stops) |
//! | `rho-<name>`, `influence-<name>`, `weight-<name>` | [`KernelsFigure::readout`] |
//! | `estimate` | [`KernelsView::estimate`] |
//!
//! `<name>` is the solver's kernel name: `l2`, `huber`, `cauchy`, `gm`
//! (and `dcs`, `tls`). Format readouts with [`crate::format::value`] to match
//! the figure.
//!
//! ```
//! use springs_widgets::kernels::{hit_test, render_kernels, KernelsView, PlotKernel, Target};
//! let mut state = KernelsView::new();
//! // Exercise 3: at 30σ with k = c = 1.
//! assert_eq!(state.readout(PlotKernel::Huber).weight, 1.0 / 30.0);
//! let pixmap = render_kernels(&state, 760, 600, 1.0);
//! assert_eq!((pixmap.width(), pixmap.height()), (760, 600));
//! // A press in the weight panel grabs the marker; apply it.
//! let hit = hit_test(&state, 760, 600, 1.0, 600.0, 120.0).unwrap();
//! assert_eq!(hit.target, Target::E);
//! state.set(hit.target, hit.value);
//! // GNC, frame by frame, from the bad start the figure opens with.
//! while state.gnc_step() {}
//! assert!(state.estimate().abs() < 0.5);
//! ```

mod axes;
mod figure;
mod hit;
mod layout;
mod legend;
mod location;
mod panels;
mod render;
mod style;
mod view;

pub use figure::{kernel_named, KernelsError, KernelsFigure};
pub use hit::{drag_value, hit_test, Hit, OUTLIER_SLOP};
pub use render::{render_kernels, KernelsFrames};
pub use view::{
    Axis, KernelsView, PlotKernel, Readout, Target, E_MAX, E_MIN_LOG, LOG_NUDGE_DECADES, MAX_PATH,
    NUDGE, OUTLIER_RANGE, PARAM_RANGE, X_RANGE,
};
