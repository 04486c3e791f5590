//! `IncrementalSmoother::update` — iSAM2's step on the Bayes tree.

use std::collections::HashSet;

use super::clique::{partial_cholesky, Clique};
use super::symbolic::eliminate_top;
use super::tree::{BayesTree, NONE};
use super::variables::{Slots, Value};
use super::{IncrementalError, IncrementalParams};
use crate::factors::Factor;
use crate::variables::{Key, Values};

/// What one update did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UpdateReport {
    /// Variables whose cliques were removed and eliminated again.
    pub reeliminated: usize,
    /// Variables moved to a new linearization point before eliminating.
    pub relinearized: usize,
    /// Factors linearized (those of the removed top).
    pub linearized: usize,
    /// Variables whose δ back-substitution recomputed.
    pub solved: usize,
    /// Ids of the cliques this update created (the re-eliminated top).
    pub cliques: Vec<usize>,
}

/// Incremental smoothing and mapping on a Bayes tree (iSAM2).
///
/// Holds every factor it was given, the linearization point θ of every
/// variable, the tree of conditionals at θ, and δ, the solution of the
/// tree; the estimate is θ ⊞ δ.
#[derive(Clone, Debug)]
pub struct IncrementalSmoother {
    params: IncrementalParams,
    pub(super) slots: Slots,
    factors: Vec<Factor>,
    factor_slots: Vec<Vec<usize>>,
    /// Factors touching each slot.
    factors_of: Vec<Vec<usize>>,
    pub(super) tree: BayesTree,
    updates: u64,
    /// The next update relinearizes every variable.
    relinearize_all: bool,
    /// Per-factor stamp: the update that last gathered it.
    gathered: Vec<u64>,
    /// Per-slot scratch: local index in the top, or `NONE`.
    local: Vec<usize>,
    /// Per-slot flag of back-substitution: δ moved beyond the threshold.
    pub(crate) moved: Vec<bool>,
    /// Scratch for marginals, by slot offset (kept zero between calls).
    pub(crate) work: Vec<f64>,
    /// Scratch for a clique's dense system while it is eliminated.
    system: Vec<f64>,
}

impl IncrementalSmoother {
    pub fn new(params: IncrementalParams) -> Result<Self, IncrementalError> {
        params.validate()?;
        Ok(IncrementalSmoother {
            params,
            slots: Slots::default(),
            factors: Vec::new(),
            factor_slots: Vec::new(),
            factors_of: Vec::new(),
            tree: BayesTree::default(),
            updates: 0,
            relinearize_all: false,
            gathered: Vec::new(),
            local: Vec::new(),
            moved: Vec::new(),
            work: Vec::new(),
            system: Vec::new(),
        })
    }

    pub fn params(&self) -> &IncrementalParams {
        &self.params
    }

    pub fn tree(&self) -> &BayesTree {
        &self.tree
    }

    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    pub fn num_variables(&self) -> usize {
        self.slots.len()
    }

    /// Keys in the order they were added.
    pub fn keys(&self) -> &[Key] {
        &self.slots.keys
    }

    pub fn contains(&self, key: Key) -> bool {
        self.slots.slot(key).is_some()
    }

    pub(crate) fn slots(&self) -> &Slots {
        &self.slots
    }

    /// How many updates have run.
    pub fn updates_done(&self) -> u64 {
        self.updates
    }

    /// The linearization point θ, laid out by key index (entries no
    /// variable holds are zero).
    pub fn linearization_point(&self) -> &Values {
        &self.slots.theta
    }

    /// The estimate θ ⊞ δ of one variable.
    pub fn estimate_of(&self, key: Key) -> Result<Value, IncrementalError> {
        let slot = self
            .slots
            .slot(key)
            .ok_or(IncrementalError::UnknownKey { key })?;
        Ok(self.slots.estimate(slot))
    }

    /// The whole estimate θ ⊞ δ, laid out like
    /// [`linearization_point`](Self::linearization_point).
    pub fn estimate(&self) -> Values {
        self.estimate_with(&self.slots.delta)
    }

    /// θ ⊞ δ for a δ laid out by slot offset.
    pub(crate) fn estimate_with(&self, delta: &[f64]) -> Values {
        let mut out = self.slots.theta.clone();
        for slot in 0..self.slots.len() {
            let i = self.slots.keys[slot].index();
            match self.slots.estimate_with(slot, delta) {
                Value::Pose(x) => out.poses[i] = x,
                Value::Landmark(m) => out.landmarks[i] = m,
                Value::Scalar(s) => out.scalars[i] = s,
            }
        }
        out
    }

