//! Orders that read only the keys: all variables of one kind, then the next.

use crate::sort::sort_indices_by;
use crate::symbolic::GraphStructure;
use crate::variables::VarKind;

/// Sorts every id by (rank of its kind, key index, id). `ranks` lists the
/// kinds first to last.
pub(crate) fn kinds_in_turn(s: &GraphStructure, ranks: [VarKind; 3]) -> Vec<usize> {
    let rank = |kind: VarKind| ranks.iter().position(|&k| k == kind).unwrap_or(ranks.len());
    let mut ids: Vec<usize> = (0..s.num_variables()).collect();
    let key = |v: usize| (rank(s.kind(v)), s.keys[v].index(), v);
    sort_indices_by(&mut ids, &mut |a, b| key(a).cmp(&key(b)));
    ids
}

/// Poses by index, then landmarks by index, then scalars.
pub(crate) fn poses_first(s: &GraphStructure) -> Vec<usize> {
    kinds_in_turn(s, [VarKind::Pose, VarKind::Landmark, VarKind::Scalar])
}

/// Landmarks by index, then poses, then scalars — the Schur trick.
pub(crate) fn landmarks_first(s: &GraphStructure) -> Vec<usize> {
    kinds_in_turn(s, [VarKind::Landmark, VarKind::Pose, VarKind::Scalar])
}
