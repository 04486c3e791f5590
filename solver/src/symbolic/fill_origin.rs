//! Who created each fill block — the game's trace, recovered from the column
//! structures in time proportional to (roughly) the fill itself.
//!
//! Step k's clique `rows(k)` becomes complete. Pairs inside its heir's clique
//! (`rows(heir) \ {k}`) are edges already — that clique was completed at the
//! heir's step — so only pairs with a member outside it can be new. Each
//! candidate pair (a < b) is an entry b of column a (every pair of `rows(k)`
//! is), so it is looked up there: still unclaimed means no earlier step made
//! it and no factor supplies it, so step k created it. Cost:
//! Σ_k |rows(k) \ rows(heir k)| · |rows(k)| · log, never more than the game's
//! Σ_k |rows(k)|² and linear when cliques grow a little per step, as they
//! do along a trajectory.

use super::column_structure::ColumnStructure;

/// How an entry of L came to be, in position space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Made {
    Original,
    /// Created at step `k`.
    FillAt(usize),
}

/// The origins of L's entries and the fill each step created, in position
/// space.
#[derive(Clone, Debug)]
pub(crate) struct FillOrigins {
    /// `made[k][i]`: how entry `cs.rows[k][i]` of column k arose.
    pub made: Vec<Vec<Made>>,
    /// `created[k]`: the pairs `(a, b)`, `a < b`, that step k created.
    pub created: Vec<Vec<(usize, usize)>>,
}

pub(crate) fn fill_origins(cs: &ColumnStructure, adj: &[Vec<usize>]) -> FillOrigins {
    let n = cs.rows.len();
    let mut made: Vec<Vec<Option<Made>>> = cs
        .rows
        .iter()
        .enumerate()
        .map(|(k, rows)| {
            // Both lists ascending: walk them together.
            let mut later = adj[k].iter().copied().filter(|&u| u > k).peekable();
            rows.iter()
                .map(|&u| {
                    while later.next_if(|&a| a < u).is_some() {}
                    later.next_if_eq(&u).map(|_| Made::Original)
                })
                .collect()
        })
        .collect();

    let mut created = vec![Vec::new(); n];
    let mut in_heir = vec![usize::MAX; n];
    let mut fresh = Vec::new();
    for (k, created_here) in created.iter_mut().enumerate() {
        let rows = &cs.rows[k];
        if let Some(h) = cs.heir[k] {
            for &u in &cs.rows[h] {
                in_heir[u] = k;
            }
        }
        fresh.clear();
        fresh.extend(rows.iter().copied().filter(|&u| in_heir[u] != k));
        for &a in &fresh {
            for &b in rows {
                // Pairs of two fresh members are visited twice; keep a < b.
                if b == a || (in_heir[b] != k && b < a) {
                    continue;
                }
                let (lo, hi) = (a.min(b), a.max(b));
                let at = cs.rows[lo]
                    .binary_search(&hi)
                    .expect("every pair of a clique is an entry of L");
                if made[lo][at].is_none() {
                    made[lo][at] = Some(Made::FillAt(k));
                    created_here.push((lo, hi));
                }
            }
        }
    }
    let made = made
        .into_iter()
        .map(|col| {
            col.into_iter()
                .map(|m| m.expect("every entry of L is original or made by an earlier step"))
                .collect()
        })
        .collect();
    FillOrigins { made, created }
}
