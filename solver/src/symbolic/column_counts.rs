//! What an order costs, before anything of L is built: the same counts as
//! [`count_elimination`](super::count_elimination) in O(nnz(Ω)·α(n)) time
//! and O(n + nnz(Ω)) memory, however dense L turns out.
//!
//! `count_elimination` visits every block of L once, which is what a solve
//! costs anyway — but not what a *refusal* may cost: a hub seen by 20,000
//! poses and eliminated first makes L dense (2·10⁸ blocks), and a memory
//! budget must say so at once. This is the column-count algorithm of
//! Gilbert, Ng and Peyton (1994), on the variables' blocks, with every row
//! weighted by its variable's dimension:
//!
//! ```text
//! T_r(i)   = { j ≤ i : L_ij ≠ 0 }, the row subtree of i in the elimination tree
//! W_j      = Σ dim(i) over the rows i whose row subtree holds j (i = j included)
//!          = Σ over j's etree subtree of δ, where row i puts
//!            +dim(i) on each leaf of T_r(i), −dim(i) on the least common
//!            ancestor of consecutive leaves (postorder), −dim(i) on parent(i)
//! nnz(L)   = Σ_j d_j(d_j+1)/2 + d_j·(W_j − d_j)
//! ```
//!
//! The leaves of `T_r(i)` are found among Ω's entries `(i, j)`, `j < i`,
//! visited in postorder: `j` is a leaf exactly when no earlier-visited
//! neighbour of `i` lies in `j`'s subtree (`first[j] > maxfirst[i]`); the
//! least common ancestors come from a disjoint-set forest with path
//! compression. The block count (for the block factorization's storage) is
//! the same sum with unit weights.
//!
//! ```
//! use springs_solver::symbolic::{column_counts, count_elimination, GraphStructure};
//! use springs_solver::Key;
//!
//! // Three poses in a chain and a landmark seen by all three.
//! let s = GraphStructure {
//!     keys: vec![Key::Pose(0), Key::Pose(1), Key::Pose(2), Key::Landmark(0)],
//!     factors: vec![vec![0], vec![0, 1], vec![1, 2], vec![0, 3], vec![1, 3], vec![2, 3]],
//! };
//! let landmark_first = [3, 0, 1, 2];
//! let fast = column_counts(&s, &landmark_first)?;
//! assert_eq!(fast.counts, count_elimination(&s, &landmark_first)?);
//! assert_eq!(fast.counts.nnz_l, 11 * 12 / 2); // dense
//! assert_eq!(fast.l_blocks, 6); // every pair of the four variables
//! # Ok::<(), springs_solver::ordering::OrderingError>(())
//! ```

use super::{EliminationCounts, GraphStructure};
use crate::ordering::{validate_permutation, OrderingError};

const NONE: usize = usize::MAX;

/// The counts of one order, and how many blocks L stores.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ColumnCounts {
    /// The same as [`count_elimination`](super::count_elimination) gives.
    pub counts: EliminationCounts,
    /// Off-diagonal blocks of L (Ω's edges plus fill edges).
    pub l_blocks: usize,
}

/// [`ColumnCounts`] of eliminating `s` in `order` (variable ids, first
/// first), in time and memory proportional to Ω rather than L.
pub fn column_counts(s: &GraphStructure, order: &[usize]) -> Result<ColumnCounts, OrderingError> {
    s.validate()?;
    let n = s.num_variables();
    validate_permutation(order, n)?;
    let mut position = vec![0usize; n];
    for (k, &v) in order.iter().enumerate() {
        position[v] = k;
    }
    let dim: Vec<usize> = order.iter().map(|&v| s.dim(v)).collect();
    let (lower, upper) = adjacency(s, &position);

    let mut edges = 0usize;
    let mut nnz_omega: usize = dim.iter().map(|d| d * (d + 1) / 2).sum();
    for i in 0..n {
        let row = lower.row(i);
        edges += row.len();
        nnz_omega += row.iter().map(|&j| dim[i] * dim[j]).sum::<usize>();
    }

    let parent = elimination_tree(&lower);
    let post = postorder(&parent);

    // first[j]: postorder index of j's first descendant; etree leaves
    // carry their own row.
    let mut first = vec![NONE; n];
    let mut weighted = vec![0i64; n];
    let mut unit = vec![0i64; n];
    for (k, &j) in post.iter().enumerate() {
        if first[j] == NONE {
            weighted[j] = dim[j] as i64;
            unit[j] = 1;
        }
        let mut v = j;
        while v != NONE && first[v] == NONE {
            first[v] = k;
            v = parent[v];
        }
    }

    let mut leaves = RowLeaves::new(n);
    for &j in &post {
        if parent[j] != NONE {
            weighted[parent[j]] -= dim[j] as i64;
            unit[parent[j]] -= 1;
        }
        for &i in upper.row(j) {
            match leaves.leaf(i, j, &first) {
                Leaf::No => {}
                Leaf::First => {
                    weighted[j] += dim[i] as i64;
                    unit[j] += 1;
                }
                Leaf::Later { lca } => {
                    weighted[j] += dim[i] as i64;
                    unit[j] += 1;
                    weighted[lca] -= dim[i] as i64;
                    unit[lca] -= 1;
                }
            }
        }
        if parent[j] != NONE {
            leaves.ancestor[j] = parent[j];
        }
    }
    // Subtree sums, children (earlier in postorder) into parents.
    for &j in &post {
        if parent[j] != NONE {
            weighted[parent[j]] += weighted[j];
            unit[parent[j]] += unit[j];
        }
    }

    let mut nnz_l = 0usize;
    let mut flops = 0u64;
    let mut blocks = 0usize;
    for j in 0..n {
        let d = dim[j];
        // Below the diagonal block: the rows other than j itself.
        let w = usize::try_from(weighted[j]).unwrap_or(0).saturating_sub(d);
        blocks += usize::try_from(unit[j]).unwrap_or(0).saturating_sub(1);
        nnz_l += d * (d + 1) / 2 + d * w;
        flops += (1..=d).map(|t| ((t + w) as u64).pow(2)).sum::<u64>();
    }
    Ok(ColumnCounts {
        counts: EliminationCounts {
            nnz_omega,
            nnz_l,
            fill_edges: blocks.saturating_sub(edges),
            flops,
            total_dim: s.total_dim(),
        },
        l_blocks: blocks,
    })
}

