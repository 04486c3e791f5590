//! Back-substitution with the wildfire rule, and the marginal covariance of
//! one variable from the conditionals on its path to the root.

use nalgebra::DMatrix;

use super::clique::{back_substitute, forward_substitute};
use super::{IncrementalError, IncrementalSmoother, UpdateReport};
use crate::variables::{Key, Values};

impl IncrementalSmoother {
    /// δ from the root down: a clique is solved when it was just eliminated
    /// or a variable of its separator moved beyond the wildfire threshold
    /// since the cliques below last saw it; below a clique that is not
    /// solved nothing changes, so the walk stops.
    pub(super) fn back_substitute(&mut self, report: &mut UpdateReport) {
        let threshold = self.params().wildfire_threshold;
        let stamp = self.updates_done();
        let mut moved_list = Vec::new();
        let mut stack: Vec<usize> = self.tree().roots.clone();
        let mut x = Vec::new();
        while let Some(c) = stack.pop() {
            let clique = self.tree.clique(c);
            let fresh = clique.eliminated_at == stamp;
            if !fresh && !clique.separator.iter().any(|&v| self.moved[v]) {
                continue;
            }
            x.clear();
            x.resize(clique.rows(), 0.0);
            let slots = &mut self.slots;
            let mut o = clique.frontal_dim;
            for &v in &clique.separator {
                let d = slots.delta(v);
                x[o..o + d.len()].copy_from_slice(d);
                o += d.len();
            }
            clique.solve_conditional(&mut x);
            stack.extend(&clique.children);
            let mut o = 0;
            for &v in &clique.frontals {
                let off = slots.offsets[v];
                let d = slots.dim(v);
                let new = &x[o..o + d];
                slots.delta[off..off + d].copy_from_slice(new);
                // Against what the cliques below were solved with, so that
                // steps below the threshold add up until they exceed it.
                let sent = &mut slots.sent[off..off + d];
                let change = sent
                    .iter()
                    .zip(new)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                if change > threshold || !change.is_finite() {
                    sent.copy_from_slice(new);
                    self.moved[v] = true;
                    moved_list.push(v);
                }
                report.solved += 1;
                o += d;
            }
        }
        for v in moved_list {
            self.moved[v] = false;
        }
    }

    /// θ ⊞ δ with δ back-substituted through every clique, ignoring the
    /// wildfire threshold (GTSAM's `calculateBestEstimate`): what the
    /// current linearization says, without the changes below the threshold
    /// that [`estimate`](Self::estimate) leaves out. One pass over the
    /// tree's conditionals, nothing stored.
    pub fn best_estimate(&self) -> Values {
        let mut delta = vec![0.0; self.slots().total_dim()];
        let mut stack: Vec<usize> = self.tree().roots.clone();
        let mut x = Vec::new();
        while let Some(c) = stack.pop() {
            let clique = self.tree().clique(c);
            self.gather(c, &delta, &mut x);
            clique.solve_conditional(&mut x);
            self.scatter(c, &x, &mut delta);
            stack.extend(&clique.children);
        }
        self.estimate_with(&delta)
    }

    /// The marginal covariance of `key` under the tree's linearization:
    /// its block of Λ⁻¹, from `L Lᵀ X = E` solved only along the path from
    /// its clique to the root (every other clique's part of the solution
    /// is zero going up and unread coming down). For the newest pose, which
    /// sits in the root, that is one small dense solve.
    pub fn marginal_covariance(&mut self, key: Key) -> Result<DMatrix<f64>, IncrementalError> {
        let slot = self
            .slots()
            .slot(key)
            .ok_or(IncrementalError::UnknownKey { key })?;
        let start = self
            .clique_of(key)
            .ok_or(IncrementalError::UnknownKey { key })?;
        let mut path = vec![start];
        while let Some(p) = self.tree().clique(*path.last().expect("non-empty")).parent {
            path.push(p);
        }
        let d = key.dim();
        let total = self.slots().total_dim();
        let origin = self.slots().offsets[slot];
        let mut out = DMatrix::zeros(d, d);
        let mut work = std::mem::take(&mut self.work);
        work.resize(total, 0.0);
        let mut x = Vec::new();
        for t in 0..d {
            work[origin + t] = 1.0;
            // Up: z = L⁻¹ e, clique by clique.
            for &c in &path {
                let clique = self.tree().clique(c);
                self.gather(c, &work, &mut x);
                forward_substitute(&clique.l, clique.rows(), clique.frontal_dim, &mut x);
                self.scatter(c, &x, &mut work);
            }
            // Down: x = L⁻ᵀ z, the separators already solved above.
            for &c in path.iter().rev() {
                let clique = self.tree().clique(c);
                self.gather(c, &work, &mut x);
                back_substitute(&clique.l, clique.rows(), clique.frontal_dim, &mut x);
                self.scatter(c, &x, &mut work);
            }
            for r in 0..d {
                out[(r, t)] = work[origin + r];
            }
            for &c in &path {
                for &v in &self.tree().clique(c).frontals {
                    let o = self.slots().offsets[v];
                    work[o..o + self.slots().dim(v)].fill(0.0);
                }
            }
        }
        self.work = work;
        // Symmetrize the rounding away.
        Ok((&out + out.transpose()) * 0.5)
    }

    /// The clique's variables' entries of `work` into `x` (frontals, then
    /// separator).
    fn gather(&self, c: usize, work: &[f64], x: &mut Vec<f64>) {
        let clique = self.tree().clique(c);
        x.clear();
        for &v in clique.frontals.iter().chain(&clique.separator) {
            let o = self.slots().offsets[v];
            x.extend_from_slice(&work[o..o + self.slots().dim(v)]);
        }
    }

    fn scatter(&self, c: usize, x: &[f64], work: &mut [f64]) {
        let clique = self.tree().clique(c);
        let mut at = 0;
        for &v in clique.frontals.iter().chain(&clique.separator) {
            let o = self.slots().offsets[v];
            let d = self.slots().dim(v);
            work[o..o + d].copy_from_slice(&x[at..at + d]);
            at += d;
        }
    }
}
