//! Everything an optimizer computes once per graph topology: the pattern of
//! Ω, the symbolic Cholesky factorization, and the buffers every iteration
//! writes into. Changing a measurement or a kernel keeps it valid; adding or
//! removing a factor needs a new one.

use crate::error::SolverError;
use crate::graph::FactorGraph;
use crate::linear::{
    linearize_graph, schur_marginalize, FactorizeError, NormalEquations, OmegaPattern,
    ScalarOrdering, SparseCholesky,
};
use crate::ordering::{scalar_permutation, Ordering};
use crate::symbolic::GraphStructure;
use crate::variables::{Values, VarKind};

#[derive(Debug)]
pub struct Workspace {
    structure: GraphStructure,
    pattern: OmegaPattern,
    cholesky: SparseCholesky,
    pub(crate) normal: NormalEquations,
    /// The linearization at `trial`, when an optimizer evaluates a trial
    /// point by linearizing it (its cost comes from the same pass).
    trial_normal: NormalEquations,
    /// Ω's diagonal saved while a trial damps it in place.
    saved_diagonal: Vec<f64>,
    pub(crate) delta: Vec<f64>,
    pub(crate) trial: Values,
    schur: bool,
}

impl Workspace {
    /// Validates the graph against `values`, orders its variables and runs
    /// the symbolic analysis.
    pub fn new(
        graph: &FactorGraph,
        values: &Values,
        ordering: &Ordering,
    ) -> Result<Self, SolverError> {
        let structure = graph.validate(values)?;
        let order = ordering
            .variable_order(&structure)
            .map_err(|e| SolverError::Ordering {
                message: e.to_string(),
            })?;
        let scalar = ScalarOrdering::Custom(scalar_permutation(&order, &structure));
        Self::with_scalar_ordering(structure, values, &scalar)
    }

    /// As [`new`](Self::new), with a scalar permutation (or faer's scalar
    /// AMD) given directly.
    pub fn with_scalar_ordering(
        structure: GraphStructure,
        values: &Values,
        ordering: &ScalarOrdering,
    ) -> Result<Self, SolverError> {
        let pattern = OmegaPattern::new(&structure);
        if let ScalarOrdering::Custom(p) = ordering {
            validate_permutation(p, pattern.dim())?;
        }
        let cholesky = SparseCholesky::analyze(&pattern, ordering).map_err(|e| match e {
            FactorizeError::OutOfMemory | FactorizeError::NotPositiveDefinite { .. } => {
                SolverError::OutOfMemory
            }
        })?;
        Ok(Workspace {
            normal: NormalEquations::zeros(&pattern),
            trial_normal: NormalEquations::zeros(&pattern),
            saved_diagonal: vec![0.0; pattern.dim()],
            delta: vec![0.0; pattern.dim()],
            trial: values.clone(),
            schur: false,
            structure,
            pattern,
            cholesky,
        })
    }

    pub fn structure(&self) -> &GraphStructure {
        &self.structure
    }

    pub fn pattern(&self) -> &OmegaPattern {
        &self.pattern
    }

    pub fn cholesky(&self) -> &SparseCholesky {
        &self.cholesky
    }

    /// True when `graph` over `values` still has the topology this workspace
    /// was analysed for.
    pub fn matches(&self, graph: &FactorGraph, values: &Values) -> bool {
        graph.len() == self.structure.factors.len()
            && values.num_variables() == self.structure.num_variables()
            && graph
                .factors()
                .iter()
                .zip(&self.structure.factors)
                .all(|(f, ids)| {
                    f.keys().len() == ids.len()
                        && f.keys()
                            .iter()
                            .zip(ids)
                            .all(|(&k, &id)| values.id(k) == Some(id))
                })
    }

    pub(crate) fn check(&self, graph: &FactorGraph, values: &Values) -> Result<(), SolverError> {
        if self.matches(graph, values) {
            Ok(())
        } else {
            Err(SolverError::TopologyChanged)
        }
    }

    /// Linearizes at `values` into the workspace's normal equations.
    pub fn linearize(&mut self, graph: &FactorGraph, values: &Values) -> Result<(), SolverError> {
        linearize_graph(graph, values, &self.pattern, &mut self.normal);
        self.check_linearization()
    }

    /// Linearizes at `values` into the normal equations and returns the
    /// cost there, without the finiteness checks (the caller makes them).
    pub(crate) fn linearize_unchecked(&mut self, graph: &FactorGraph, values: &Values) -> f64 {
        linearize_graph(graph, values, &self.pattern, &mut self.normal);
        self.normal.cost
    }

    /// Linearizes at `trial` into a spare buffer, leaving the current normal
    /// equations alone, and returns the cost there: bit for bit
    /// `graph.cost(trial)` (same residuals, same summation order).
    pub(crate) fn linearize_trial(&mut self, graph: &FactorGraph) -> f64 {
        linearize_graph(graph, &self.trial, &self.pattern, &mut self.trial_normal);
        self.trial_normal.cost
    }

    /// Makes the last [`linearize_trial`](Self::linearize_trial) the
    /// current linearization (after the trial was accepted; not checked —
    /// call [`check_linearization`](Self::check_linearization) before use).
    pub(crate) fn adopt_trial_linearization(&mut self) {
        std::mem::swap(&mut self.normal, &mut self.trial_normal);
    }