/// A compressed list of neighbours per position.
struct Rows {
    start: Vec<usize>,
    items: Vec<usize>,
}

impl Rows {
    fn row(&self, i: usize) -> &[usize] {
        &self.items[self.start[i]..self.start[i + 1]]
    }

    /// Rows from `(row, item)` pairs, each row sorted and without repeats.
    fn from_pairs(n: usize, pairs: &[(usize, usize)]) -> Self {
        let mut count = vec![0usize; n + 1];
        for &(r, _) in pairs {
            count[r + 1] += 1;
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut items = vec![0usize; pairs.len()];
        for &(r, c) in pairs {
            items[fill[r]] = c;
            fill[r] += 1;
        }
        // Sort and dedup each row in place, compacting as we go.
        let mut start = Vec::with_capacity(n + 1);
        start.push(0);
        let mut write = 0;
        for i in 0..n {
            let (a, b) = (count[i], count[i + 1]);
            items[a..b].sort_unstable();
            let mut last = NONE;
            for k in a..b {
                let c = items[k];
                if c != last {
                    items[write] = c;
                    write += 1;
                    last = c;
                }
            }
            start.push(write);
        }
        items.truncate(write);
        Rows { start, items }
    }
}

/// Ω's off-diagonal blocks by position: `lower[i]` holds the `j < i`
/// joined to `i`, `upper[j]` the `i > j` joined to `j`.
fn adjacency(s: &GraphStructure, position: &[usize]) -> (Rows, Rows) {
    let n = position.len();
    let mut pairs = Vec::new();
    for ids in &s.factors {
        for (a, &u) in ids.iter().enumerate() {
            for &v in &ids[a + 1..] {
                let (pu, pv) = (position[u], position[v]);
                if pu != pv {
                    pairs.push((pu.max(pv), pu.min(pv)));
                }
            }
        }
    }
    let lower = Rows::from_pairs(n, &pairs);
    for p in &mut pairs {
        *p = (p.1, p.0);
    }
    let upper = Rows::from_pairs(n, &pairs);
    (lower, upper)
}

/// The elimination tree (`parent[j]`, `NONE` for a root), with path
/// compression through `ancestor` (Liu).
fn elimination_tree(lower: &Rows) -> Vec<usize> {
    let n = lower.start.len() - 1;
    let mut parent = vec![NONE; n];
    let mut ancestor = vec![NONE; n];
    for i in 0..n {
        for &j in lower.row(i) {
            let mut k = j;
            while ancestor[k] != NONE && ancestor[k] != i {
                let next = ancestor[k];
                ancestor[k] = i;
                k = next;
            }
            if ancestor[k] == NONE {
                ancestor[k] = i;
                parent[k] = i;
            }
        }
    }
    parent
}

/// The etree's nodes in postorder (children before parents), without
/// recursion: deep trees (a 2-million-pose chain) must not overflow.
fn postorder(parent: &[usize]) -> Vec<usize> {
    let n = parent.len();
    let mut head = vec![NONE; n];
    let mut next = vec![NONE; n];
    // Children pushed in decreasing order so they pop increasing.
    for j in (0..n).rev() {
        if parent[j] != NONE {
            next[j] = head[parent[j]];
            head[parent[j]] = j;
        }
    }
    let mut post = Vec::with_capacity(n);
    let mut stack = Vec::new();
    for root in (0..n).filter(|&j| parent[j] == NONE) {
        stack.push(root);
        while let Some(&top) = stack.last() {
            let child = head[top];
            if child == NONE {
                stack.pop();
                post.push(top);
            } else {
                head[top] = next[child];
                stack.push(child);
            }
        }
    }
    post
}

enum Leaf {
    /// `j` is not a leaf of row `i`'s subtree.
    No,
    /// The first leaf of row `i`'s subtree.
    First,
    /// A later leaf; the previous one meets it at `lca`.
    Later { lca: usize },
}

/// The per-row state of the leaf test, and the disjoint-set forest of
/// finished subtrees that gives least common ancestors.
struct RowLeaves {
    maxfirst: Vec<usize>,
    prevleaf: Vec<usize>,
    ancestor: Vec<usize>,
}

impl RowLeaves {
    fn new(n: usize) -> Self {
        RowLeaves {
            maxfirst: vec![NONE; n],
            prevleaf: vec![NONE; n],
            ancestor: (0..n).collect(),
        }
    }

