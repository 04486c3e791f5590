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

#[cfg(feature = "chapter")]
mod back_ends;
#[cfg(feature = "files")]
mod certificate;
// The incremental module alone uses a few of its checks.
#[cfg_attr(not(all(feature = "chapter", feature = "files")), allow(dead_code))]
mod error;
mod frame;
#[cfg(feature = "files")]
mod graph_file;
#[cfg(feature = "files")]
mod graph_object;
#[cfg(feature = "incremental")]
mod incremental;
#[cfg(feature = "incremental")]
mod incremental_drive;
#[cfg(feature = "chapter")]
mod kernels;
#[cfg(feature = "chapter")]
mod orderings;
mod panic_hook;
#[cfg(feature = "chapter")]
mod seed;
#[cfg(feature = "chapter")]
mod smoother;
#[cfg(feature = "chapter")]
mod sparsity;

#[cfg(feature = "chapter")]
pub use back_ends::BackEndEntry;
#[cfg(feature = "files")]
pub use certificate::ApartmentCertificate;
#[cfg(feature = "files")]
pub use graph_file::GraphFile;
#[cfg(feature = "incremental")]
pub use incremental::Incremental;
#[cfg(feature = "incremental")]
pub use incremental_drive::IncrementalDrive;
#[cfg(feature = "chapter")]
pub use kernels::Kernels;
#[cfg(feature = "chapter")]
pub use orderings::Orderings;
pub use panic_hook::{describe as describe_panic, last_panic};
#[cfg(feature = "chapter")]
pub use seed::draw_seed;
#[cfg(feature = "chapter")]
pub use smoother::Smoother;
#[cfg(feature = "chapter")]
pub use sparsity::Sparsity;
