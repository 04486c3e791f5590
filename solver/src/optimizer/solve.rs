//! `solve` — Springs' default solve of a whole graph: a start, a back end,
//! and an honest word on where it stopped.
//!
//! The chapter's Levenberg–Marquardt (its third box, [`levenberg_marquardt`](super::levenberg_marquardt))
//! stays what w15.1 replays. It is not the default here, because measured on
//! real graphs from their files' values it stops on its trial cap far above
//! the minimum (ϱ sits near ½, so Nielsen's factor leaves λ where two early
//! rejections put it, and J creeps down a fraction of a percent a trial).
//!
//! What was tried (`springs solve FILE --method M --init I`, J after the solve,
//! trials in brackets; the cap is 100):
//!
//! ```text
//!             start      dogleg                 chapter's LM           Gauss–Newton
//! INTEL       chordal    107.919060574 (4)      107.919060598 (87)     107.919060574 (4)
//!             odometry   251.220890734 (cap)    5417.666248042 (cap)   107.919060574 (6)
//!             file       182.841515845 (cap)    5420.087982252 (cap)   107.919060574 (6)
//! MITb        chordal    20.603473520 (17)      20.603473520 (19)      20.603473520 (7)
//!             odometry   1290.715116764 (cap)   528.101126372 (cap)    385.119491963 (29)
//!             file       1290.715116767 (cap)   527.883074643 (cap)    385.119491963 (29)
//! M3500       chordal    68.957439124 (5)       68.957439124 (14)      68.957439124 (5)
//!             file       68.957439124 (7)       68.957439124 (30)      68.957439124 (7)
//!             odometry   68.957439124 (7)       68.957439124 (30)      68.957439124 (7)
//! city10000   chordal    255.993725299 (4)      255.993725299 (14)     255.993725299 (4)
//!             file       255.993725299 (7)      255.993725299 (16)     255.993725299 (7)
//!             odometry   255.993725299 (7)      255.993725299 (16)     255.993725299 (7)
//! ```
//!
//! The start decides: from the chordal start every back end reaches the
//! lowest minimum of every graph, MITb's at 20.603 — far below the 385.12
//! where Gauss–Newton from the file stops and the 262.66 that was the
//! lowest known — and INTEL's in 4 trials. Among the back ends, Gauss–Newton
//! is as fast there but diverges from a poor start on landmark graphs (it
//! takes every step); the chapter's LM needs 3–20× the trials (87 on INTEL,
//! creeping). Powell's dogleg takes Gauss–Newton's steps while they pay and
//! a trust-region step when they do not, and a rejected trial costs it no
//! factorization. The default is the measured best: the chordal start
//! ([`Init::Chordal`]) and Powell's dogleg ([`dogleg`](super::dogleg)).
//! From the files' own values no back end reaches MITb's or (but for
//! Gauss–Newton) INTEL's minimum: a local method cannot repair the headings.

use super::{
    dogleg::{Dogleg, DoglegConfig},
    gauss_newton_with, GnConfig, LevenbergMarquardt, LmConfig, Solution, Termination, TrialMethod,
    Workspace,
};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::initialize::{initialize, Init};
use crate::ordering::Ordering;
use crate::variables::Values;

/// Which optimizer a [`solve`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// Powell's dogleg (the default).
    Dogleg,
    /// The chapter's Levenberg–Marquardt box.
    LevenbergMarquardt,
    /// The chapter's Gauss–Newton box.
    GaussNewton,
}

impl Method {
    pub const ALL: [Method; 3] = [
        Method::Dogleg,
        Method::LevenbergMarquardt,
        Method::GaussNewton,
    ];

    /// The CLI's name: `dogleg`, `lm`, `gn`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Dogleg => "dogleg",
            Method::LevenbergMarquardt => "lm",
            Method::GaussNewton => "gn",
        }
    }

    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct SolveConfig {
    pub method: Method,
    pub init: Init,
    pub max_iterations: usize,
    pub relative_tolerance: f64,
    /// Levenberg–Marquardt's λ₀ (ignored by the other methods).
    pub lambda_initial: f64,
    pub ordering: Ordering,
}

impl Default for SolveConfig {
    fn default() -> Self {
        SolveConfig {
            method: Method::Dogleg,
            init: Init::Chordal,
            max_iterations: 100,
            relative_tolerance: 1e-10,
            lambda_initial: LmConfig::default().lambda_initial,
            ordering: Ordering::Amd,
        }
    }
}

