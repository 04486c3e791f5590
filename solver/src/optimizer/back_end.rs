//! The robust back ends as a typed menu: what a figure offers on its robust
//! factors, each with its parameter's symbol, unit and range.
//!
//! A back end is a kernel solved by Levenberg–Marquardt (L2, Huber, Cauchy,
//! Geman–McClure, DCS, TLS), or graduated non-convexity annealing towards
//! Geman–McClure or TLS. Every parameter is in σ of the whitened residual
//! except DCS's Φ, which is in σ² (its kink sits at √Φ σ). The ranges are
//! the ones a reader can dial: a value outside is refused with the unit the
//! parameter is in.
//!
//! ```
//! use springs_solver::optimizer::{BackEnd, BackEndKind};
//! let gnc = BackEndKind::from_name("gnc-gm").unwrap();
//! let b = gnc.with(1.0).unwrap();
//! assert_eq!(b.kernel().name(), "gm"); // what goes on the robust factors
//! assert!(b.is_gnc());
//! let dcs = BackEndKind::Dcs.parameter().unwrap();
//! assert_eq!((dcs.symbol, dcs.unit.symbol()), ("Φ", "σ²"));
//! assert!(BackEndKind::Dcs.with(50.0).unwrap_err().to_string().contains("σ²"));
//! assert_eq!(BackEnd::from_name("dcs", 1.0).unwrap().name(), "dcs");
//! ```

use std::fmt;

use super::gnc::graduated_non_convexity;
use super::TrialMethod;
use super::{GncConfig, GncError, GncReport, LevenbergMarquardt, Report, Workspace};
use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::kernels::{GncFamily, Kernel, KernelError, Scale};
use crate::variables::Values;

/// Which back end, before its parameter is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BackEndKind {
    L2,
    Huber,
    Cauchy,
    GemanMcClure,
    Dcs,
    Tls,
    GncGm,
    GncTls,
}

/// What a parameter is measured in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Standard deviations of the whitened residual.
    Sigma,
    /// Squared standard deviations (DCS's Φ).
    SigmaSquared,
}

impl Unit {
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::Sigma => "σ",
            Unit::SigmaSquared => "σ²",
        }
    }
}

/// A back end's parameter: its symbol, unit and the range a reader dials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameter {
    /// `k`, `c` or `Φ`.
    pub symbol: &'static str,
    pub unit: Unit,
    pub min: f64,
    pub max: f64,
    /// The slider's step.
    pub step: f64,
    pub default: f64,
}

/// Every range is 0.1–5 in steps of 0.1, starting at 1 (the chapter's).
const fn parameter(symbol: &'static str, unit: Unit) -> Parameter {
    Parameter {
        symbol,
        unit,
        min: 0.1,
        max: 5.0,
        step: 0.1,
        default: 1.0,
    }
}

/// The parameter's value was outside its range (or not a number).
#[derive(Clone, Debug, PartialEq)]
pub struct OutOfRange {
    pub back_end: BackEndKind,
    pub value: f64,
    pub parameter: Parameter,
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = &self.parameter;
        let unit = p.unit.symbol();
        write!(
            f,
            "kernel parameter must be between {} {unit} and {} {unit} for {}'s {}, got {}",
            p.min,
            p.max,
            self.back_end.label(),
            p.symbol,
            self.value
        )
    }
}

impl std::error::Error for OutOfRange {}

impl BackEndKind {
    /// Every back end, in the order figures list them.
    pub const ALL: [BackEndKind; 8] = [
        BackEndKind::L2,
        BackEndKind::Huber,
        BackEndKind::Cauchy,
        BackEndKind::GemanMcClure,
        BackEndKind::Dcs,
        BackEndKind::Tls,
        BackEndKind::GncGm,
        BackEndKind::GncTls,
    ];