    /// The keys of a clique: frontals (in elimination order), separator.
    pub fn clique_keys(&self, id: usize) -> Option<(Vec<Key>, Vec<Key>)> {
        let c = self.tree.cliques.get(id)?.as_ref()?;
        let keys = |s: &[usize]| s.iter().map(|&v| self.slots.keys[v]).collect();
        Some((keys(&c.frontals), keys(&c.separator)))
    }

    /// The clique holding `key` as a frontal variable.
    pub fn clique_of(&self, key: Key) -> Option<usize> {
        let c = self.tree.clique_of[self.slots.slot(key)?];
        (c != NONE).then_some(c)
    }

    /// The keys in an elimination order the tree realizes (children before
    /// parents): the order under which a batch factorization has the same
    /// L as the tree.
    pub fn elimination_order(&self) -> Vec<Key> {
        self.tree
            .elimination_order()
            .into_iter()
            .map(|s| self.slots.keys[s])
            .collect()
    }

    /// Adds `new_values` (variables not seen before) and `new_factors`,
    /// then brings the tree and δ up to date:
    ///
    /// 1. every `relinearize_skip`-th update, variables whose δ exceeds the
    ///    threshold in some component move θ ← θ ⊞ δ; every variable that
    ///    shares a factor with one is marked, so all those factors are
    ///    linearized again;
    /// 2. the variables the new factors touch are marked;
    /// 3. the marked variables' cliques and their paths to the root are
    ///    removed; the factors lying wholly in the removed part and the
    ///    orphans' cached separator factors are eliminated again, in a
    ///    minimum-degree order that puts the new factors' variables last
    ///    and the new variables after them;
    /// 4. δ is back-substituted from the root down, into every new clique
    ///    and below any clique whose δ moved beyond the wildfire threshold.
    pub fn update(
        &mut self,
        new_factors: &[Factor],
        new_values: &[(Key, Value)],
    ) -> Result<UpdateReport, IncrementalError> {
        self.check(new_factors, new_values)?;
        self.updates += 1;
        let mut report = UpdateReport::default();
        let mut marked: Vec<usize> = Vec::new();
        let mut is_marked = vec![false; self.slots.len() + new_values.len()];

        let all = std::mem::take(&mut self.relinearize_all);
        if all
            || self
                .updates
                .is_multiple_of(self.params.relinearize_skip as u64)
        {
            let threshold = self.params.relinearize_threshold;
            let relinearize: Vec<usize> = (0..self.slots.len())
                .filter(|&s| all || self.slots.delta(s).iter().any(|d| d.abs() > threshold))
                .collect();
            report.relinearized = relinearize.len();
            for &s in &relinearize {
                self.slots.relinearize(s);
                for &f in &self.factors_of[s] {
                    for &v in &self.factor_slots[f] {
                        if !std::mem::replace(&mut is_marked[v], true) {
                            marked.push(v);
                        }
                    }
                }
            }
        }

        let first_new = self.slots.len();
        for &(key, value) in new_values {
            self.slots.push(key, value);
            self.factors_of.push(Vec::new());
        }
        self.tree.ensure_slots(self.slots.len());
        self.local.resize(self.slots.len(), NONE);
        self.moved.resize(self.slots.len(), false);
        let mut in_new_factor = vec![false; self.slots.len()];
        for factor in new_factors {
            let ids: Vec<usize> = factor
                .keys()
                .iter()
                .map(|&k| self.slots.slot(k).expect("checked"))
                .collect();
            let f = self.factors.len();
            for &v in &ids {
                self.factors_of[v].push(f);
                in_new_factor[v] = true;
                if !std::mem::replace(&mut is_marked[v], true) {
                    marked.push(v);
                }
            }
            self.factors.push(factor.clone());
            self.factor_slots.push(ids);
            self.gathered.push(0);
        }

        let removed = self.tree.remove_top(&marked);
        let mut affected = removed.variables;
        affected.extend(marked.iter().filter(|&&v| v >= first_new));
        affected.sort_unstable();
        affected.dedup();
        report.reeliminated = affected.len();
        self.reeliminate(
            &affected,
            &removed.orphans,
            &in_new_factor,
            first_new,
            &mut report,
        )?;
        for &v in &affected {
            self.local[v] = NONE;
        }
        self.back_substitute(&mut report);
        Ok(report)
    }

    /// One update with nothing new that relinearizes every variable at
    /// θ ⊞ δ and re-eliminates the whole tree: a Gauss–Newton step of the
    /// whole graph from the current estimate. What a drive ends with to
    /// remove the linearization error the thresholds left.
    pub fn relinearize_all(&mut self) -> Result<UpdateReport, IncrementalError> {
        self.relinearize_all = true;
        let result = self.update(&[], &[]);
        self.relinearize_all = false;
        result
    }