    /// Whether `j` (visited in postorder) is a leaf of row `i`'s subtree.
    fn leaf(&mut self, i: usize, j: usize, first: &[usize]) -> Leaf {
        if i <= j || (self.maxfirst[i] != NONE && first[j] <= self.maxfirst[i]) {
            return Leaf::No;
        }
        self.maxfirst[i] = first[j];
        let previous = std::mem::replace(&mut self.prevleaf[i], j);
        if previous == NONE {
            return Leaf::First;
        }
        let mut q = previous;
        while q != self.ancestor[q] {
            q = self.ancestor[q];
        }
        let mut s = previous;
        while s != q {
            let up = self.ancestor[s];
            self.ancestor[s] = q;
            s = up;
        }
        Leaf::Later { lca: q }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::count_elimination;
    use crate::variables::Key;

    /// A deterministic generator (no dependency): splitmix64.
    fn next(state: &mut u64) -> u64 {
        *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    #[test]
    fn agrees_with_the_elimination_game_on_random_graphs() {
        let mut state = 17u64;
        for trial in 0..300 {
            let poses = 1 + (next(&mut state) % 25) as usize;
            let landmarks = (next(&mut state) % 6) as usize;
            let mut keys: Vec<Key> = (0..poses).map(Key::Pose).collect();
            keys.extend((0..landmarks).map(Key::Landmark));
            let n = keys.len();
            let mut factors = vec![vec![0]];
            let m = (next(&mut state) % (3 * n as u64 + 1)) as usize;
            for _ in 0..m {
                let a = (next(&mut state) % n as u64) as usize;
                let b = (next(&mut state) % n as u64) as usize;
                factors.push(if a == b { vec![a] } else { vec![a, b] });
            }
            let s = GraphStructure { keys, factors };
            // A random permutation (Fisher–Yates).
            let mut order: Vec<usize> = (0..n).collect();
            for k in (1..n).rev() {
                order.swap(k, (next(&mut state) % (k as u64 + 1)) as usize);
            }
            let want = count_elimination(&s, &order).unwrap();
            let got = column_counts(&s, &order).unwrap();
            assert_eq!(got.counts, want, "trial {trial}");
            let e = crate::symbolic::eliminate(&s, &order);
            let off_diagonal = e.blocks().filter(|b| !b.is_diagonal()).count();
            assert_eq!(got.l_blocks, off_diagonal, "trial {trial}");
        }
    }

    #[test]
    fn a_dense_hub_is_counted_without_building_l() {
        // 20,000 poses in a chain, one landmark seen by all, landmark first:
        // L is dense, N(N+1)/2 with N = 60,002.
        let poses = 20_000usize;
        let mut keys: Vec<Key> = (0..poses).map(Key::Pose).collect();
        keys.push(Key::Landmark(0));
        let mut factors = vec![vec![0]];
        factors.extend((1..poses).map(|i| vec![i - 1, i]));
        factors.extend((0..poses).map(|i| vec![i, poses]));
        let s = GraphStructure { keys, factors };
        let mut order = vec![poses];
        order.extend(0..poses);
        let c = column_counts(&s, &order).unwrap();
        let n = 3 * poses + 2;
        assert_eq!(c.counts.nnz_l, n * (n + 1) / 2);
        assert_eq!(c.counts.density(), 1.0);
        assert_eq!(c.l_blocks, poses * (poses + 1) / 2);
        // Landmark last: the chain's band and one full block row.
        let c = column_counts(&s, &(0..=poses).collect::<Vec<_>>()).unwrap();
        assert_eq!(c.counts.nnz_l, poses * 6 + (poses - 1) * 9 + poses * 6 + 3);
        assert_eq!(c.l_blocks, (poses - 1) + poses);
    }

    #[test]
    fn refuses_what_is_not_a_permutation() {
        let s = GraphStructure {
            keys: vec![Key::Pose(0), Key::Pose(1)],
            factors: vec![vec![0, 1]],
        };
        assert!(column_counts(&s, &[0]).is_err());
        assert!(column_counts(&s, &[1, 1]).is_err());
    }
}
