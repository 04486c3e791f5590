//! What an optimizer did: one row per trial step.

/// One trial: a solve of the (damped) normal equations and the cost at
/// the point it proposed.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Trial {
    /// 1-based count of linear solves so far.
    pub iteration: usize,
    /// J before the trial.
    pub cost_before: f64,
    /// J at `y ⊞ Δ`.
    pub cost: f64,
    pub accepted: bool,
    /// The damping λ this trial was solved with (Levenberg–Marquardt; 0 for
    /// Gauss–Newton), or the trust-region radius Δ (dogleg).
    pub lambda: f64,
    /// ‖Δ‖.
    pub step_norm: f64,
    /// ϱ = actual decrease / decrease the linear model predicted.
    pub gain_ratio: f64,
}

/// Why an optimizer stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Termination {
    /// Still running (stepping one trial at a time).
    Running,
    /// Relative decrease of J below the tolerance.
    Converged,
    /// ‖Δ‖ below the step tolerance.
    SmallStep,
    /// J reached the absolute tolerance (an exactly satisfiable graph).
    ZeroCost,
    /// The iteration cap was reached.
    MaxIterations,
    /// λ grew past λmax: no descent step could be found.
    LambdaTooLarge,
    /// The trust region shrank below its minimum: no descent step could be
    /// found.
    TrustRegionTooSmall,
}

impl Termination {
    pub fn describe(&self) -> &'static str {
        match self {
            Termination::Running => "running",
            Termination::Converged => "converged: relative decrease below tolerance",
            Termination::SmallStep => "converged: step below tolerance",
            Termination::ZeroCost => "converged: cost is zero",
            Termination::MaxIterations => "stopped at the iteration cap",
            Termination::LambdaTooLarge => "stopped: damping exceeded its maximum",
            Termination::TrustRegionTooSmall => "stopped: the trust region shrank to nothing",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Report {
    pub initial_cost: f64,
    pub trials: Vec<Trial>,
    pub termination: Termination,
    /// Stored nonzeros of Ω (lower triangle, diagonal included).
    pub nnz_omega: usize,
    /// Nonzeros of its Cholesky factor L under the ordering used.
    pub nnz_l: usize,
}

impl Report {
    pub(crate) fn new(initial_cost: f64, nnz_omega: usize, nnz_l: usize) -> Self {
        Report {
            initial_cost,
            trials: Vec::new(),
            termination: Termination::Running,
            nnz_omega,
            nnz_l,
        }
    }

    /// The accepted steps, in order.
    pub fn steps(&self) -> Vec<Trial> {
        self.trials.iter().copied().filter(|t| t.accepted).collect()
    }

    /// J at the returned estimate.
    pub fn final_cost(&self) -> f64 {
        self.trials
            .iter()
            .rev()
            .find(|t| t.accepted)
            .map_or(self.initial_cost, |t| t.cost)
    }

    /// J after each accepted step, starting with the initial cost:
    /// the chapter's "3780 → 599 → 161 → 117".
    pub fn cost_history(&self) -> Vec<f64> {
        std::iter::once(self.initial_cost)
            .chain(self.trials.iter().filter(|t| t.accepted).map(|t| t.cost))
            .collect()
    }

    pub fn iterations(&self) -> usize {
        self.trials.len()
    }
}
