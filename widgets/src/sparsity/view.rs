//! The Sparsity Scope's state: a graph, an ordering, and how far the
//! elimination game has been played.
//!
//! Step `k` (`0..=n`) is the number of variables eliminated. At step `k` the
//! first `k` columns of L are written; the variables eliminated are gone
//! from the graph, and every fill edge their eliminations created joins the
//! survivors. The trailing block of the L picture is then the pattern of the
//! Schur complement still to be factored — at `k = 0` it is Ω permuted, at
//! `k = n` L is complete and its nonzeros are the `nnz(L)` readout.
//!
//! Changing the preset or the ordering shows the finished factor (`k = n`);
//! [`reset`](SparsityView::reset) goes back to `k = 0` to play the game.

use springs_scenes::scene::Scene;
use springs_solver::ordering::Ordering;
use springs_solver::symbolic::{try_eliminate, BlockOrigin, Elimination, EliminationStep};

use super::model::{BlockKind, GraphModel};
use super::{Hover, Preset, SparsityError};
use crate::canvas::Theme;

/// The numbers under the figure (`data-value`s of the readouts).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readouts {
    /// Nonzeros of Ω's lower triangle, scalars, diagonal included.
    pub nnz_omega: usize,
    /// Nonzeros of L under the ordering, same convention.
    pub nnz_l: usize,
    /// nnz(L) as a fraction of a dense lower triangle N(N+1)/2.
    pub density: f64,
    /// Variable pairs joined by elimination that no factor joins.
    pub fill_edges: usize,
    /// Σ c_j² over the scalar columns of L.
    pub flops: u64,
    /// Variables eliminated so far, and in all.
    pub step: usize,
    pub steps: usize,
    /// Nonzeros in the columns of L written so far (= `nnz_l` at the end).
    pub nnz_l_written: usize,
    /// Fill edges created so far (= `fill_edges` at the end).
    pub fill_so_far: usize,
}

/// The w15.2 figure's state; the module docs say what it holds.
#[derive(Clone, Debug)]
pub struct SparsityView {
    preset: Option<Preset>,
    model: GraphModel,
    ordering: Ordering,
    elimination: Elimination,
    /// Per elimination step: nnz of its column of L.
    column_nnz: Vec<usize>,
    step: usize,
    /// What the pointer is over; drawn highlighted. Set it from
    /// [`hit_test_sparsity`](super::hit_test_sparsity); ids out of range
    /// are ignored.
    pub hover: Option<Hover>,
    /// The variable picked for "move first / last" (keyboard or click).
    pub selected: Option<usize>,
    /// The palette it is drawn in.
    pub theme: Theme,
}

impl SparsityView {
    /// A preset under minimum degree, game finished.
    pub fn new(preset: Preset) -> Result<Self, SparsityError> {
        let mut s = Self::from_scene(&preset.scene(), preset.title())?;
        s.preset = Some(preset);
        Ok(s)
    }

    /// Any scene (a g2o file, say) under minimum degree, game finished.
    pub fn from_scene(scene: &Scene, title: &str) -> Result<Self, SparsityError> {
        let model = GraphModel::from_scene(scene, title)?;
        let ordering = Ordering::MinimumDegree;
        let elimination = play(&model, &ordering)?;
        let mut s = SparsityView {
            preset: None,
            column_nnz: Vec::new(),
            step: 0,
            hover: None,
            selected: None,
            theme: Theme::Light,
            model,
            ordering,
            elimination,
        };
        s.refresh();
        Ok(s)
    }

    /// The preset shown, if the graph is one.
    pub fn preset(&self) -> Option<Preset> {
        self.preset
    }

    /// Switches graph by name (`loop`, `hub`, `apartment`, `chain`), keeping
    /// the ordering's name (a custom order restarts as minimum degree).
    pub fn set_preset(&mut self, name: &str) -> Result<(), SparsityError> {
        let preset: Preset = name.parse()?;
        let model = GraphModel::from_scene(&preset.scene(), preset.title())?;
        let ordering = match self.ordering {
            Ordering::Custom(_) => Ordering::MinimumDegree,
            ref o => o.clone(),
        };
        self.elimination = play(&model, &ordering)?;
        self.model = model;
        self.ordering = ordering;
        self.preset = Some(preset);
        self.hover = None;
        self.selected = None;
        self.refresh();
        Ok(())
    }