    /// The stable short name: `l2`, `huber`, `cauchy`, `gm`, `dcs`, `tls`,
    /// `gnc-gm`, `gnc-tls`.
    pub fn name(self) -> &'static str {
        match self {
            BackEndKind::L2 => "l2",
            BackEndKind::Huber => "huber",
            BackEndKind::Cauchy => "cauchy",
            BackEndKind::GemanMcClure => "gm",
            BackEndKind::Dcs => "dcs",
            BackEndKind::Tls => "tls",
            BackEndKind::GncGm => "gnc-gm",
            BackEndKind::GncTls => "gnc-tls",
        }
    }

    pub fn from_name(name: &str) -> Option<BackEndKind> {
        BackEndKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The name a reader sees in a menu.
    pub fn label(self) -> &'static str {
        match self {
            BackEndKind::L2 => "L2 (least squares)",
            BackEndKind::Huber => "Huber",
            BackEndKind::Cauchy => "Cauchy",
            BackEndKind::GemanMcClure => "Geman–McClure",
            BackEndKind::Dcs => "Dynamic covariance scaling",
            BackEndKind::Tls => "Truncated least squares",
            BackEndKind::GncGm => "GNC → Geman–McClure",
            BackEndKind::GncTls => "GNC → truncated least squares",
        }
    }

    /// The parameter, or `None` for L2 (which has none).
    pub fn parameter(self) -> Option<Parameter> {
        match self {
            BackEndKind::L2 => None,
            BackEndKind::Huber => Some(parameter("k", Unit::Sigma)),
            BackEndKind::Dcs => Some(parameter("Φ", Unit::SigmaSquared)),
            _ => Some(parameter("c", Unit::Sigma)),
        }
    }

    pub fn is_gnc(self) -> bool {
        matches!(self, BackEndKind::GncGm | BackEndKind::GncTls)
    }

    /// The parameter a slider dials: this back end's, or for L2 (which
    /// ignores it) the common `scale` in σ, so a slider has one range.
    pub fn range(self) -> Parameter {
        self.parameter()
            .unwrap_or_else(|| parameter("scale", Unit::Sigma))
    }

    /// `value` if it lies in [`range`](Self::range).
    pub fn check(self, value: f64) -> Result<f64, OutOfRange> {
        let parameter = self.range();
        if value >= parameter.min && value <= parameter.max {
            Ok(value)
        } else {
            Err(OutOfRange {
                back_end: self,
                value,
                parameter,
            })
        }
    }

    /// The back end with its parameter, checked against its range.
    pub fn with(self, value: f64) -> Result<BackEnd, OutOfRange> {
        let value = self.check(value)?;
        let scale = Scale::new(value).map_err(|_| OutOfRange {
            back_end: self,
            value,
            parameter: parameter("scale", Unit::Sigma),
        })?;
        Ok(match self {
            BackEndKind::L2 => BackEnd::Kernel(Kernel::L2),
            BackEndKind::Huber => BackEnd::Kernel(Kernel::Huber(scale)),
            BackEndKind::Cauchy => BackEnd::Kernel(Kernel::Cauchy(scale)),
            BackEndKind::GemanMcClure => BackEnd::Kernel(Kernel::GemanMcClure(scale)),
            BackEndKind::Dcs => BackEnd::Kernel(Kernel::Dcs(scale)),
            BackEndKind::Tls => BackEnd::Kernel(Kernel::TruncatedLeastSquares(scale)),
            BackEndKind::GncGm => BackEnd::Gnc(GncFamily::GemanMcClure, scale),
            BackEndKind::GncTls => BackEnd::Gnc(GncFamily::TruncatedLeastSquares, scale),
        })
    }
}

/// A robust back end with its parameter: a kernel solved by LM, or
/// graduated non-convexity towards a family's kernel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BackEnd {
    /// One LM solve with this kernel on the robust factors.
    Kernel(Kernel),
    /// GNC towards the family's kernel with this c.
    Gnc(GncFamily, Scale),
}

