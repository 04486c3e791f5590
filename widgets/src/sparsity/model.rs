//! A preset's graph as the Sparsity Scope draws it: each variable with its
//! name and place, each factor with its kind and label, and each nonzero
//! block of Ω with the factors that made it.
//!
//! Ω's block `(a, b)` is nonzero exactly when some factor touches both `a`
//! and `b` (the chapter's pattern claim, exercise 2), so the model keeps,
//! per variable pair, the list of such factors: that is what a hover names,
//! and what decides a block's colour ([`BlockKind`]).

use std::collections::BTreeMap;

use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::symbolic::GraphStructure;
use springs_solver::{Key, SolverError, VarKind};

use crate::format::key_name;

/// One variable: its key, the chapter's name for it and where to draw it.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub key: Key,
    /// `x₇`, `m₃`.
    pub name: String,
    /// World position in metres (ground truth when the scene has it).
    pub position: [f64; 2],
    /// A pose's heading in radians; `None` for landmarks and scalars.
    pub heading: Option<f64>,
}

impl Variable {
    pub fn kind(&self) -> VarKind {
        self.key.kind()
    }

    /// Tangent dimension: the side of its block in Ω and L.
    pub fn dim(&self) -> usize {
        self.key.dim()
    }
}

/// One factor: what it is, the variable ids it touches, and a label such as
/// `odometry x₃–x₄`.
#[derive(Clone, Debug, PartialEq)]
pub struct FactorView {
    pub kind: FactorKind,
    pub variables: Vec<usize>,
    pub label: String,
}

/// What a nonzero block stands for; decides its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockKind {
    /// A pose's own block (its priors and every factor touching it).
    PoseDiagonal,
    /// A landmark's own block.
    LandmarkDiagonal,
    /// Any other variable's own block.
    ScalarDiagonal,
    /// Consecutive poses joined by odometry: the tridiagonal band.
    Band,
    /// Poses joined by a loop closure: the off-band blocks.
    LoopClosure,
    /// A pose and a landmark it sighted: the border.
    Border,
    /// Any other pair some factor joins.
    Other,
    /// A block of L that no factor made: fill-in.
    Fill,
}

/// The drawable graph of a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct GraphModel {
    pub title: String,
    pub structure: GraphStructure,
    pub variables: Vec<Variable>,
    pub factors: Vec<FactorView>,
    /// Ω's off-diagonal nonzero blocks `(a, b)`, `a < b`, each with the
    /// factors (ascending) that touch both.
    edges: BTreeMap<(usize, usize), Vec<usize>>,
    /// Per variable, the factors touching it (ascending).
    touching: Vec<Vec<usize>>,
}

impl GraphModel {
    /// The model of `scene`, titled `title`. Fails only if the scene's graph
    /// names a variable its initial values lack.
    pub fn from_scene(scene: &Scene, title: &str) -> Result<Self, SolverError> {
        let structure = scene.graph().structure(&scene.initial)?;
        let place = match &scene.truth {
            Some(t) if t.num_variables() == scene.initial.num_variables() => t,
            _ => &scene.initial,
        };
        let variables = structure
            .keys
            .iter()
            .map(|&key| {
                let (position, heading) = match key {
                    Key::Pose(i) => {
                        let x = place.poses[i];
                        ([x.x(), x.y()], Some(x.theta()))
                    }
                    Key::Landmark(i) => {
                        let m = place.landmarks[i];
                        ([m.x, m.y], None)
                    }
                    // Scalars have no place: lay them out on a line.
                    Key::Scalar(i) => ([i as f64, 0.0], None),
                };
                Variable {
                    key,
                    name: key_name(key),
                    position,
                    heading,
                }
            })
            .collect::<Vec<_>>();
        let factors: Vec<FactorView> = structure
            .factors
            .iter()
            .enumerate()
            .map(|(k, ids)| {
                let kind = scene.info(k).map_or(FactorKind::Other, |info| info.kind);
                let mut ids = ids.clone();
                ids.sort_unstable();
                ids.dedup();
                let names: Vec<&str> = ids.iter().map(|&v| variables[v].name.as_str()).collect();
                FactorView {
                    kind,
                    label: format!("{} {}", kind.name(), names.join("–")),
                    variables: ids,
                }
            })
            .collect();
        let mut edges: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
        let mut touching = vec![Vec::new(); variables.len()];
        for (k, f) in factors.iter().enumerate() {
            for (i, &a) in f.variables.iter().enumerate() {
                touching[a].push(k);
                for &b in &f.variables[i + 1..] {
                    edges.entry((a.min(b), a.max(b))).or_default().push(k);
                }
            }
        }
        Ok(GraphModel {
            title: title.to_string(),
            structure,
            variables,
            factors,
            edges,
            touching,
        })
    }

