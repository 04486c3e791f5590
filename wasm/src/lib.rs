//! # springs-wasm
//!
//! The figures' WebAssembly facade: one `#[wasm_bindgen]` struct per figure.