    /// Refuses an update that names unknown variables or repeats known ones,
    /// before anything changes.
    fn check(
        &self,
        new_factors: &[Factor],
        new_values: &[(Key, Value)],
    ) -> Result<(), IncrementalError> {
        let mut fresh = HashSet::new();
        for &(key, value) in new_values {
            if self.slots.slot(key).is_some() || !fresh.insert(key) {
                return Err(IncrementalError::DuplicateValue { key });
            }
            if !value.fits(key) {
                return Err(IncrementalError::KindMismatch { key });
            }
            if !value.is_finite() {
                return Err(IncrementalError::NonFiniteValue { key });
            }
        }
        let mut touched = HashSet::new();
        for (factor, f) in new_factors.iter().enumerate() {
            for &key in f.keys() {
                if self.slots.slot(key).is_none() && !fresh.contains(&key) {
                    return Err(IncrementalError::MissingValue { factor, key });
                }
                touched.insert(key);
            }
        }
        if let Some(&(key, _)) = new_values.iter().find(|(k, _)| !touched.contains(k)) {
            return Err(IncrementalError::Unconstrained { key });
        }
        Ok(())
    }

    /// Eliminates the affected variables again: orders them, forms the
    /// cliques, assembles each from its factors and its children's separator
    /// factors, and links the new cliques and the orphans into the tree.
    fn reeliminate(
        &mut self,
        affected: &[usize],
        orphans: &[usize],
        in_new_factor: &[bool],
        first_new: usize,
        report: &mut UpdateReport,
    ) -> Result<(), IncrementalError> {
        for (i, &v) in affected.iter().enumerate() {
            self.local[v] = i;
        }
        // The factors wholly inside the affected part; a factor reaching
        // into an orphan was eliminated there and arrives through its
        // separator factor.
        let stamp = self.updates;
        let mut top_factors: Vec<usize> = Vec::new();
        for &v in affected {
            for &f in &self.factors_of[v] {
                if self.gathered[f] != stamp
                    && self.factor_slots[f].iter().all(|&u| self.local[u] != NONE)
                {
                    self.gathered[f] = stamp;
                    top_factors.push(f);
                }
            }
        }
        let local_lists: Vec<Vec<usize>> = top_factors
            .iter()
            .map(|&f| {
                self.factor_slots[f]
                    .iter()
                    .map(|&u| self.local[u])
                    .collect()
            })
            .chain(orphans.iter().map(|&o| {
                let c = self.tree.clique(o);
                c.separator.iter().map(|&u| self.local[u]).collect()
            }))
            .collect();
        let refs: Vec<&[usize]> = local_lists.iter().map(Vec::as_slice).collect();
        let weight: Vec<usize> = affected.iter().map(|&v| self.slots.dim(v)).collect();
        let group: Vec<u8> = affected
            .iter()
            .map(|&v| u8::from(in_new_factor[v]) + u8::from(v >= first_new))
            .collect();
        let top = eliminate_top(affected.len(), &refs, &weight, &group);

        // Each factor goes to the clique of its first-eliminated variable,
        // each orphan under the clique of its first-eliminated separator
        // variable.
        let first_of = |list: &[usize]| {
            list.iter()
                .copied()
                .min_by_key(|&u| top.position[u])
                .map(|u| top.clique_of[u])
        };
        let mut clique_factors: Vec<Vec<usize>> = vec![Vec::new(); top.cliques.len()];
        let mut clique_orphans: Vec<Vec<usize>> = vec![Vec::new(); top.cliques.len()];
        for (k, list) in local_lists.iter().enumerate() {
            let Some(c) = first_of(list) else { continue };
            if k < top_factors.len() {
                clique_factors[c].push(top_factors[k]);
            } else {
                clique_orphans[c].push(orphans[k - top_factors.len()]);
            }
        }
        report.linearized = top_factors.len();

        // Children before parents: the new cliques were made parents first.
        let mut ids = vec![NONE; top.cliques.len()];
        let mut new_children: Vec<Vec<usize>> = vec![Vec::new(); top.cliques.len()];
        for (c, new) in top.cliques.iter().enumerate().rev() {
            let frontals: Vec<usize> = new.frontals.iter().map(|&u| affected[u]).collect();
            let separator: Vec<usize> = new.separator.iter().map(|&u| affected[u]).collect();
            let mut children = std::mem::take(&mut new_children[c]);
            children.extend(&clique_orphans[c]);
            let clique =
                self.eliminate_clique(frontals, separator, children, &clique_factors[c])?;
            let id = self.tree.insert(clique);
            ids[c] = id;
            report.cliques.push(id);
            match new.parent {
                Some(p) => new_children[p].push(id),
                None => self.tree.roots.push(id),
            }
        }
        for (c, new) in top.cliques.iter().enumerate() {
            let id = ids[c];
            let parent = new.parent.map(|p| ids[p]);
            let children = {
                let clique = self.tree.cliques[id].as_mut().expect("just inserted");
                clique.parent = parent;
                clique.children.clone()
            };
            for child in children {
                if let Some(ch) = self.tree.cliques[child].as_mut() {
                    ch.parent = Some(id);
                }
            }
            for &v in &self.tree.clique(id).frontals.clone() {
                self.tree.clique_of[v] = id;
            }
        }
        Ok(())
    }

