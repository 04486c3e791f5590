#![forbid(unsafe_code)]
//! # springs-wasm
//!
//! The figures' WebAssembly facade: one `#[wasm_bindgen]` struct per figure,
//! and nothing else. Numbers go in, pixels come out as a pointer and a
//! length into wasm memory (straight-alpha RGBA, ready for `ImageData`),
//! readouts come out as plain numbers. Each struct holds its figure from
//! `springs-widgets` (the state, its checks, hovers, readouts, pixels) and
//! forwards: no policy here, only JavaScript's types made Rust's (a string
//! that may not be one, an index that must be whole) and a refusal made a
//! `JsError` with the figure's message. The arithmetic lives in
//! `springs-solver`, the worlds in `springs-scenes`, the figures in
//! `springs-widgets`; JavaScript owns the DOM, the events and the animation
//! loop.
//!
//! | figure | struct | element |
//! |---|---|---|
//! | w15.1 the loop-closure smoother | [`Smoother`] | `<springs-smoother>` |
//! | w15.2 the Sparsity Scope | [`Sparsity`] | `<springs-sparsity>` |
//! | w15.3 the ordering comparer | [`Orderings`] | `<springs-orderings>` |
//! | w15.4 the kernel influence plot | [`Kernels`] | `<springs-kernels>` |
//! | beyond the chapter: incremental smoothing | [`Incremental`] | `<springs-incremental>` |
//!
//! The figures are tested natively in springs-widgets; this crate's tests
//! run the figures inside wasm (Node, `tests/node_selfcheck.rs`), and
//! tests/node runs this API itself.

mod back_ends;
mod error;
mod frame;
mod graph_file;
mod incremental;
mod incremental_drive;
mod kernels;
mod orderings;
mod panic_hook;
mod seed;
mod smoother;
mod sparsity;

pub use back_ends::BackEndEntry;
pub use graph_file::GraphFile;
pub use incremental::Incremental;
pub use incremental_drive::IncrementalDrive;
pub use kernels::Kernels;
pub use orderings::Orderings;
pub use panic_hook::{describe as describe_panic, last_panic};
pub use seed::draw_seed;
pub use smoother::Smoother;
pub use sparsity::Sparsity;
