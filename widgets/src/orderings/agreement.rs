//! "Nothing in this section changed the answer": solve the same problem
//! once per ordering and measure how far apart the solutions are.
//!
//! Each solve is Levenberg–Marquardt to a tight tolerance, then three
//! undamped Gauss–Newton steps in the same ordering: LM only accepts steps
//! that lower the cost, and near the minimum the cost stops resolving moves
//! below ~√ε along weak directions, so LM alone leaves solutions ~1e-8
//! apart; Gauss–Newton converges quadratically to ~κ(Ω)·ε, which is the
//! difference an ordering can honestly make.

use springs_scenes::scene::Scene;
use springs_solver::geometry::wrap_angle;
use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig};
use springs_solver::ordering::Ordering;
use springs_solver::{SolverError, Values};

/// The solutions' largest disagreement.
#[derive(Clone, Debug, PartialEq)]
pub struct Agreement {
    /// Largest coordinate difference (metres, or radians for headings)
    /// between any two of the solutions that were computed.
    pub max_diff: f64,
    /// Which orderings were solved (the others were over the budget).
    pub solved: Vec<bool>,
    /// LM and GN iterations per solved ordering (0 if not solved).
    pub iterations: Vec<usize>,
}

impl Agreement {
    /// How many orderings took part.
    pub fn num_solved(&self) -> usize {
        self.solved.iter().filter(|&&s| s).count()
    }
}

/// Solves `scene` from its initial values in `ordering`.
pub fn solve_in(scene: &Scene, ordering: &Ordering) -> Result<(Values, usize), SolverError> {
    let lm = LmConfig {
        relative_tolerance: 1e-12,
        ordering: ordering.clone(),
        ..LmConfig::default()
    };
    let s = levenberg_marquardt(scene.graph(), scene.initial.clone(), &lm)?;
    let gn = GnConfig {
        relative_tolerance: 0.0,
        max_iterations: 3,
        ordering: ordering.clone(),
        ..GnConfig::default()
    };
    let lm_iterations = s.report.iterations();
    let polished = gauss_newton(scene.graph(), s.values, &gn)?;
    Ok((
        polished.values,
        lm_iterations + polished.report.iterations(),
    ))
}

/// Solves `scene` in each ordering whose `include` flag is set and
/// compares the solutions pairwise.
pub fn agreement(
    scene: &Scene,
    orderings: &[Ordering],
    include: &[bool],
) -> Result<Agreement, SolverError> {
    let mut solutions = Vec::with_capacity(orderings.len());
    for (k, o) in orderings.iter().enumerate() {
        solutions.push(if include.get(k).copied().unwrap_or(false) {
            Some(solve_in(scene, o)?)
        } else {
            None
        });
    }
    Ok(compare(&solutions))
}

/// The agreement of solutions already computed (`None`: not solved), each
/// with its iteration count, compared pairwise.
pub fn compare(solutions: &[Option<(Values, usize)>]) -> Agreement {
    let mut max_diff = 0.0f64;
    for (i, a) in solutions.iter().enumerate() {
        for b in &solutions[i + 1..] {
            if let (Some((a, _)), Some((b, _))) = (a, b) {
                max_diff = max_diff.max(max_difference(a, b));
            }
        }
    }
    Agreement {
        max_diff,
        solved: solutions.iter().map(Option::is_some).collect(),
        iterations: solutions
            .iter()
            .map(|s| s.as_ref().map_or(0, |(_, it)| *it))
            .collect(),
    }
}

/// Largest coordinate difference between two estimates of the same
/// variables: x, y, θ of every pose (θ through its wrapped difference), x, y
/// of every landmark, every scalar. Mismatched sizes are infinitely apart.
pub fn max_difference(a: &Values, b: &Values) -> f64 {
    if a.poses.len() != b.poses.len()
        || a.landmarks.len() != b.landmarks.len()
        || a.scalars.len() != b.scalars.len()
    {
        return f64::INFINITY;
    }
    let poses = a.poses.iter().zip(&b.poses).flat_map(|(p, q)| {
        let dt = wrap_angle(p.theta() - q.theta());
        [(p.x() - q.x()).abs(), (p.y() - q.y()).abs(), dt.abs()]
    });
    let points = a
        .landmarks
        .iter()
        .zip(&b.landmarks)
        .flat_map(|(m, n)| [(m.x - n.x).abs(), (m.y - n.y).abs()]);
    let scalars = a.scalars.iter().zip(&b.scalars).map(|(x, y)| (x - y).abs());
    poses.chain(points).chain(scalars).fold(
        0.0,
        |m, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
    )
}
