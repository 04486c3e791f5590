//! The problems the side-by-side bench solves: the Apartment scene, the
//! synthetic loop at three sizes, and the two g2o benchmark files.
//!
//! Every problem is put in one canonical form before any solver sees it, so
//! ours and the peers minimise the same ½Σ‖r̃‖²: every factor with the plain
//! L2 kernel, and the gauge fixed by one σ = 1e-3 prior on pose 0 (the
//! converter's anchor for the g2o files; for the scenes, their own prior on
//! x₀ keeps its mean and gets σ = 1e-3 on x, y and θ).

use std::fmt;
use std::path::{Path, PathBuf};

use springs_scenes::apartment::{apartment, DEFAULT_SEED};
use springs_scenes::g2o::{read_file, to_factor_graph};
use springs_scenes::synthetic::synthetic_loop;
use springs_solver::factors::PosePrior;
use springs_solver::{Factor, FactorGraph, FactorModel, Kernel, Noise, Values};

/// σ of the gauge prior on pose 0, on every axis.
pub const PRIOR_SIGMA: f64 = 1e-3;
/// Seed of the synthetic loops.
pub const SYNTHETIC_SEED: u64 = 7;
/// Sizes of the synthetic loops, in poses.
pub const SYNTHETIC_SIZES: [usize; 3] = [500, 2000, 10_000];

/// One benchmark problem: a name, a graph and where the solvers start.
#[derive(Clone, Debug)]
pub struct Problem {
    pub name: String,
    pub graph: FactorGraph,
    pub initial: Values,
}

impl Problem {
    /// Poses, landmarks and factors, for the table.
    pub fn size(&self) -> String {
        format!(
            "{} poses, {} landmarks, {} factors",
            self.initial.poses.len(),
            self.initial.landmarks.len(),
            self.graph.len()
        )
    }
}

/// Why a problem could not be set up.
#[derive(Debug)]
pub enum ProblemError {
    /// A dataset file could not be read or converted.
    Dataset { path: PathBuf, message: String },
    /// The problem has no pose 0 to anchor.
    NoPoses { name: String },
    /// The σ = 1e-3 prior could not be built (never for finite poses).
    Prior { name: String, message: String },
}

impl fmt::Display for ProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProblemError::Dataset { path, message } => {
                write!(f, "dataset {}: {message}", path.display())
            }
            ProblemError::NoPoses { name } => write!(f, "{name}: no pose 0 to anchor"),
            ProblemError::Prior { name, message } => {
                write!(f, "{name}: the pose-0 prior: {message}")
            }
        }
    }
}

impl std::error::Error for ProblemError {}

/// The canonical form: L2 everywhere, one σ = 1e-3 prior on pose 0 (an
/// existing prior on pose 0 keeps its mean; priors on other poses stay).
fn canonical(name: &str, graph: &FactorGraph, initial: Values) -> Result<Problem, ProblemError> {
    let first = *initial.poses.first().ok_or_else(|| ProblemError::NoPoses {
        name: name.to_string(),
    })?;
    let prior_err = |e: &dyn fmt::Display| ProblemError::Prior {
        name: name.to_string(),
        message: e.to_string(),
    };
    let noise = Noise::isotropic(PRIOR_SIGMA).map_err(|e| prior_err(&e))?;
    let mut out = FactorGraph::new();
    let mut anchored = false;
    for f in graph.factors() {
        let factor = match &f.model {
            FactorModel::PosePrior(p) if p.pose() == 0 => {
                if anchored {
                    continue;
                }
                anchored = true;
                let m = p.mean;
                Factor::from(
                    PosePrior::new(0, [m.x(), m.y(), m.theta()], noise)
                        .map_err(|e| prior_err(&e))?,
                )
            }
            _ => f.clone(),
        };
        out.add(factor.with_kernel(Kernel::L2));
    }
    if !anchored {
        let prior = PosePrior::new(0, [first.x(), first.y(), first.theta()], noise)
            .map_err(|e| prior_err(&e))?;
        out.add(prior);
    }
    Ok(Problem {
        name: name.to_string(),
        graph: out,
        initial,
    })
}

/// The Apartment scene of the chapter, seed [`DEFAULT_SEED`].
pub fn apartment_problem() -> Result<Problem, ProblemError> {
    let s = apartment(DEFAULT_SEED);
    canonical("Apartment", s.graph(), s.initial.clone())
}

/// `synthetic_loop(n, SYNTHETIC_SEED)`: poses, landmarks with range–bearing
/// sightings, odometry and loop closures.
pub fn synthetic_problem(n: usize) -> Result<Problem, ProblemError> {
    let s = synthetic_loop(n, SYNTHETIC_SEED);
    canonical(&format!("synthetic {n}"), s.graph(), s.initial.clone())
}

/// A g2o file through the scenes' converter (which adds the σ = 1e-3 anchor
/// on the first pose when the file has no gauge of its own).
pub fn g2o_problem(path: &Path) -> Result<Problem, ProblemError> {
    let dataset_err = |message: String| ProblemError::Dataset {
        path: path.to_path_buf(),
        message,
    };
    let file = read_file(path).map_err(|e| dataset_err(e.to_string()))?;
    let converted = to_factor_graph(&file).map_err(|e| dataset_err(e.to_string()))?;
    let name = path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    canonical(&name, &converted.graph, converted.values)
}

/// Where the g2o benchmark files live: `$SPRINGS_DATASETS`, else the
/// repository's `tests/datasets/`.
pub fn datasets_dir() -> PathBuf {
    std::env::var_os("SPRINGS_DATASETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/datasets")))
}

/// Every problem of the table, in its order; `quick` keeps the small ones.
pub fn all_problems(quick: bool) -> Vec<Result<Problem, ProblemError>> {
    let mut out = vec![apartment_problem()];
    for n in SYNTHETIC_SIZES {
        if !quick || n <= 2000 {
            out.push(synthetic_problem(n));
        }
    }
    out.push(g2o_problem(&datasets_dir().join("M3500.g2o")));
    if !quick {
        out.push(g2o_problem(&datasets_dir().join("city10000.g2o")));
    }
    out
}

/// One problem by its table name (`apartment`, `synthetic-2000`, `M3500`,
/// `city10000`), for the peak-memory child processes.
pub fn problem_by_name(name: &str) -> Option<Result<Problem, ProblemError>> {
    match name {
        "apartment" => Some(apartment_problem()),
        "M3500" | "city10000" => Some(g2o_problem(&datasets_dir().join(format!("{name}.g2o")))),
        _ => name
            .strip_prefix("synthetic-")
            .and_then(|n| n.parse().ok())
            .map(synthetic_problem),
    }
}
