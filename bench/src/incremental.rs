//! Issue 20's bench: `springs incremental`'s drive against GTSAM 4.3's
//! ISAM2 (the PyPI wheel, driven by `bench/gtsam_isam2.py`) on the same
//! steps of the same factors.
//!
//! The drive is handed to GTSAM as text ([`write_drive`]): each step's pose
//! with its value in the file, its odometry, and its factors with their
//! information matrices — so both smoothers add the same measurements in the
//! same order and start each new pose the same way, from their own
//! estimate. GTSAM's final estimate comes back as text too
//! ([`read_gtsam`]) and is scored by our cost function, so the J column
//! compares estimates under one objective.

use std::fmt::{self, Write as _};

use springs_solver::incremental::Schedule;
use springs_solver::{Factor, FactorModel, Kernel, Se2, Values};

/// Per-step wall times, summarized one way for both smoothers.
#[derive(Clone, Debug, PartialEq)]
pub struct StepTimes {
    pub steps: usize,
    pub total_ms: f64,
    pub p50_ms: f64,
    pub p99_ms: f64,
    pub max_ms: f64,
}

impl StepTimes {
    /// Nearest-rank percentiles (the CLI's).
    pub fn new(step_ms: &[f64]) -> StepTimes {
        let mut sorted = step_ms.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let pct = |p: f64| {
            if n == 0 {
                f64::NAN
            } else {
                sorted[((p * n as f64).ceil() as usize).clamp(1, n) - 1]
            }
        };
        StepTimes {
            steps: n,
            total_ms: sorted.iter().sum(),
            p50_ms: pct(0.5),
            p99_ms: pct(0.99),
            max_ms: sorted.last().copied().unwrap_or(f64::NAN),
        }
    }
}

/// Why the drive could not be handed over, or GTSAM's answer read.
#[derive(Clone, Debug, PartialEq)]
pub enum ExchangeError {
    /// The bench's GTSAM script knows pose priors and between factors
    /// with the plain L2 kernel only.
    Unsupported { factor: usize },
    /// A line of GTSAM's output that is not `T ms` or `POSE k x y θ`.
    BadLine { line: usize, text: String },
    /// GTSAM's output names a pose the problem does not have, or misses one.
    WrongPoses { expected: usize, got: usize },
}

impl fmt::Display for ExchangeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExchangeError::Unsupported { factor } => write!(
                f,
                "factor {factor} is not an L2 pose prior or between factor (the GTSAM script's only kinds)"
            ),
            ExchangeError::BadLine { line, text } => {
                write!(f, "GTSAM output line {line}: cannot read {text:?}")
            }
            ExchangeError::WrongPoses { expected, got } => {
                write!(f, "GTSAM returned {got} poses, the problem has {expected}")
            }
        }
    }
}

impl std::error::Error for ExchangeError {}

fn upper(info: &nalgebra::Matrix3<f64>) -> String {
    let i = info;
    format!(
        "{:e} {:e} {:e} {:e} {:e} {:e}",
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)]
    )
}

fn pose(x: &Se2) -> String {
    format!("{:e} {:e} {:e}", x.x(), x.y(), x.theta())
}

/// The drive as `bench/gtsam_isam2.py` reads it (its docstring has the
/// format). Numbers are written with every digit (`{:e}` round-trips).
pub fn write_drive(
    factors: &[Factor],
    initial: &Values,
    schedule: &Schedule,
) -> Result<String, ExchangeError> {
    let mut out = String::from("# springs incremental drive (bench/src/incremental.rs)\n");
    for step in schedule.steps() {
        let file = initial
            .poses
            .get(step.pose)
            .copied()
            .unwrap_or(Se2::new(0.0, 0.0, 0.0));
        let _ = writeln!(out, "STEP {} {}", step.pose, pose(&file));
        if let Some(odometry) = step.odometry {
            let _ = writeln!(out, "ODOM {}", pose(&odometry));
        }
        for &f in &step.factors {
            let factor = &factors[f];
            if factor.kernel != Kernel::L2 {
                return Err(ExchangeError::Unsupported { factor: f });
            }
            match &factor.model {
                FactorModel::Between(b) => {
                    let (i, j) = b.poses();
                    let info = b.noise.information();
                    let _ = writeln!(out, "BETWEEN {i} {j} {} {}", pose(&b.delta), upper(&info));
                }
                FactorModel::PosePrior(p) => {
                    let info = p.noise.information();
                    let _ = writeln!(out, "PRIOR {} {} {}", p.pose(), pose(&p.mean), upper(&info));
                }
                _ => return Err(ExchangeError::Unsupported { factor: f }),
            }
        }
    }
    Ok(out)
}