    /// Gathers one clique's system over frontals ∪ separator from its
    /// factors (linearized at θ) and its children's separator factors, and
    /// eliminates the frontals.
    fn eliminate_clique(
        &mut self,
        frontals: Vec<usize>,
        separator: Vec<usize>,
        children: Vec<usize>,
        factors: &[usize],
    ) -> Result<Clique, IncrementalError> {
        // Local scalar offset of each variable of the clique, in `local`
        // (overwriting the top's local ids for the duration: restored below).
        let vars: Vec<usize> = frontals.iter().chain(&separator).copied().collect();
        let saved: Vec<usize> = vars.iter().map(|&v| self.local[v]).collect();
        let mut n = 0;
        for &v in &vars {
            self.local[v] = n;
            n += self.slots.dim(v);
        }
        let nf: usize = frontals.iter().map(|&v| self.slots.dim(v)).sum();
        let mut m = std::mem::take(&mut self.system);
        m.clear();
        m.resize(n * n, 0.0);
        let mut eta = vec![0.0; n];
        for &f in factors {
            let factor = &self.factors[f];
            let lin = factor.linearize(&self.slots.theta, true);
            let e = lin.error();
            let w = factor.kernel.weight(e);
            let ids = &self.factor_slots[f];
            let finite = lin.residual.iter().all(|x| x.is_finite())
                && lin
                    .jacobians
                    .iter()
                    .all(|j| j.iter().all(|x| x.is_finite()))
                && w.is_finite();
            if !finite {
                return Err(IncrementalError::NonFinite {
                    key: self.slots.keys[ids[0]],
                });
            }
            for (a, &va) in ids.iter().enumerate() {
                let (oa, da) = (self.local[va], self.slots.dim(va));
                let ja = &lin.jacobians[a];
                for r in 0..da {
                    let g: f64 = (0..lin.dim).map(|t| ja[(t, r)] * lin.residual[t]).sum();
                    eta[oa + r] -= w * g;
                }
                for (b, &vb) in ids.iter().enumerate() {
                    let (ob, db) = (self.local[vb], self.slots.dim(vb));
                    let jb = &lin.jacobians[b];
                    for c in 0..db {
                        let col = ob + c;
                        for r in 0..da {
                            let row = oa + r;
                            if row >= col {
                                let h: f64 = (0..lin.dim).map(|t| ja[(t, r)] * jb[(t, c)]).sum();
                                m[col * n + row] += w * h;
                            }
                        }
                    }
                }
            }
        }
        let mut at = Vec::new();
        for &child in &children {
            let ch = self.tree.clique(child);
            at.clear();
            for &v in &ch.separator {
                let o = self.local[v];
                at.extend(o..o + self.slots.dim(v));
            }
            // The child's packed lower triangle, mirrored into this one's
            // lower triangle where the orders differ (an orphan's separator
            // is in the order of its last elimination).
            let mut packed = ch.separator_information.iter();
            for (q, &col) in at.iter().enumerate() {
                for (&row, v) in at[q..].iter().zip(&mut packed) {
                    let (r, c) = if row >= col { (row, col) } else { (col, row) };
                    m[c * n + r] += v;
                }
                eta[col] += ch.separator_eta[q];
            }
        }
        let result = partial_cholesky(&mut m, &mut eta, n, nf);
        if let Err(scalar) = result {
            self.system = m;
            let (mut at, mut which) = (0, vars[0]);
            for &v in &vars {
                if self.local[v] <= scalar {
                    at = self.local[v];
                    which = v;
                }
            }
            return Err(IncrementalError::Singular {
                key: self.slots.keys[which],
                component: scalar - at,
            });
        }
        for (&v, &s) in vars.iter().zip(&saved) {
            self.local[v] = s;
        }
        let ns = n - nf;
        let mut separator_information = Vec::with_capacity(ns * (ns + 1) / 2);
        for q in nf..n {
            separator_information.extend_from_slice(&m[q * n + q..(q + 1) * n]);
        }
        let l = m[..n * nf].to_vec();
        self.system = m;
        Ok(Clique {
            frontals,
            separator,
            parent: None,
            children,
            frontal_dim: nf,
            separator_dim: ns,
            l,
            y: eta[..nf].to_vec(),
            separator_eta: eta[nf..].to_vec(),
            separator_information,
            eliminated_at: self.updates,
        })
    }
}
