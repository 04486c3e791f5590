//! The Bayes tree: cliques in a slab, a variable → clique index, the roots.
//!
//! Every clique's separator lies in its parent's frontals ∪ separator, so
//! a variable's clique and the path from it to the root hold everything the
//! variable was ever eliminated together with. Removing the top above a set
//! of variables — each one's clique and its path to the root — therefore
//! removes every conditional that depends on them, and leaves *orphans*:
//! subtrees whose root's parent was removed, each summarized by its cached
//! separator factor.

use super::clique::Clique;

/// A slot's clique when it has none yet.
pub(crate) const NONE: usize = usize::MAX;

#[derive(Clone, Debug, Default)]
pub struct BayesTree {
    pub(crate) cliques: Vec<Option<Clique>>,
    free: Vec<usize>,
    pub(crate) roots: Vec<usize>,
    /// The clique holding each variable slot as a frontal.
    pub(crate) clique_of: Vec<usize>,
}

/// What removing the top left behind.
#[derive(Debug, Default)]
pub(crate) struct RemovedTop {
    /// Frontal variables of the removed cliques.
    pub variables: Vec<usize>,
    /// Roots of the orphaned subtrees (parent link cleared).
    pub orphans: Vec<usize>,
}

impl BayesTree {
    pub(crate) fn clique(&self, id: usize) -> &Clique {
        self.cliques[id].as_ref().expect("a live clique id")
    }

    /// Live cliques with their ids.
    pub fn cliques(&self) -> impl Iterator<Item = (usize, &Clique)> + '_ {
        self.cliques
            .iter()
            .enumerate()
            .filter_map(|(id, c)| c.as_ref().map(|c| (id, c)))
    }

    pub fn len(&self) -> usize {
        self.cliques.len() - self.free.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// nnz(L) the conditionals hold, in scalars (lower triangle with the
    /// diagonal, blocks dense — the convention of `symbolic`).
    pub fn nnz_l(&self) -> usize {
        self.cliques().map(|(_, c)| c.nnz_l()).sum()
    }

    pub(crate) fn ensure_slots(&mut self, n: usize) {
        self.clique_of.resize(n, NONE);
    }

    pub(crate) fn insert(&mut self, clique: Clique) -> usize {
        match self.free.pop() {
            Some(id) => {
                self.cliques[id] = Some(clique);
                id
            }
            None => {
                self.cliques.push(Some(clique));
                self.cliques.len() - 1
            }
        }
    }

    /// Removes each marked variable's clique and its path to the root.
    pub(crate) fn remove_top(&mut self, marked: &[usize]) -> RemovedTop {
        let mut removed = Vec::new();
        for &slot in marked {
            let mut c = self.clique_of[slot];
            while c != NONE {
                let Some(clique) = self.cliques[c].take() else {
                    break; // this path is already removed from here up
                };
                self.free.push(c);
                let parent = clique.parent.unwrap_or(NONE);
                removed.push(clique);
                c = parent;
            }
        }
        let mut out = RemovedTop::default();
        for clique in removed {
            for &v in &clique.frontals {
                self.clique_of[v] = NONE;
            }
            out.variables.extend_from_slice(&clique.frontals);
            for &child in &clique.children {
                if let Some(ch) = self.cliques[child].as_mut() {
                    ch.parent = None;
                    out.orphans.push(child);
                }
            }
        }
        let cliques = &self.cliques;
        self.roots.retain(|&r| cliques[r].is_some());
        out
    }

    /// Slots in an elimination order the tree realizes: every clique after
    /// its children, its frontals in order.
    pub(crate) fn elimination_order(&self) -> Vec<usize> {
        let mut order = Vec::new();
        // Reverse of a pre-order with frontals reversed is a post-order.
        let mut stack: Vec<usize> = self.roots.clone();
        while let Some(c) = stack.pop() {
            let clique = self.clique(c);
            order.extend(clique.frontals.iter().rev());
            stack.extend(&clique.children);
        }
        order.reverse();
        order
    }
}