/// What GTSAM's drive returned.
#[derive(Clone, Debug, PartialEq)]
pub struct GtsamDrive {
    pub step_ms: Vec<f64>,
    /// `calculateEstimate()` after the last step.
    pub estimate: Values,
    /// `calculateBestEstimate()`: δ back-substituted through every clique.
    pub best: Values,
}

/// Reads GTSAM's per-step times and final estimates, laid out like
/// `initial`.
pub fn read_gtsam(text: &str, initial: &Values) -> Result<GtsamDrive, ExchangeError> {
    let mut out = GtsamDrive {
        step_ms: Vec::new(),
        estimate: initial.clone(),
        best: initial.clone(),
    };
    let n = initial.poses.len();
    let mut seen = [vec![false; n], vec![false; n]];
    for (i, line) in text.lines().enumerate() {
        let bad = || ExchangeError::BadLine {
            line: i + 1,
            text: line.to_string(),
        };
        let parts: Vec<&str> = line.split_whitespace().collect();
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
        match parts.as_slice() {
            ["T", t] => out.step_ms.push(num(t)?),
            [tag @ ("POSE" | "BEST"), k, x, y, theta] => {
                let which = usize::from(*tag == "BEST");
                let k: usize = k.parse().map_err(|_| bad())?;
                *seen[which].get_mut(k).ok_or_else(bad)? = true;
                let values = if which == 0 {
                    &mut out.estimate
                } else {
                    &mut out.best
                };
                values.poses[k] = Se2::new(num(x)?, num(y)?, num(theta)?);
            }
            [] => {}
            _ => return Err(bad()),
        }
    }
    for s in &seen {
        let got = s.iter().filter(|&&s| s).count();
        if got != n {
            return Err(ExchangeError::WrongPoses { expected: n, got });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use springs_solver::factors::{Between, PosePrior};
    use springs_solver::Noise;

    #[test]
    fn percentiles_are_nearest_rank() {
        let t: Vec<f64> = (1..=200).map(f64::from).collect();
        let s = StepTimes::new(&t);
        assert_eq!((s.p50_ms, s.p99_ms, s.max_ms), (100.0, 198.0, 200.0));
        assert_eq!(s.total_ms, 20100.0);
    }

    #[test]
    fn the_drive_round_trips_through_text() {
        let n = Noise::from_sigmas([0.1, 0.2, 0.05]).unwrap();
        let f: Vec<Factor> = vec![
            PosePrior::new(0, [0.0; 3], n).unwrap().into(),
            Between::new(0, 1, [1.0, 0.0, 0.1], n).unwrap().into(),
        ];
        let mut initial = Values::new();
        initial.poses = vec![Se2::new(0.0, 0.0, 0.0), Se2::new(1.0, 0.5, 0.0)];
        let text = write_drive(&f, &initial, &Schedule::new(&f, 2)).unwrap();
        // θ = 0.1 comes back from the stored rotation as atan2(sin, cos),
        // one ulp below: the exchange writes what the solver holds.
        let theta = (0.1f64.sin()).atan2(0.1f64.cos());
        assert!(text.contains(&format!(
            "STEP 1 1e0 5e-1 0e0\nODOM 1e0 0e0 {theta:e}\nBETWEEN 0 1"
        )));
        assert!(text.contains(" 1e2 0e0 0e0 2.5e1 0e0 4e2\n")); // 1/σ² on the diagonal
        let back = "T 0.5\nT 1.5\nPOSE 0 0 0 0\nPOSE 1 2 3 0.25\nBEST 0 0 0 0\nBEST 1 2 4 0.25\n";
        let g = read_gtsam(back, &initial).unwrap();
        assert_eq!(g.step_ms, vec![0.5, 1.5]);
        assert_eq!((g.estimate.poses[1].y(), g.best.poses[1].y()), (3.0, 4.0));
        assert!(matches!(
            read_gtsam("POSE 0 0 0 0\n", &initial),
            Err(ExchangeError::WrongPoses { .. })
        ));
    }
}