/// What a [`BackEnd`] returns.
#[derive(Clone, Debug, PartialEq)]
pub struct BackEndSolution {
    pub values: Values,
    /// The (last) LM solve.
    pub lm: Report,
    /// The annealing, for a GNC back end.
    pub gnc: Option<GncReport>,
}

impl BackEnd {
    /// Every back-end name, in [`BackEndKind::ALL`]'s order.
    pub const NAMES: [&'static str; 8] = [
        "l2", "huber", "cauchy", "gm", "dcs", "tls", "gnc-gm", "gnc-tls",
    ];

    /// A back end by name, with any positive parameter (no menu range:
    /// for programs and the CLI; figures use [`BackEndKind::with`]).
    pub fn from_name(name: &str, param: f64) -> Result<BackEnd, KernelError> {
        match GncFamily::from_name(name) {
            Some(family) => Ok(BackEnd::Gnc(family, Scale::new(param)?)),
            None => Ok(BackEnd::Kernel(Kernel::from_name(name, param)?)),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            BackEnd::Kernel(k) => k.name(),
            BackEnd::Gnc(f, _) => f.name(),
        }
    }

    pub fn is_gnc(&self) -> bool {
        matches!(self, BackEnd::Gnc(..))
    }

    /// The kernel to put on the robust factors (for GNC, the one it ends on).
    pub fn kernel(&self) -> Kernel {
        match *self {
            BackEnd::Kernel(k) => k,
            BackEnd::Gnc(f, c) => f.target(c),
        }
    }

    /// Solves `graph` (whose robust factors already carry
    /// [`kernel`](Self::kernel)) from `initial`: LM with `config.lm`, or GNC.
    pub fn solve(
        &self,
        graph: &FactorGraph,
        initial: Values,
        config: &GncConfig,
    ) -> Result<BackEndSolution, GncError> {
        match self {
            BackEnd::Kernel(_) => {
                let mut ws = Workspace::new(graph, &initial, &config.lm.ordering)?;
                ws.set_schur(config.lm.schur);
                let s = LevenbergMarquardt::new(graph, &mut ws, initial, config.lm.clone())?
                    .run(graph, &mut ws)?;
                Ok(BackEndSolution {
                    values: s.values,
                    lm: s.report,
                    gnc: None,
                })
            }
            BackEnd::Gnc(..) => {
                let s = graduated_non_convexity(graph, initial, config)?;
                let lm = s
                    .report
                    .iterations
                    .last()
                    .map(|i| i.lm.clone())
                    .ok_or(GncError::Solver(SolverError::EmptyGraph))?;
                Ok(BackEndSolution {
                    values: s.values,
                    lm,
                    gnc: Some(s.report),
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_round_trips_its_name_and_builds_its_back_end() {
        for kind in BackEndKind::ALL {
            assert_eq!(BackEndKind::from_name(kind.name()), Some(kind));
            let b = kind.with(1.0).unwrap();
            assert_eq!(b.name(), kind.name());
            assert_eq!(b.is_gnc(), kind.is_gnc());
            assert_eq!(b, BackEnd::from_name(kind.name(), 1.0).unwrap());
        }
        assert_eq!(BackEnd::NAMES, BackEndKind::ALL.map(BackEndKind::name));
        assert_eq!(BackEndKind::from_name("tukey"), None);
    }

    #[test]
    fn a_value_outside_the_range_is_refused_in_its_unit() {
        for bad in [0.0, 0.05, 5.01, f64::NAN, f64::INFINITY, -1.0] {
            for kind in BackEndKind::ALL {
                assert!(kind.with(bad).is_err(), "{} accepted {bad}", kind.name());
            }
        }
        let e = BackEndKind::Dcs.with(6.0).unwrap_err().to_string();
        assert!(e.contains("σ²") && e.contains("Φ"), "{e}");
        let e = BackEndKind::Huber.with(6.0).unwrap_err().to_string();
        assert!(e.contains(" σ ") && e.contains("k"), "{e}");
        assert_eq!(BackEndKind::L2.with(5.0).unwrap().kernel(), Kernel::L2);
    }
}
