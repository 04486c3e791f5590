//! Creation order: the order in which a robot would have met its variables.
//!
//! Poses in time (index) order; then landmarks in order of first sighting —
//! the first factor, in creation order, that touches them (ties, within one
//! factor, by landmark index); then scalars by index. Variables no factor
//! touches were never met, and go last in id order.

use crate::sort::sort_indices_by;
use crate::symbolic::GraphStructure;
use crate::variables::VarKind;

pub(crate) fn chronological(s: &GraphStructure) -> Vec<usize> {
    let n = s.num_variables();
    let mut first_factor = vec![usize::MAX; n];
    for (f, ids) in s.factors.iter().enumerate() {
        for &v in ids {
            if first_factor[v] == usize::MAX {
                first_factor[v] = f;
            }
        }
    }
    let touched = |v: usize| first_factor[v] != usize::MAX;
    let mut ids: Vec<usize> = (0..n).collect();
    // Key: (group, time, index, id); group 3 = never touched.
    let key = |v: usize| {
        let index = s.keys[v].index();
        match (touched(v), s.kind(v)) {
            (false, _) => (3, 0, 0, v),
            (true, VarKind::Pose) => (0, index, 0, v),
            (true, VarKind::Landmark) => (1, first_factor[v], index, v),
            (true, VarKind::Scalar) => (2, index, 0, v),
        }
    };
    sort_indices_by(&mut ids, &mut |a, b| key(a).cmp(&key(b)));
    ids
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Key;

    #[test]
    fn landmarks_by_first_sighting_untouched_last() {
        // ids: 0 m0, 1 x1, 2 m1, 3 x0, 4 m2 (never seen), 5 y0
        let s = GraphStructure {
            keys: vec![
                Key::Landmark(0),
                Key::Pose(1),
                Key::Landmark(1),
                Key::Pose(0),
                Key::Landmark(2),
                Key::Scalar(0),
            ],
            factors: vec![vec![3, 1], vec![3, 2], vec![1, 0], vec![5]],
        };
        assert_eq!(chronological(&s), vec![3, 1, 2, 0, 5, 4]);
    }
}
