//! One adapter per solver, each turning a [`Problem`](crate::problems::Problem)
//! into that solver's own problem once (not timed) and then solving it from
//! the initial values (timed): ours in [`springs`], the peers in [`factrs`]
//! and [`tiny_solver`] (native only — they are not built for wasm).
//!
//! Every adapter gets the same [`Rule`] and hands back an [`Outcome`] in our
//! [`Values`], so the final ½Σ‖r̃‖² of every solver is evaluated by one cost
//! function, ours, and `|ΔJ|/J` compares estimates rather than each solver's
//! own bookkeeping.

use std::fmt;

use springs_solver::Values;

#[cfg(not(target_family = "wasm"))]
pub mod factrs;
pub mod springs;
#[cfg(not(target_family = "wasm"))]
pub mod tiny_solver;

/// Which optimizer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    LevenbergMarquardt,
    GaussNewton,
}

impl Method {
    pub fn name(&self) -> &'static str {
        match self {
            Method::LevenbergMarquardt => "LM",
            Method::GaussNewton => "GN",
        }
    }
}

/// The stopping rule every solver is given: stop when an accepted step
/// decreases the cost by less than `relative_tolerance` of it, or after
/// `max_iterations`; LM starts from damping `lambda_initial` where the
/// solver lets it be set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rule {
    pub relative_tolerance: f64,
    pub max_iterations: usize,
    pub lambda_initial: f64,
}

impl Default for Rule {
    /// Our solver's defaults (the chapter's λ₀ = 1e-3).
    fn default() -> Self {
        Rule {
            relative_tolerance: 1e-6,
            max_iterations: 100,
            lambda_initial: 1e-3,
        }
    }
}

/// What one solve produced.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Linear solves (LM: trials, accepted or rejected; GN: steps).
    pub iterations: usize,
    /// The final estimate, in our variables.
    pub values: Values,
    /// The solver's own final cost as ½Σ‖r̃‖², where it differs from ours
    /// in definition (factrs's SE(2) Log), else `None`.
    pub own_cost: Option<f64>,
}

/// Why an adapter could not build or solve a problem.
#[derive(Clone, Debug, PartialEq)]
pub enum PeerError {
    /// The problem has a factor the adapter has no translation for.
    Unsupported {
        solver: &'static str,
        factor: String,
    },
    /// The solver itself failed.
    Failed {
        solver: &'static str,
        message: String,
    },
}

impl fmt::Display for PeerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PeerError::Unsupported { solver, factor } => {
                write!(f, "{solver}: no translation for the factor {factor}")
            }
            PeerError::Failed { solver, message } => write!(f, "{solver} failed: {message}"),
        }
    }
}

impl std::error::Error for PeerError {}

/// A solver ready to run one problem repeatedly.
pub trait Prepared {
    /// The solver's name, as in the table.
    fn name(&self) -> &'static str;
    /// Untimed preparation before each timed solve (a peer that consumes
    /// its graph gets a fresh copy here).
    fn reset(&mut self) {}
    /// Solves from the initial values; everything inside is timed.
    fn solve(&mut self, method: Method, rule: &Rule) -> Result<Outcome, PeerError>;
}
