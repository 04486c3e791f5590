//! A reader's g2o or TORO file driven pose by pose through the incremental
//! smoother, with no picture: the same drive as `springs incremental FILE`,
//! for timing it in wasm (`scripts/bench-incremental-wasm.mjs`, issue 20's
//! "every step on city10000 within one frame at 60 Hz").
//!
//! ```
//! use springs_widgets::incremental::FileDrive;
//!
//! let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.1 0 0\n\
//!             EDGE_SE2 0 1 1 0 0 100 0 0 100 0 400\n";
//! let mut d = FileDrive::parse(text, 0.01, 50).unwrap();
//! while d.step().unwrap() {}
//! assert_eq!(d.steps(), 2);
//! assert!(d.final_cost() < 1e-9);
//! ```

use springs_scenes::g2o;
use springs_solver::incremental::{Drive, IncrementalParams};

use super::IncrementalError;

/// A file's drive: one pose and its factors per [`step`](Self::step).
#[derive(Clone, Debug)]
pub struct FileDrive {
    drive: Drive,
    reeliminated: usize,
}

impl FileDrive {
    /// Reads and converts `text`; relinearization `threshold` checked every
    /// `skip`-th step, wildfire GTSAM's 0.001. Refuses a malformed file and
    /// a negative threshold or a skip of 0.
    pub fn parse(text: &str, threshold: f64, skip: usize) -> Result<FileDrive, IncrementalError> {
        let converted = g2o::to_factor_graph(&g2o::read(text)?)?;
        let params = IncrementalParams {
            relinearize_threshold: threshold,
            relinearize_skip: skip,
            ..IncrementalParams::default()
        };
        let drive = Drive::new(converted.graph.factors().to_vec(), converted.values, params)?;
        Ok(FileDrive {
            drive,
            reeliminated: 0,
        })
    }

    /// The next pose in one update, with its estimate and marginal
    /// covariance (as every drive step); false once every pose is in.
    pub fn step(&mut self) -> Result<bool, IncrementalError> {
        Ok(match self.drive.step()? {
            Some(step) => {
                self.reeliminated = step.update.reeliminated;
                true
            }
            None => false,
        })
    }

    pub fn steps(&self) -> usize {
        self.drive.schedule().len()
    }

    pub fn step_index(&self) -> usize {
        self.drive.steps_done()
    }

    /// Variables the last step re-eliminated.
    pub fn reeliminated(&self) -> usize {
        self.reeliminated
    }

    /// J at the best estimate (δ back-substituted through every clique), no
    /// relinearization: the CLI's `final_cost`.
    pub fn final_cost(&self) -> f64 {
        self.drive.best_cost()
    }
}
