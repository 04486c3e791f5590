//! The block pattern of L, for drawing: which blocks are nonzero and why.
//!
//! Column j of L (in elimination order) holds the diagonal block of the
//! j-th eliminated variable v and one block per member of v's clique — its
//! live neighbours at the moment it was eliminated. An off-diagonal block is
//! *original* when a factor joins the two variables (it is already a block of
//! Ω, permuted into the lower triangle), and *fill* when an earlier
//! elimination created the edge. So `{original blocks} = pattern of Ω` and
//! `{original} ∪ {fill} = pattern of L`.

/// Why a block of L is nonzero.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockOrigin {
    /// Present in Ω: a diagonal block, or two variables some factor joins.
    Original,
    /// Fill-in: created when `created_by` was eliminated and clique-connected
    /// its neighbours ("fill, from eliminating x7").
    Fill { created_by: usize },
}

impl BlockOrigin {
    pub fn is_fill(self) -> bool {
        matches!(self, BlockOrigin::Fill { .. })
    }
}

/// One nonzero block of L. `row` and `col` are variable ids; `col` is
/// eliminated no later than `row` (equal on the diagonal). Use
/// [`Elimination::position`](super::Elimination::position) to place it in
/// the permuted matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LBlock {
    pub row: usize,
    pub col: usize,
    pub origin: BlockOrigin,
}

impl LBlock {
    pub fn is_diagonal(&self) -> bool {
        self.row == self.col
    }
}