    pub fn num_variables(&self) -> usize {
        self.variables.len()
    }

    /// Σ dim: the side of Ω in scalars.
    pub fn total_dim(&self) -> usize {
        self.structure.total_dim()
    }

    /// The variable `v`, if it exists.
    pub fn variable(&self, v: usize) -> Option<&Variable> {
        self.variables.get(v)
    }

    /// The factors that make Ω's block `(a, b)` nonzero: every factor touching
    /// `a` on the diagonal, else every factor touching both. Empty for a zero
    /// block or an id out of range.
    pub fn factors_of_block(&self, a: usize, b: usize) -> &[usize] {
        if a == b {
            return self.touching.get(a).map_or(&[], Vec::as_slice);
        }
        self.edges
            .get(&(a.min(b), a.max(b)))
            .map_or(&[], Vec::as_slice)
    }

    /// Ω's off-diagonal nonzero blocks `(a, b)` with `a < b`, ascending.
    pub fn edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.edges.keys().copied()
    }

    /// The kind of Ω's block `(a, b)`, or `None` when it is zero.
    pub fn block_kind(&self, a: usize, b: usize) -> Option<BlockKind> {
        let (ka, kb) = (self.variables.get(a)?.kind(), self.variables.get(b)?.kind());
        if a == b {
            return Some(match ka {
                VarKind::Pose => BlockKind::PoseDiagonal,
                VarKind::Landmark => BlockKind::LandmarkDiagonal,
                VarKind::Scalar => BlockKind::ScalarDiagonal,
            });
        }
        let factors = self.factors_of_block(a, b);
        if factors.is_empty() {
            return None;
        }
        Some(match (ka, kb) {
            (VarKind::Pose, VarKind::Landmark) | (VarKind::Landmark, VarKind::Pose) => {
                BlockKind::Border
            }
            (VarKind::Pose, VarKind::Pose) => {
                let has = |kind: FactorKind| factors.iter().any(|&k| self.factors[k].kind == kind);
                if has(FactorKind::Odometry) {
                    BlockKind::Band
                } else if has(FactorKind::LoopClosure) || has(FactorKind::FalseLoopClosure) {
                    BlockKind::LoopClosure
                } else {
                    BlockKind::Other
                }
            }
            _ => BlockKind::Other,
        })
    }

    /// Where each variable's block starts in Ω's natural (id) order, in
    /// scalars, and where the last ends.
    pub fn natural_offsets(&self) -> Vec<usize> {
        let mut offsets = self.structure.offsets();
        offsets.push(self.total_dim());
        offsets
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use springs_scenes::presets;

    #[test]
    fn the_hub_has_its_border_band_and_closure() {
        let m = GraphModel::from_scene(&presets::hub(), "hub").unwrap();
        assert_eq!(m.num_variables(), 9);
        assert_eq!(m.variables[8].name, "m₀");
        assert_eq!(m.block_kind(0, 1), Some(BlockKind::Band));
        assert_eq!(m.block_kind(0, 7), Some(BlockKind::LoopClosure));
        assert_eq!(m.block_kind(3, 8), Some(BlockKind::Border));
        assert_eq!(m.block_kind(8, 8), Some(BlockKind::LandmarkDiagonal));
        assert_eq!(m.block_kind(0, 2), None);
        assert_eq!(m.block_kind(0, 99), None);
        // x₀: prior, odometry x₀–x₁, sighting, loop closure.
        assert_eq!(m.factors_of_block(0, 0).len(), 4);
        let closure = m.factors_of_block(7, 0);
        assert_eq!(closure.len(), 1);
        assert_eq!(m.factors[closure[0]].label, "loop closure x₀–x₇");
        assert_eq!(m.natural_offsets().last(), Some(&26));
    }
}
