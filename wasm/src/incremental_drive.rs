//! A reader's g2o or TORO file driven pose by pose through the incremental
//! smoother, with no picture: what `scripts/bench-incremental-wasm.mjs`
//! times step by step in wasm (issue 20's "every step on city10000 within
//! one frame at 60 Hz"), the same drive as `springs incremental FILE`.
//!
//! ```text
//! const d = new IncrementalDrive(name, text, 0.01, 50); // the CLI's defaults
//! while (true) { const t = performance.now(); if (!d.step()) break; times.push(performance.now() - t); }
//! d.final_cost;                                          // J at the best estimate
//! ```

use springs_widgets::incremental::FileDrive;
use wasm_bindgen::prelude::*;

use crate::error::{self, js, Text};

/// A file's drive: one pose and its factors per `step`.
#[wasm_bindgen]
pub struct IncrementalDrive {
    drive: FileDrive,
}

#[wasm_bindgen]
impl IncrementalDrive {
    /// Reads `text` (g2o or TORO) and readies its drive with relinearization
    /// `threshold` checked every `skip`-th step (wildfire GTSAM's 0.001); a
    /// malformed file or a bad parameter throws its message.
    #[wasm_bindgen(constructor)]
    pub fn new(
        name: Text,
        text: Text,
        threshold: f64,
        skip: u32,
    ) -> Result<IncrementalDrive, JsError> {
        crate::panic_hook::install();
        let name = error::text("file name", &name)?;
        let contents = error::text("file text", &text)?;
        let drive = FileDrive::parse(&contents, threshold, skip as usize)
            .map_err(|e| js(format!("{name}: {e}")))?;
        Ok(IncrementalDrive { drive })
    }

    /// The next pose in one update (with its estimate and marginal
    /// covariance, as every drive step); false once every pose is in.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.drive.step().map_err(js)
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.drive.steps() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn step_index(&self) -> u32 {
        self.drive.step_index() as u32
    }

    /// Variables the last step re-eliminated.
    #[wasm_bindgen(getter)]
    pub fn reeliminated(&self) -> u32 {
        self.drive.reeliminated() as u32
    }

    /// J at the best estimate (δ back-substituted through every clique), no
    /// relinearization: the CLI's `final_cost`.
    #[wasm_bindgen(getter)]
    pub fn final_cost(&self) -> f64 {
        self.drive.final_cost()
    }
}