/// Past this predicted decrease of one more Gauss–Newton step, relative to
/// J, a solve is not called converged whatever its stopping rule said.
pub const CONVERGED_PREDICTED_DECREASE: f64 = 1e-6;

/// A solve and what is known about where it stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct Solved {
    pub solution: Solution,
    /// The start used, and J there.
    pub init: Init,
    pub start_cost: f64,
    /// ‖g‖₂ = ‖Σ Jᵀr̃‖ at the returned estimate.
    pub gradient_norm: f64,
    /// What one more Gauss–Newton step from the estimate predicts it would
    /// take off J, `−½ gᵀΔ` (0 at a minimum).
    pub predicted_decrease: f64,
    /// The stopping rule fired (not the cap, not a stall) and the predicted
    /// decrease is below [`CONVERGED_PREDICTED_DECREASE`]·J.
    pub converged: bool,
}

impl Solved {
    /// One line for a person: why it stopped and, when it did not
    /// converge, what to try.
    pub fn verdict(&self) -> String {
        let r = &self.solution.report;
        let j = r.final_cost();
        if self.converged {
            return format!("converged ({})", r.termination.describe());
        }
        let why = match r.termination {
            Termination::MaxIterations => format!(
                "not converged: stopped on the cap of {} trials",
                r.iterations()
            ),
            Termination::LambdaTooLarge | Termination::TrustRegionTooSmall => {
                format!("not converged: {}", r.termination.describe())
            }
            _ => "not converged".to_string(),
        };
        format!(
            "{why}; one more Gauss–Newton step predicts J lower by {:.3e} ({:.1e} of J); \
             try --max-iterations, --init chordal, or --method dogleg",
            self.predicted_decrease,
            self.predicted_decrease / j.max(f64::MIN_POSITIVE)
        )
    }
}

/// Starts `graph` from `values` as `config.init` says, solves it with
/// `config.method`, and measures the gradient where it stopped.
pub fn solve(
    graph: &FactorGraph,
    values: &Values,
    config: &SolveConfig,
) -> Result<Solved, SolverError> {
    let start = initialize(graph, values, config.init)?;
    let mut ws = Workspace::new(graph, &start, &config.ordering)?;
    let start_cost = graph.cost(&start);
    let solution = match config.method {
        Method::Dogleg => {
            let c = DoglegConfig {
                max_iterations: config.max_iterations,
                relative_tolerance: config.relative_tolerance,
                ordering: config.ordering.clone(),
                ..DoglegConfig::default()
            };
            Dogleg::new(graph, &mut ws, start, c)?.run(graph, &mut ws)?
        }
        Method::LevenbergMarquardt => {
            let c = LmConfig {
                max_iterations: config.max_iterations,
                relative_tolerance: config.relative_tolerance,
                lambda_initial: config.lambda_initial,
                ordering: config.ordering.clone(),
                ..LmConfig::default()
            };
            LevenbergMarquardt::new(graph, &mut ws, start, c)?.run(graph, &mut ws)?
        }
        Method::GaussNewton => {
            let c = GnConfig {
                max_iterations: config.max_iterations,
                relative_tolerance: config.relative_tolerance,
                ordering: config.ordering.clone(),
                ..GnConfig::default()
            };
            gauss_newton_with(graph, &mut ws, start, &c)?
        }
    };
    let (gradient_norm, predicted_decrease) = gradient_at(graph, &mut ws, &solution.values)?;
    let j = solution.report.final_cost();
    let stopped_by_rule = matches!(
        solution.report.termination,
        Termination::Converged | Termination::SmallStep | Termination::ZeroCost
    );
    let converged =
        stopped_by_rule && (predicted_decrease <= CONVERGED_PREDICTED_DECREASE * j || j <= 1e-20);
    Ok(Solved {
        solution,
        init: config.init,
        start_cost,
        gradient_norm,
        predicted_decrease,
        converged,
    })
}

/// ‖g‖ and the Gauss–Newton step's predicted decrease at `values`.
fn gradient_at(
    graph: &FactorGraph,
    ws: &mut Workspace,
    values: &Values,
) -> Result<(f64, f64), SolverError> {
    ws.linearize(graph, values)?;
    let g = ws.normal.b.iter().map(|b| b * b).sum::<f64>().sqrt();
    let predicted = match ws.solve(None) {
        Ok(()) => {
            -0.5 * ws
                .delta
                .iter()
                .zip(&ws.normal.b)
                .map(|(d, b)| d * b)
                .sum::<f64>()
        }
        // Ω singular at the estimate: no Gauss–Newton prediction.
        Err(_) => f64::NAN,
    };
    Ok((g, predicted))
}
