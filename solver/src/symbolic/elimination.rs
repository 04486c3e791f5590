//! Symbolic elimination: play an ordering through the elimination game and
//! count what the Cholesky factor L will cost.
//!
//! Eliminating variable v is the Schur complement on its block (the
//! chapter's "Elimination is the Schur complement"): its live neighbours C(v)
//! become a clique, and its column of L holds exactly its diagonal block plus
//! one dense block per member of C(v). With d = dim v and w = Σ_{u∈C(v)} dim u,
//! v's d scalar columns hold d − t + w entries (t = 0..d), so
//!
//! ```text
//! nnz(L)  = Σ_v [ d(d+1)/2 + d·w ]
//! flops   = Σ_j c_j²  over scalar columns j   = Σ_v Σ_{t=1..d} (t + w)²
//! density = nnz(L) / (N(N+1)/2),  N = Σ_v dim v
//! ```
//!
//! The cliques come from the elimination tree
//! (`column_structure.rs`) and the creator of each
//! fill edge from a pass over them (`fill_origin.rs`),
//! so the cost follows nnz(L), not the Σ|clique|² of replaying the game edge
//! by edge; the tests replay the game and check that both agree step by step.
//!
//! Because blocks are dense, the scalar elimination under the expanded
//! permutation ([`scalar_permutation`](crate::ordering::scalar_permutation))
//! produces exactly the block pattern expanded — these are the counts a
//! simplicial sparse Cholesky (faer's `len_val`) reports, and the tests
//! check that.
//!
//! ```
//! use springs_solver::symbolic::{eliminate, GraphStructure};
//! use springs_solver::Key;
//!
//! // The 1-D worked example: prior on y0, odometry y0–y1, y1–y2, a
//! // measurement on y2. Ω is tridiagonal; eliminating in order fills nothing.
//! let s = GraphStructure {
//!     keys: (0..3).map(Key::Scalar).collect(),
//!     factors: vec![vec![0], vec![0, 1], vec![1, 2], vec![2]],
//! };
//! let e = eliminate(&s, &[0, 1, 2]);
//! assert_eq!((e.nnz_omega, e.nnz_l, e.fill_edges), (5, 5, 0));
//! ```

use super::column_structure::column_structure;
use super::fill_origin::{fill_origins, FillOrigins, Made};
use super::pattern::{BlockOrigin, LBlock};
use super::trace::{EliminationStep, FillEdge};
use super::variable_graph::{nnz_omega_of, variable_graph};
use super::GraphStructure;
use crate::ordering::{validate_permutation, OrderingError};

/// What an elimination order costs, and how the fill arose.
#[derive(Clone, Debug, PartialEq)]
pub struct Elimination {
    /// Nonzeros of Ω's lower triangle in scalar entries, diagonal included,
    /// blocks dense. Independent of the order.
    pub nnz_omega: usize,
    /// Nonzeros of L under this order, same convention.
    pub nnz_l: usize,
    /// Variable pairs joined by elimination that no factor joins.
    pub fill_edges: usize,
    /// Σ_j c_j² over the scalar columns of L (c_j counts the diagonal).
    pub flops: u64,
    /// N, the total scalar dimension.
    pub total_dim: usize,
    order: Vec<usize>,
    position: Vec<usize>,
    steps: Vec<EliminationStep>,
}

/// Plays `order` (variable ids, first eliminated first) on `s`.
///
/// # Panics
/// If `s` is malformed or `order` is not a permutation of `0..n` — both are
/// a caller's bug when the order comes from
/// [`Ordering::variable_order`](crate::ordering::Ordering::variable_order).
/// Use [`try_eliminate`] for orders that come from outside.
pub fn eliminate(s: &GraphStructure, order: &[usize]) -> Elimination {
    try_eliminate(s, order).unwrap_or_else(|e| panic!("eliminate: {e}"))
}

/// [`eliminate`], refusing a malformed structure or a non-permutation
/// instead of panicking.
pub fn try_eliminate(s: &GraphStructure, order: &[usize]) -> Result<Elimination, OrderingError> {
    s.validate()?;
    let n = s.num_variables();
    validate_permutation(order, n)?;

    let mut position = vec![0; n];
    for (k, &v) in order.iter().enumerate() {
        position[v] = k;
    }
    let graph = variable_graph(s);
    let nnz_omega = nnz_omega_of(s, &graph);
    // The variable graph relabelled by position, lists ascending.
    let adj: Vec<Vec<usize>> = order
        .iter()
        .map(|&v| {
            let mut list: Vec<usize> = graph[v].iter().map(|&u| position[u]).collect();
            list.sort_unstable();
            list
        })
        .collect();
    drop(graph);
    let cs = column_structure(&adj);
    let FillOrigins { made, created } = fill_origins(&cs, &adj);
    drop(adj);

    let (mut nnz_l, mut fill_edges, mut flops) = (0usize, 0usize, 0u64);
    let mut steps = Vec::with_capacity(n);
    for (k, ((rows, made), fill)) in cs.rows.into_iter().zip(made).zip(created).enumerate() {
        let v = order[k];
        let d = s.dim(v);
        let w: usize = rows.iter().map(|&p| s.dim(order[p])).sum();
        nnz_l += d * (d + 1) / 2 + d * w;
        flops += (1..=d).map(|t| ((t + w) as u64).pow(2)).sum::<u64>();
        fill_edges += fill.len();
        let mut fill: Vec<FillEdge> = fill
            .into_iter()
            .map(|(a, b)| {
                let (a, b) = (order[a], order[b]);
                FillEdge {
                    a: a.min(b),
                    b: a.max(b),
                    created_by: v,
                }
            })
            .collect();
        fill.sort_unstable_by_key(|f| (f.a, f.b));
        steps.push(EliminationStep {
            variable: v,
            clique: rows.iter().map(|&p| order[p]).collect(),
            origins: made
                .into_iter()
                .map(|m| match m {
                    Made::Original => BlockOrigin::Original,
                    Made::FillAt(step) => BlockOrigin::Fill {
                        created_by: order[step],
                    },
                })
                .collect(),
            fill,
        });
    }

    Ok(Elimination {
        nnz_omega,
        nnz_l,
        fill_edges,
        flops,
        total_dim: s.total_dim(),
        order: order.to_vec(),
        position,
        steps,
    })
}