    /// The checks [`linearize`](Self::linearize) makes: a finite cost,
    /// Jacobians and residuals.
    pub(crate) fn check_linearization(&self) -> Result<(), SolverError> {
        if !self.normal.cost.is_finite() {
            return Err(SolverError::NonFinite {
                what: "the cost at the current estimate",
            });
        }
        // A fold rather than `any`: no early exit, so it vectorizes.
        let finite = |v: &[f64]| v.iter().fold(true, |ok, x| ok & x.is_finite());
        if !(finite(&self.normal.omega) && finite(&self.normal.b)) {
            return Err(SolverError::NonFinite {
                what: "a Jacobian or residual entry",
            });
        }
        Ok(())
    }

    /// The normal equations of the last linearization.
    pub fn normal_equations(&self) -> &NormalEquations {
        &self.normal
    }

    /// Solves `(Ω + D) Δ = −b` into `self.delta`, where `D` is added to the
    /// diagonal (`None`: undamped).
    pub(crate) fn solve(&mut self, diagonal_add: Option<&[f64]>) -> Result<(), SolverError> {
        let Some(add) = diagonal_add else {
            return self.solve_current();
        };
        // Damp Ω's diagonal in place and put the saved values back after the
        // solve (bit for bit), rather than copying all of Ω every trial.
        let slots = self.pattern.diagonal_slots();
        let omega = &mut self.normal.omega;
        for ((&slot, &d), saved) in slots.iter().zip(add).zip(&mut self.saved_diagonal) {
            let v = &mut omega[slot];
            *saved = *v;
            *v += d;
        }
        let result = self.solve_current();
        let slots = self.pattern.diagonal_slots();
        let omega = &mut self.normal.omega;
        for (&slot, &v) in slots.iter().zip(&self.saved_diagonal) {
            omega[slot] = v;
        }
        result
    }

    /// Solves `Ω Δ = −b` with `Ω` as it stands in `self.normal`.
    fn solve_current(&mut self) -> Result<(), SolverError> {
        if self.schur {
            return self.solve_schur();
        }
        if let Err(e) = self.cholesky.factorize(&self.pattern, &self.normal.omega) {
            return Err(self.factorize_error(e));
        }
        for (d, b) in self.delta.iter_mut().zip(&self.normal.b) {
            *d = -b;
        }
        self.cholesky.solve_in_place(&mut self.delta);
        if self.delta.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite {
                what: "the step Δ"
            });
        }
        Ok(())
    }

    /// Solves the damped system by eliminating every landmark first
    /// (Schur complement), then back-substituting.
    fn solve_schur(&mut self) -> Result<(), SolverError> {
        let landmarks: Vec<usize> = (0..self.structure.num_variables())
            .filter(|&v| self.structure.kind(v) == VarKind::Landmark)
            .collect();
        let damped = NormalEquations {
            omega: self.normal.omega.clone(),
            b: self.normal.b.clone(),
            cost: self.normal.cost,
        };
        let schur = schur_marginalize(&self.structure, &self.pattern, &damped, &landmarks)?;
        self.delta = schur.solve(self.pattern.index())?;
        if self.delta.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite {
                what: "the step Δ"
            });
        }
        Ok(())
    }

    /// Solve through the Schur complement of the landmarks (`true`) or
    /// with one sparse Cholesky of the whole system (`false`, the default).
    pub fn set_schur(&mut self, schur: bool) {
        self.schur = schur;
    }

    /// `trial ← values ⊞ Δ` with the last solved step.
    pub(crate) fn retract_trial(&mut self, values: &Values) {
        values.retract_into(&self.delta, self.pattern.index(), &mut self.trial);
    }

    /// One numeric Cholesky factorization of the last linearization's Ω
    /// (reusing the symbolic analysis): what the ordering figures time.
    pub fn factorize(&mut self) -> Result<(), SolverError> {
        self.factorize_undamped().map(|_| ())
    }

    /// Factorizes the undamped Ω of the last linearization (for marginals).
    pub(crate) fn factorize_undamped(&mut self) -> Result<&mut SparseCholesky, SolverError> {
        if let Err(e) = self.cholesky.factorize(&self.pattern, &self.normal.omega) {
            return Err(self.factorize_error(e));
        }
        Ok(&mut self.cholesky)
    }

    fn factorize_error(&self, e: FactorizeError) -> SolverError {
        match e {
            FactorizeError::OutOfMemory => SolverError::OutOfMemory,
            FactorizeError::NotPositiveDefinite { scalar } => {
                let (id, component) = self
                    .pattern
                    .index()
                    .variable_of_scalar(scalar)
                    .unwrap_or((0, 0));
                SolverError::Singular {
                    key: self.structure.keys[id],
                    component,
                }
            }
        }
    }
}

fn validate_permutation(p: &[usize], n: usize) -> Result<(), SolverError> {
    if p.len() != n {
        return Err(SolverError::Ordering {
            message: format!(
                "a scalar permutation of length {} for {n} unknowns",
                p.len()
            ),
        });
    }
    let mut seen = vec![false; n];
    for &s in p {
        if s >= n || seen[s] {
            return Err(SolverError::Ordering {
                message: format!("scalar {s} is out of range or repeated"),
            });
        }
        seen[s] = true;
    }
    Ok(())
}
