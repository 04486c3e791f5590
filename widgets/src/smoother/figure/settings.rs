//! The figure's controls as validated values: the false closure in or out
//! and its lie, the robust back end on every factor, and the start.

use springs_scenes::apartment::Start;
use springs_scenes::outliers::DEFAULT_LIE;
use springs_solver::optimizer::{BackEnd, BackEndKind};

use super::error::SmootherError;

/// The false closure's lie is dialled between 0 and this, in metres.
pub const MAX_LIE: f64 = 5.0;
/// The largest seed a JavaScript number holds exactly.
pub const MAX_SEED: f64 = 9_007_199_254_740_991.0;

/// The back ends w15.1 offers (on every factor), in menu order (their
/// names, labels, parameters and ranges are the solver's [`BackEndKind`]).
pub const BACK_ENDS: [BackEndKind; 6] = [
    BackEndKind::L2,
    BackEndKind::Huber,
    BackEndKind::Cauchy,
    BackEndKind::GemanMcClure,
    BackEndKind::Dcs,
    BackEndKind::GncGm,
];

/// Where the optimizer starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartName {
    /// Dead reckoning: the odometry chained as reported.
    Odometry,
    /// The bad start: the front end that believed the false closure
    /// relocalized through it ([`Start::Relocalized`]); dead reckoning
    /// while no false closure is injected.
    Bad,
}

impl StartName {
    pub fn parse(name: &str) -> Result<Self, SmootherError> {
        match name {
            "odometry" => Ok(StartName::Odometry),
            "bad" => Ok(StartName::Bad),
            other => Err(SmootherError::UnknownStart {
                name: other.to_string(),
            }),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StartName::Odometry => "odometry",
            StartName::Bad => "bad",
        }
    }

    pub(crate) fn start(self) -> Start {
        match self {
            StartName::Odometry => Start::DeadReckoning,
            StartName::Bad => Start::Relocalized,
        }
    }
}

/// The figure's settings, all validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub inject: bool,
    /// The false closure's error, m.
    pub lie: f64,
    /// One of [`BACK_ENDS`].
    pub kernel: BackEndKind,
    /// Huber's k, the others' c (σ), DCS's Φ (σ²), in the kind's range.
    pub kernel_param: f64,
    pub start: StartName,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            inject: false,
            lie: DEFAULT_LIE,
            kernel: BackEndKind::L2,
            kernel_param: 1.0,
            start: StartName::Odometry,
        }
    }
}

impl Settings {
    /// The back end the settings name.
    pub fn back_end(&self) -> Result<BackEnd, SmootherError> {
        Ok(self.kernel.with(self.kernel_param)?)
    }
}

/// The menu entry named `name`, or the refusal naming the menu.
pub(crate) fn back_end_named(name: &str) -> Result<BackEndKind, SmootherError> {
    BACK_ENDS
        .into_iter()
        .find(|k| k.name() == name)
        .ok_or_else(|| SmootherError::UnknownKernel {
            name: name.to_string(),
        })
}