    /// Switches ordering by name: `min-degree`, `amd`, `chronological`,
    /// `poses-first`, `landmarks-first`, `custom` (the current order, ready
    /// for moves) or `custom:<ids>` (validated).
    pub fn set_ordering(&mut self, name: &str) -> Result<(), SparsityError> {
        let ordering = if name.trim() == "custom" {
            Ordering::Custom(self.order().to_vec())
        } else {
            name.parse()?
        };
        self.apply(ordering)
    }

    /// Eliminates in exactly `order` (variable ids, first eliminated first).
    pub fn set_custom_order(&mut self, order: &[usize]) -> Result<(), SparsityError> {
        self.apply(Ordering::Custom(order.to_vec()))
    }

    /// Moves `variable` to the front of the current order (eliminated
    /// first); the ordering becomes `custom`.
    pub fn move_first(&mut self, variable: usize) -> Result<(), SparsityError> {
        let mut order = self.without(variable)?;
        order.insert(0, variable);
        self.apply(Ordering::Custom(order))
    }

    /// Moves `variable` to the back of the current order (eliminated last).
    pub fn move_last(&mut self, variable: usize) -> Result<(), SparsityError> {
        let mut order = self.without(variable)?;
        order.push(variable);
        self.apply(Ordering::Custom(order))
    }

    fn without(&self, variable: usize) -> Result<Vec<usize>, SparsityError> {
        let n = self.model.num_variables();
        if variable >= n {
            return Err(SparsityError::NoSuchVariable {
                variable,
                num_variables: n,
            });
        }
        Ok(self
            .order()
            .iter()
            .copied()
            .filter(|&v| v != variable)
            .collect())
    }

    fn apply(&mut self, ordering: Ordering) -> Result<(), SparsityError> {
        self.elimination = play(&self.model, &ordering)?;
        self.ordering = ordering;
        self.refresh();
        Ok(())
    }

    /// Per-step column sizes, and the game moved to its end.
    fn refresh(&mut self) {
        let s = &self.model.structure;
        self.column_nnz = self
            .elimination
            .steps()
            .iter()
            .map(|st| {
                let d = s.dim(st.variable);
                let w: usize = st.clique.iter().map(|&u| s.dim(u)).sum();
                d * (d + 1) / 2 + d * w
            })
            .collect();
        self.step = self.steps();
    }

    pub fn model(&self) -> &GraphModel {
        &self.model
    }

    pub fn ordering(&self) -> &Ordering {
        &self.ordering
    }

