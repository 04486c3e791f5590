//! The block index: where each variable's tangent block sits in the stacked
//! vector `Δ`, for any variable order.

use super::Key;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockIndex {
    offsets: Vec<usize>,
    dims: Vec<usize>,
    total: usize,
}

impl BlockIndex {
    /// Variables laid out in id order.
    pub fn natural(keys: &[Key]) -> Self {
        let order: Vec<usize> = (0..keys.len()).collect();
        Self::with_order(keys, &order)
    }

    /// Variables laid out in `order` (a permutation of ids: `order[k]` is the
    /// k-th block). Panics if `order` is not a permutation — orderings are
    /// validated before they get here.
    pub fn with_order(keys: &[Key], order: &[usize]) -> Self {
        assert_eq!(order.len(), keys.len(), "order must list every variable");
        let mut offsets = vec![usize::MAX; keys.len()];
        let mut next = 0;
        for &id in order {
            assert!(
                offsets[id] == usize::MAX,
                "variable {id} appears twice in the order"
            );
            offsets[id] = next;
            next += keys[id].dim();
        }
        BlockIndex {
            offsets,
            dims: keys.iter().map(|k| k.dim()).collect(),
            total: next,
        }
    }

    /// Offset of variable `id` in `Δ`.
    pub fn offset(&self, id: usize) -> usize {
        self.offsets[id]
    }

    pub fn dim(&self, id: usize) -> usize {
        self.dims[id]
    }

    /// Total dimension: 189 for the Apartment loop.
    pub fn total(&self) -> usize {
        self.total
    }

    pub fn num_variables(&self) -> usize {
        self.offsets.len()
    }

    /// The variable each scalar belongs to, for every scalar at once
    /// (`variable_of_scalar` searches per call).
    pub fn owners(&self) -> Vec<usize> {
        (0..self.num_variables())
            .flat_map(|v| std::iter::repeat_n(v, self.dim(v)))
            .collect()
    }

    /// The variable owning scalar `s`, and the component within it.
    pub fn variable_of_scalar(&self, s: usize) -> Option<(usize, usize)> {
        self.offsets
            .iter()
            .zip(&self.dims)
            .position(|(&o, &d)| s >= o && s < o + d)
            .map(|id| (id, s - self.offsets[id]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_follow_the_order() {
        let keys = [Key::Pose(0), Key::Pose(1), Key::Landmark(0)];
        let natural = BlockIndex::natural(&keys);
        assert_eq!(
            (natural.offset(0), natural.offset(1), natural.offset(2)),
            (0, 3, 6)
        );
        assert_eq!(natural.total(), 8);
        let landmark_first = BlockIndex::with_order(&keys, &[2, 0, 1]);
        assert_eq!(
            (
                landmark_first.offset(2),
                landmark_first.offset(0),
                landmark_first.offset(1)
            ),
            (0, 2, 5)
        );
        assert_eq!(landmark_first.variable_of_scalar(1), Some((2, 1)));
        assert_eq!(landmark_first.variable_of_scalar(7), Some((1, 2)));
        assert_eq!(landmark_first.variable_of_scalar(8), None);
    }
}
