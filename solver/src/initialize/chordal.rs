//! The chordal start: headings from a convex relaxation, then positions by
//! linear least squares.
//!
//! **Rotations.** Write pose i's heading as `rᵢ = (cos θᵢ, sin θᵢ)`. A
//! between factor says `R(θⱼ) = R(θᵢ) R(δθ)`, which is linear in r:
//! `rⱼ − R(δθ) rᵢ = 0`, and `‖R(θⱼ) − R(θᵢ)R(δθ)‖²_F = 2‖rⱼ − R(δθ)rᵢ‖²`
//! is the chordal distance the SE-Sync family relaxes. Dropping `‖rᵢ‖ = 1`
//! leaves a linear least-squares problem weighted by each factor's heading
//! information `κ = Ω_θθ` (a pose prior adds `rᵢ = (cos θ̄, sin θ̄)`); its
//! solution, each `rᵢ` projected back onto the circle (`θᵢ = atan2`), is
//! the start. No heading is ever composed along a chain, so the start does
//! not drift and does not depend on the initial values at all.
//!
//! **Positions.** With the headings fixed, a between factor's translation
//! residual `R(δθ)ᵀ(R(θᵢ)ᵀ(tⱼ − tᵢ) − δt)` is linear in t; weighted by the
//! factor's translation information `Ω_tt`, it is a second linear
//! least-squares problem. Both are solved by the solver's own sparse
//! Cholesky (`linear_2d.rs` beside this file).
//!
//! Only the poses of a part of the between-factor graph that holds a pose
//! prior are moved; any other pose keeps its value.

use nalgebra::{Matrix2, Vector2};

use super::linear_2d::{self, Term};
use crate::error::SolverError;
use crate::factors::FactorModel;
use crate::geometry::{atan2, Se2, So2};
use crate::graph::FactorGraph;
use crate::variables::Values;

/// Moves the poses of every prior-anchored part of the pose graph to the
/// chordal estimate (in place).
pub(crate) fn chordal_poses(graph: &FactorGraph, values: &mut Values) -> Result<(), SolverError> {
    let n = values.poses.len();
    let anchored = anchored_poses(graph, n);
    // Dense numbering of the moved poses.
    let mut slot = vec![usize::MAX; n];
    let mut moved = Vec::new();
    for (p, &a) in anchored.iter().enumerate() {
        if a {
            slot[p] = moved.len();
            moved.push(p);
        }
    }
    if moved.is_empty() {
        return Ok(());
    }
    let identity = Matrix2::identity();
    // The anchored between factors and pose priors, in factor order (the
    // order both solves assemble in).
    let factors: Vec<&FactorModel> = graph
        .factors()
        .iter()
        .map(|f| &f.model)
        .filter(|m| match m {
            FactorModel::Between(b) => anchored[b.poses().0],
            FactorModel::PosePrior(p) => anchored[p.pose()],
            _ => false,
        })
        .collect();

    let mut terms = Vec::new();
    for model in &factors {
        match model {
            FactorModel::Between(b) => {
                let (i, j) = b.poses();
                let kappa = b.noise.information()[(2, 2)];
                let turn = b.delta.rotation().matrix();
                terms.push(Term::binary(
                    (slot[i], -turn),
                    (slot[j], identity),
                    Vector2::zeros(),
                    identity * kappa,
                ));
            }
            FactorModel::PosePrior(p) => {
                let kappa = p.noise.information()[(2, 2)];
                let r = p.mean.rotation();
                terms.push(Term::unary(
                    slot[p.pose()],
                    identity,
                    Vector2::new(r.cos(), r.sin()),
                    identity * kappa,
                ));
            }
            _ => {}
        }
    }
    let relaxed = linear_2d::solve(moved.len(), &terms).map_err(|e| rename(e, &moved))?;
    let headings: Vec<So2> = relaxed
        .iter()
        .map(|r| So2::from_angle(atan2(r.y, r.x)))
        .collect();

    terms.clear();
    for model in &factors {
        match model {
            FactorModel::Between(b) => {
                let (i, j) = b.poses();
                let info = b.noise.information();
                let w = info.fixed_view::<2, 2>(0, 0).into_owned();
                let turn = b.delta.rotation().matrix();
                // Q (tⱼ − tᵢ) = R(δθ)ᵀ δt, with Q = (R(θᵢ) R(δθ))ᵀ.
                let q = (headings[slot[i]].matrix() * turn).transpose();
                terms.push(Term::binary(
                    (slot[i], -q),
                    (slot[j], q),
                    turn.transpose() * b.delta.translation(),
                    w,
                ));
            }
            FactorModel::PosePrior(p) => {
                let info = p.noise.information();
                let w = info.fixed_view::<2, 2>(0, 0).into_owned();
                let rt = p.mean.rotation().matrix().transpose();
                terms.push(Term::unary(
                    slot[p.pose()],
                    rt,
                    rt * p.mean.translation(),
                    w,
                ));
            }
            _ => {}
        }
    }
    let positions = linear_2d::solve(moved.len(), &terms).map_err(|e| rename(e, &moved))?;
    for (k, &p) in moved.iter().enumerate() {
        values.poses[p] = Se2::from_parts(positions[k], headings[k]);
    }
    Ok(())
}

/// Poses joined by between factors to a pose that has a prior.
fn anchored_poses(graph: &FactorGraph, n: usize) -> Vec<bool> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut v: usize) -> usize {
        while parent[v] != v {
            parent[v] = parent[parent[v]];
            v = parent[v];
        }
        v
    }
    for f in graph.factors() {
        if let FactorModel::Between(b) = &f.model {
            let (i, j) = b.poses();
            let (a, c) = (root(&mut parent, i), root(&mut parent, j));
            parent[a] = c;
        }
    }
    let mut has_prior = vec![false; n];
    for f in graph.factors() {
        if let FactorModel::PosePrior(p) = &f.model {
            let r = root(&mut parent, p.pose());
            has_prior[r] = true;
        }
    }
    (0..n).map(|p| has_prior[root(&mut parent, p)]).collect()
}

/// The linear solve names its unknowns by slot; name the pose instead.
fn rename(e: SolverError, moved: &[usize]) -> SolverError {
    match e {
        SolverError::Singular { key, component } => SolverError::Singular {
            key: crate::variables::Key::Pose(moved.get(key.index()).copied().unwrap_or(0)),
            component,
        },
        other => other,
    }
}
