//! Every golden image: a name under `tests/images/` and how to draw it,
//! one module per figure. The golden binary (`../main.rs`) compares each
//! with its PNG; `wasm/tests/node_selfcheck.rs` draws the same cases inside
//! wasm and compares them with the same PNGs, so native and wasm pixels are
//! proven equal figure by figure. No file access here: this module runs in
//! wasm too.

use tiny_skia::Pixmap;

pub mod canvas;
pub mod incremental;
pub mod kernels;
pub mod orderings;
pub mod smoother;
pub mod sparsity;

/// One golden image.
pub struct Case {
    /// `figure/name`: the PNG is `tests/images/<name>.png`.
    pub name: &'static str,
    pub draw: fn() -> Pixmap,
}

impl Case {
    pub const fn new(name: &'static str, draw: fn() -> Pixmap) -> Case {
        Case { name, draw }
    }
}

/// Every case of every figure, in a fixed order.
pub fn all() -> impl Iterator<Item = &'static Case> {
    [
        canvas::CASES,
        smoother::CASES,
        sparsity::CASES,
        orderings::CASES,
        kernels::CASES,
        incremental::CASES,
    ]
    .into_iter()
    .flatten()
}
