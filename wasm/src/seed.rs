//! A fresh seed for `seed="random"`: the one draw from the platform's
//! randomness (getrandom, `crypto.getRandomValues` in a browser) that the
//! figures make. Everything after it is a pure function of the seed, which
//! the page shows and writes back into the `seed` attribute, so the world
//! it drew can be made again.

use wasm_bindgen::prelude::*;

use crate::error::js;

/// A seed in 0..2³², a whole number JavaScript holds exactly and a reader
/// can type back in.
#[wasm_bindgen(js_name = drawSeed)]
pub fn draw_seed() -> Result<f64, JsError> {
    let mut bytes = [0u8; 4];
    getrandom::fill(&mut bytes).map_err(js)?;
    Ok(f64::from(u32::from_le_bytes(bytes)))
}
