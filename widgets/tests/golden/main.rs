//! Golden-image tests, grouped by area as the images are under
//! `tests/images/`. See `harness.rs` for blessing and failure output.

mod canvas;
mod harness;
mod smoother;