    /// The ordering's stable name (`custom` for a custom order).
    pub fn ordering_name(&self) -> &'static str {
        self.ordering.name()
    }

    pub fn elimination(&self) -> &Elimination {
        &self.elimination
    }

    /// The elimination order, first eliminated first.
    pub fn order(&self) -> &[usize] {
        self.elimination.order()
    }

    /// When `variable` is eliminated (0-based), if it exists.
    pub fn position(&self, variable: usize) -> Option<usize> {
        (variable < self.model.num_variables()).then(|| self.elimination.position(variable))
    }

    // --- the game -------------------------------------------------------

    /// Variables eliminated so far, `0..=steps()`.
    pub fn step(&self) -> usize {
        self.step
    }

    /// The number of steps in the game: one per variable.
    pub fn steps(&self) -> usize {
        self.model.num_variables()
    }

    /// Moves to step `k`, clamped to `0..=steps()`.
    pub fn set_step(&mut self, k: usize) {
        self.step = k.min(self.steps());
    }

    /// Eliminates one more variable; `false` (and no change) at the end.
    pub fn step_forward(&mut self) -> bool {
        let more = self.step < self.steps();
        if more {
            self.step += 1;
        }
        more
    }

    /// Un-eliminates the last variable; `false` at the start.
    pub fn step_back(&mut self) -> bool {
        let more = self.step > 0;
        if more {
            self.step -= 1;
        }
        more
    }

    /// Back to step 0: Ω, nothing eliminated.
    pub fn reset(&mut self) {
        self.step = 0;
    }

    /// The step just played (the one that reached [`step`](Self::step)):
    /// its variable, its clique, the fill it made. `None` at step 0.
    pub fn current(&self) -> Option<&EliminationStep> {
        self.step
            .checked_sub(1)
            .and_then(|k| self.elimination.steps().get(k))
    }

    /// The step the figure highlights: [`current`](Self::current), except
    /// at the end, where the figure shows the filled graph instead (the
    /// last variable eliminated never has neighbours left, so no step is
    /// hidden).
    pub(crate) fn highlighted(&self) -> Option<&EliminationStep> {
        if self.step >= self.steps() {
            None
        } else {
            self.current()
        }
    }

    /// Whether the figure draws `variable` as still in the graph: before
    /// its elimination, and everywhere once the game is over (the filled
    /// graph).
    pub(crate) fn drawn_live(&self, variable: usize) -> bool {
        self.step >= self.steps() || self.is_live(variable)
    }

    /// Whether `variable` is still in the graph at the current step.
    pub fn is_live(&self, variable: usize) -> bool {
        self.position(variable).is_some_and(|p| p >= self.step)
    }

    /// Whether the block of L (or of the Schur complement still to factor)
    /// joining `a` and `b` is nonzero at the current step: an original
    /// block always, fill once its creator has been eliminated.
    pub fn block_present(&self, a: usize, b: usize) -> bool {
        if a >= self.model.num_variables() || b >= self.model.num_variables() {
            return false;
        }
        match self.elimination.block_origin(a, b) {
            None => false,
            Some(BlockOrigin::Original) => true,
            Some(BlockOrigin::Fill { created_by }) => {
                self.elimination.position(created_by) < self.step
            }
        }
    }

    /// The kind of L's block `(a, b)` — Ω's kind for an original block,
    /// [`BlockKind::Fill`] for fill — or `None` when it is zero in L.
    pub fn l_block_kind(&self, a: usize, b: usize) -> Option<BlockKind> {
        if a >= self.model.num_variables() || b >= self.model.num_variables() {
            return None;
        }
        match self.elimination.block_origin(a, b)? {
            BlockOrigin::Original => self.model.block_kind(a, b),
            BlockOrigin::Fill { .. } => Some(BlockKind::Fill),
        }
    }

    pub fn readouts(&self) -> Readouts {
        let e = &self.elimination;
        let k = self.step.min(self.column_nnz.len());
        Readouts {
            nnz_omega: e.nnz_omega,
            nnz_l: e.nnz_l,
            density: e.density(),
            fill_edges: e.fill_edges,
            flops: e.flops,
            step: self.step,
            steps: self.steps(),
            nnz_l_written: self.column_nnz[..k].iter().sum(),
            fill_so_far: e.steps()[..k].iter().map(|s| s.fill.len()).sum(),
        }
    }
}

fn play(model: &GraphModel, ordering: &Ordering) -> Result<Elimination, SparsityError> {
    let order = ordering.variable_order(&model.structure)?;
    Ok(try_eliminate(&model.structure, &order)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_the_hub_landmark_first_and_last() {
        let mut s = SparsityView::new(Preset::Hub).unwrap();
        s.move_first(8).unwrap();
        assert_eq!(s.ordering_name(), "custom");
        assert_eq!((s.readouts().nnz_l, s.readouts().fill_edges), (351, 20));
        s.move_last(8).unwrap();
        assert_eq!(s.readouts().nnz_l, 216);
        assert!(matches!(
            s.move_first(9),
            Err(SparsityError::NoSuchVariable { variable: 9, .. })
        ));
        assert!(s.set_custom_order(&[0, 0, 1]).is_err());
        assert_eq!(s.readouts().nnz_l, 216, "a refused order changes nothing");
    }

    #[test]
    fn stepping_clamps_and_counts_columns() {
        let mut s = SparsityView::new(Preset::Loop).unwrap();
        assert_eq!(s.step(), s.steps());
        assert!(!s.step_forward());
        s.reset();
        assert!(!s.step_back());
        assert_eq!(s.readouts().nnz_l_written, 0);
        assert!(s.current().is_none());
        s.set_step(usize::MAX);
        assert_eq!(s.step(), 30);
        let r = s.readouts();
        assert_eq!((r.nnz_l_written, r.fill_so_far), (r.nnz_l, r.fill_edges));
    }
}
