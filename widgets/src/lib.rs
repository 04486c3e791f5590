//! # springs-widgets — the chapter's live figures as pure functions of state
//!
//! Every figure is `render(&State, width_px, height_px, dpr) -> Pixmap`: plain
//! data in, pixels out, no clock, no randomness, no platform-dependent maths
//! (trigonometry goes through `libm`, tiny-skia is built without its
//! approximate SIMD paths, text is rasterized from embedded outlines). So the
//! same state gives the same pixels natively and in wasm32, and the figures
//! are tested as exact-pixel golden PNGs under `tests/images/`.
//!
//! Each figure's folder holds its *figure* (`SmootherFigure`,
//! `SparsityFigure`, `OrderingsFigure`, `KernelsFigure`: the state a reader
//! changes, every check of a reader's input, hovers, keyboard focus,
//! readouts, and `render` that keeps the canvas size for hit tests) and its
//! *view* (what is drawn, plain data); the wasm skin and the CLI both drive
//! the figures.
//!
//! - [`canvas`]: view transform, palette, pens, glyphs, ellipses, text.
//! - [`input`]: control ranges and canvas limits, refused with one message each.
//! - [`format`](mod@format): one spelling per number (subscripts, exponents, scientific
//!   notation, weights, counts).
//! - [`smoother`]: w15.1, the loop-closure smoother — trajectories, springs
//!   coloured by whitened residual, the worst one labelled, the LM cost inset,
//!   and [`smoother::hit_test`] for naming the spring under the cursor.
//! - [`kernels`]: w15.4, the kernel influence plot — ρ, ρ′ and w of the
//!   robust kernels with a draggable e-marker, and the 1-D location problem
//!   whose IRLS and GNC paths show the price of redescending.
//! - [`sparsity`]: w15.2, the Sparsity Scope — the graph, Ω and L side by
//!   side, the elimination game step by step, hovers that name each block.
//! - [`orderings`]: w15.3, the ordering comparer — four orderings' nnz(L),
//!   fill, flops and measured time as bars, their solutions' agreement, and
//!   nnz(L) against size on log–log axes with fitted exponents.
//!
//! ## Sizes and pixel ratios
//!
//! `width_px × height_px` is the pixmap in *device* pixels (`canvas.width`,
//! `canvas.height`); `dpr` is device pixels per CSS pixel
//! (`window.devicePixelRatio`). Layout happens in CSS pixels, so a figure at
//! dpr 2 is the dpr-1 figure at twice the resolution. Hit tests take the
//! pointer in CSS pixels, as `event.offsetX`/`offsetY` give it.
//!
//! ## Handing pixels to a `<canvas>`: premultiplied vs straight alpha
//!
//! tiny-skia's [`Pixmap`](tiny_skia::Pixmap) stores **premultiplied** RGBA:
//! each colour channel already multiplied by alpha, which is what makes
//! compositing a single multiply-add. The web's `ImageData` is **straight**
//! (unassociated) RGBA: `putImageData` expects the colour as if opaque plus a
//! separate alpha. Copying premultiplied bytes straight into `ImageData`
//! darkens every anti-aliased edge and every translucent pixel — a 50%
//! white `(128,128,128,128)` would show as a 50% grey. [`to_straight_rgba`]
//! divides alpha back out (`c · 255 / a`, rounded; `a = 0` gives zeros). The
//! smoother figures are painted on an opaque background, so for them the
//! conversion is the identity, but a transparent figure needs it, and the
//! wasm layer should call it rather than know which is which.
//!
//! ```
//! use springs_widgets::smoother::{demo, render_smoother};
//! use springs_widgets::to_straight_rgba;
//! let state = demo::small_loop();
//! let pixmap = render_smoother(&state, 360, 240, 1.0);
//! let rgba = to_straight_rgba(&pixmap); // → Uint8ClampedArray → ImageData
//! assert_eq!(rgba.len(), 360 * 240 * 4);
//! ```
#![forbid(unsafe_code)]

pub mod canvas;
pub mod format;
pub mod incremental;
pub mod input;
pub mod kernels;
pub mod orderings;
mod pixels;
pub mod smoother;
pub mod sparsity;

pub use pixels::{into_straight_rgba, to_straight_rgba};
