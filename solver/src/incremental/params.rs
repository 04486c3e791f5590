//! The knobs of an incremental update, with GTSAM's defaults.

use super::IncrementalError;

/// When to relinearize and how far back-substitution spreads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IncrementalParams {
    /// A variable is relinearized when some component of its δ exceeds this
    /// (GTSAM's `relinearizeThreshold`, 0.1). 0 relinearizes every variable
    /// that moved.
    pub relinearize_threshold: f64,
    /// The relinearization check runs on every `relinearize_skip`-th update
    /// (GTSAM's `relinearizeSkip`, 10). 1 checks on every update.
    pub relinearize_skip: usize,
    /// Back-substitution stops below a clique whose frontal δ changed by no
    /// more than this in every component (GTSAM's `wildfireThreshold`,
    /// 0.001). 0 solves every clique whose separator moved at all.
    pub wildfire_threshold: f64,
}

impl Default for IncrementalParams {
    fn default() -> Self {
        IncrementalParams {
            relinearize_threshold: 0.1,
            relinearize_skip: 10,
            wildfire_threshold: 0.001,
        }
    }
}

impl IncrementalParams {
    /// Relinearize every variable that moved, on every update, and solve
    /// every clique whose separator moved: each update is then exactly one
    /// Gauss–Newton step of the whole graph (what the equivalence tests pin).
    pub fn exact() -> Self {
        IncrementalParams {
            relinearize_threshold: 0.0,
            relinearize_skip: 1,
            wildfire_threshold: 0.0,
        }
    }

    /// Relinearize rarely but thoroughly: threshold 0.01 checked every 50th
    /// update (wildfire as GTSAM's). Driving M3500 and city10000 it ends
    /// within 1e-3 of the batch minimum with no final relinearization, where
    /// GTSAM's 0.1 / 10 end 1.2e-2 and 3.1e-2 above it, and in about their
    /// time or less (BENCHMARKS.md, issue 20): a check relinearizes many
    /// variables at once, and their paths to the root, which overlap, are
    /// re-eliminated once instead of every tenth update. `springs
    /// incremental`'s default.
    pub fn thorough() -> Self {
        IncrementalParams {
            relinearize_threshold: 0.01,
            relinearize_skip: 50,
            ..IncrementalParams::default()
        }
    }

    /// Refuses negative or non-finite thresholds and a skip of 0.
    pub fn validate(&self) -> Result<(), IncrementalError> {
        let thresholds = [
            ("relinearize_threshold", self.relinearize_threshold),
            ("wildfire_threshold", self.wildfire_threshold),
        ];
        for (name, value) in thresholds {
            if !(value.is_finite() && value >= 0.0) {
                return Err(IncrementalError::BadParameter { name, value });
            }
        }
        if self.relinearize_skip == 0 {
            return Err(IncrementalError::BadParameter {
                name: "relinearize_skip",
                value: 0.0,
            });
        }
        Ok(())
    }
}
