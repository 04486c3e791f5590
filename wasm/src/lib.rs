#![forbid(unsafe_code)]
//! # springs-wasm
//!
//! The figures' WebAssembly facade: one `#[wasm_bindgen]` struct per figure,
//! and nothing else. Numbers go in, pixels come out as a pointer and a
//! length into wasm memory (straight-alpha RGBA, ready for `ImageData`),
//! readouts come out as plain numbers, and every input a reader can get wrong
//! is checked here and refused with a `JsError` whose message says what was
//! expected. The arithmetic lives in `springs-solver`, the worlds in
//! `springs-scenes`, the pictures in `springs-widgets`; JavaScript owns the
//! DOM, the events and the animation loop.
//!
//! | figure | struct | element |
//! |---|---|---|
//! | w15.1 the loop-closure smoother | [`Smoother`] | `<springs-smoother>` |
//! | w15.2 the Sparsity Scope | [`Sparsity`] | `<springs-sparsity>` |
//! | w15.3 the ordering comparer | [`Orderings`] | `<springs-orderings>` |
//! | w15.4 the kernel influence plot | [`Kernels`] | `<springs-kernels>` |
//!
//! Every exported method has a plain-Rust twin (`try_*`, or the same name
//! on the inherent impl) that returns [`FigureError`], so the facade is
//! tested natively as well as inside wasm.

mod error;
mod frame;
mod graph_file;
mod kernels;
mod orderings;
mod panic_hook;
mod smoother;
mod sparsity;

pub use error::FigureError;
pub use graph_file::GraphFile;
pub use kernels::Kernels;
pub use orderings::Orderings;
pub use panic_hook::{describe as describe_panic, last_panic};
pub use smoother::Smoother;
pub use sparsity::Sparsity;
pub use springs_widgets::smoother::{Readouts, StartName};