impl Elimination {
    /// nnz(L) as a fraction of a dense lower triangle, N(N+1)/2 (0 when
    /// there are no scalars).
    pub fn density(&self) -> f64 {
        let n = self.total_dim as f64;
        if self.total_dim == 0 {
            0.0
        } else {
            self.nnz_l as f64 / (n * (n + 1.0) / 2.0)
        }
    }

    /// The order played, first eliminated first.
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// When variable `var` was eliminated (its block row/column in the
    /// permuted matrix).
    pub fn position(&self, var: usize) -> usize {
        self.position[var]
    }

    /// One step per variable, in elimination order.
    pub fn steps(&self) -> &[EliminationStep] {
        &self.steps
    }

    /// Every fill edge, grouped by the step that created it.
    pub fn fills(&self) -> impl Iterator<Item = &FillEdge> + '_ {
        self.steps.iter().flat_map(|s| s.fill.iter())
    }

    /// The nonzero blocks of L, column by column in elimination order, each
    /// column's diagonal block first, then its rows top to bottom.
    pub fn blocks(&self) -> impl Iterator<Item = LBlock> + '_ {
        self.steps.iter().flat_map(|step| {
            let col = step.variable;
            std::iter::once(LBlock {
                row: col,
                col,
                origin: BlockOrigin::Original,
            })
            .chain(
                step.clique
                    .iter()
                    .zip(&step.origins)
                    .map(move |(&row, &origin)| LBlock { row, col, origin }),
            )
        })
    }

    /// Why the block of L joining variables `a` and `b` is nonzero, or `None`
    /// when it is structurally zero. O(log deg).
    pub fn block_origin(&self, a: usize, b: usize) -> Option<BlockOrigin> {
        if a == b {
            return Some(BlockOrigin::Original);
        }
        let (early, late) = if self.position[a] < self.position[b] {
            (a, b)
        } else {
            (b, a)
        };
        let step = &self.steps[self.position[early]];
        let late_pos = self.position[late];
        step.clique
            .binary_search_by_key(&late_pos, |&u| self.position[u])
            .ok()
            .map(|i| step.origins[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::elimination_graph::EliminationGraph;
    use crate::variables::Key;

    /// SplitMix64, enough for a deterministic random graph.
    fn next(state: &mut u64) -> usize {
        *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as usize
    }

    fn random_structure(seed: u64, n: usize, factors: usize) -> GraphStructure {
        let mut state = seed;
        let keys = (0..n)
            .map(|i| match next(&mut state) % 3 {
                0 => Key::Pose(i),
                1 => Key::Landmark(i),
                _ => Key::Scalar(i),
            })
            .collect();
        let factors = (0..factors)
            .map(|_| {
                let arity = 1 + next(&mut state) % 3;
                (0..arity).map(|_| next(&mut state) % n).collect()
            })
            .collect();
        GraphStructure { keys, factors }
    }

    /// `count_elimination` walks the elimination tree without storing L;
    /// it must count exactly what the game plays.
    #[test]
    fn counts_agree_with_the_game() {
        for seed in 0..40 {
            let n = 5 + (seed as usize % 30);
            let s = random_structure(seed, n, 2 * n);
            let mut state = seed ^ 0x5EED;
            let mut order: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                order.swap(i, next(&mut state) % (i + 1));
            }
            let e = eliminate(&s, &order);
            let c = crate::symbolic::count_elimination(&s, &order).unwrap();
            assert_eq!(
                (c.nnz_omega, c.nnz_l, c.fill_edges, c.flops, c.total_dim),
                (e.nnz_omega, e.nnz_l, e.fill_edges, e.flops, s.total_dim()),
                "seed {seed}"
            );
        }
    }

    /// The fast path and the literal elimination game agree on every step:
    /// the clique, how each clique edge arose, and the fill created.
    #[test]
    fn agrees_with_the_game_step_by_step() {
        for seed in 0..40 {
            let n = 5 + (seed as usize % 30);
            let s = random_structure(seed, n, 2 * n);
            let mut state = seed ^ 0xABCD;
            let mut order: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                order.swap(i, next(&mut state) % (i + 1));
            }
            let e = eliminate(&s, &order);
            let mut game = EliminationGraph::new(&s);
            for (k, &v) in order.iter().enumerate() {
                let mut out = game.eliminate(v);
                out.column.sort_unstable_by_key(|edge| e.position(edge.to));
                let step = &e.steps()[k];
                assert_eq!(step.variable, v);
                let clique: Vec<usize> = out.column.iter().map(|edge| edge.to).collect();
                let origins: Vec<BlockOrigin> = out.column.iter().map(|edge| edge.origin).collect();
                assert_eq!(step.clique, clique, "seed {seed} step {k}");
                assert_eq!(step.origins, origins, "seed {seed} step {k}");
                assert_eq!(step.fill, out.fill, "seed {seed} step {k}");
            }
        }
    }
}
