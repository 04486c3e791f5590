//! What the smoother figure and a reader's file refuse, and why, in words a
//! reader of the page can act on. The wasm facade turns each into a JavaScript exception with
//! this `Display` as its message.

use std::fmt;

use springs_scenes::apartment::{ApartmentError, StartError};
use springs_scenes::g2o::{ConvertError, ExportError, G2oError};
use springs_scenes::outliers::OutlierError;
use springs_scenes::scene::SceneError;
use springs_solver::kernels::KernelError;
use springs_solver::optimizer::{GncError, OutOfRange as BackEndRange};
use springs_solver::SolverError;

use crate::input::{CanvasError, OutOfRange};

/// A refused setting, or a solve that failed.
#[derive(Clone, Debug, PartialEq)]
pub enum SmootherError {
    /// A number outside its range: "lie must be between 0 and 5 m, got 12".
    OutOfRange(OutOfRange),
    /// w15.1 runs on the Apartment only.
    UnknownScene {
        name: String,
    },
    /// Not a whole number a JavaScript number holds exactly.
    BadSeed {
        value: f64,
    },
    UnknownKernel {
        name: String,
    },
    UnknownStart {
        name: String,
    },
    Canvas(CanvasError),
    Solver(SolverError),
    Gnc(GncError),
    Kernel(KernelError),
    /// A back end's parameter outside its range.
    BackEndRange(BackEndRange),
    Scene(SceneError),
    Outlier(OutlierError),
    Apartment(ApartmentError),
    Start(StartError),
    /// A download's format or values named wrongly (`export`).
    UnknownExport {
        what: &'static str,
        name: String,
    },
    /// The graph could not be written as a file.
    Export(ExportError),
}

impl fmt::Display for SmootherError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SmootherError::OutOfRange(e) => write!(f, "{e}"),
            SmootherError::UnknownScene { name } => {
                write!(f, "unknown scene '{name}': w15.1 runs on 'apartment'")
            }
            SmootherError::BadSeed { value } => write!(
                f,
                "seed must be a whole number between 0 and 2^53 − 1, got {value}"
            ),
            SmootherError::UnknownKernel { name } => write!(
                f,
                "kernel must be one of {}, got '{name}'",
                super::settings::BACK_ENDS.map(|k| k.name()).join(", ")
            ),
            SmootherError::UnknownStart { name } => {
                write!(f, "init must be 'odometry' or 'bad', got '{name}'")
            }
            SmootherError::Canvas(e) => write!(f, "{e}"),
            SmootherError::Solver(e) => write!(f, "{e}"),
            SmootherError::Gnc(e) => write!(f, "{e}"),
            SmootherError::Kernel(e) => write!(f, "{e}"),
            SmootherError::BackEndRange(e) => write!(f, "{e}"),
            SmootherError::Scene(e) => write!(f, "{e}"),
            SmootherError::Outlier(e) => write!(f, "{e}"),
            SmootherError::Apartment(e) => write!(f, "{e}"),
            SmootherError::Start(e) => write!(f, "{e}"),
            SmootherError::UnknownExport { what, name } => match *what {
                "format" => write!(f, "format must be 'g2o' or 'json', got '{name}'"),
                _ => write!(f, "values must be 'start' or 'estimate', got '{name}'"),
            },
            SmootherError::Export(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SmootherError {}

macro_rules! wrap {
    ($error:ident: $($t:ty => $v:ident),* $(,)?) => {$(
        impl From<$t> for $error {
            fn from(e: $t) -> Self {
                $error::$v(e)
            }
        }
    )*};
}

wrap!(
    SmootherError:
    OutOfRange => OutOfRange,
    CanvasError => Canvas,
    SolverError => Solver,
    GncError => Gnc,
    KernelError => Kernel,
    BackEndRange => BackEndRange,
    SceneError => Scene,
    OutlierError => Outlier,
    ApartmentError => Apartment,
    StartError => Start,
    ExportError => Export,
);

/// What a reader's file ([`FileSolve`](super::FileSolve)) refuses. Its own
/// enum, not more of [`SmootherError`]'s: the chapter's module has no file
/// reader, and would otherwise carry the reader's and the converter's
/// messages (README, "The bundle's bytes").
#[derive(Clone, Debug, PartialEq)]
pub enum FileError {
    /// A graph file that did not read: the reader's error names the line.
    Read(G2oError),
    /// A graph file that read but does not make a solvable graph.
    Convert(ConvertError),
    Solver(SolverError),
    Canvas(CanvasError),
}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FileError::Read(e) => write!(f, "{e}"),
            FileError::Convert(e) => write!(f, "{e}"),
            FileError::Solver(e) => write!(f, "{e}"),
            FileError::Canvas(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for FileError {}

wrap!(
    FileError:
    G2oError => Read,
    ConvertError => Convert,
    SolverError => Solver,
    CanvasError => Canvas,
);
