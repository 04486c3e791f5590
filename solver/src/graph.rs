//! The factor graph: a list of factors over keyed variables.

use crate::error::SolverError;
use crate::factors::Factor;
use crate::kernels::Kernel;
use crate::symbolic::GraphStructure;
use crate::variables::Values;

#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FactorGraph {
    factors: Vec<Factor>,
}

impl FactorGraph {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a factor and returns its index.
    pub fn add(&mut self, factor: impl Into<Factor>) -> usize {
        self.factors.push(factor.into());
        self.factors.len() - 1
    }

    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    pub fn factor(&self, k: usize) -> Option<&Factor> {
        self.factors.get(k)
    }

    /// Mutable access for changing a measurement or a kernel; the structure
    /// (which variables a factor touches) must not change through it.
    pub fn factor_mut(&mut self, k: usize) -> Option<&mut Factor> {
        self.factors.get_mut(k)
    }

    pub fn len(&self) -> usize {
        self.factors.len()
    }

    pub fn is_empty(&self) -> bool {
        self.factors.is_empty()
    }

    /// Applies one kernel to every factor.
    pub fn set_kernel(&mut self, kernel: Kernel) {
        for f in &mut self.factors {
            f.kernel = kernel;
        }
    }

    /// `J(y) = Σₖ ρ(eₖ)`.
    pub fn cost(&self, values: &Values) -> f64 {
        self.factors.iter().map(|f| f.cost(values)).sum()
    }

    /// The structure with the numbers taken out, after checking that every
    /// key has a value.
    pub fn structure(&self, values: &Values) -> Result<GraphStructure, SolverError> {
        let mut factors = Vec::with_capacity(self.factors.len());
        for (k, f) in self.factors.iter().enumerate() {
            let mut ids = Vec::with_capacity(f.keys().len());
            for &key in f.keys() {
                let id = values
                    .id(key)
                    .ok_or(SolverError::MissingVariable { factor: k, key })?;
                ids.push(id);
            }
            factors.push(ids);
        }
        Ok(GraphStructure {
            keys: values.keys(),
            factors,
        })
    }

    /// Checks that the problem is well posed before anything is factored:
    /// a factor exists, every key has a value, every variable is touched, and
    /// every connected part has a prior (so no gauge freedom is left).
    pub fn validate(&self, values: &Values) -> Result<GraphStructure, SolverError> {
        if self.factors.is_empty() {
            return Err(SolverError::EmptyGraph);
        }
        let structure = self.structure(values)?;
        let n = structure.num_variables();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut a: usize) -> usize {
            while parent[a] != a {
                parent[a] = parent[parent[a]];
                a = parent[a];
            }
            a
        }
        let mut touched = vec![false; n];
        for ids in &structure.factors {
            for &id in ids {
                touched[id] = true;
            }
            for w in ids.windows(2) {
                let (a, b) = (find(&mut parent, w[0]), find(&mut parent, w[1]));
                parent[a] = b;
            }
        }
        if let Some(id) = touched.iter().position(|t| !t) {
            return Err(SolverError::Unconstrained {
                key: structure.keys[id],
            });
        }
        let mut anchored = vec![false; n];
        for (f, ids) in self.factors.iter().zip(&structure.factors) {
            if f.is_anchor() {
                let root = find(&mut parent, ids[0]);
                anchored[root] = true;
            }
        }
        for id in 0..n {
            let root = find(&mut parent, id);
            if !anchored[root] {
                return Err(SolverError::MissingPrior {
                    key: structure.keys[id],
                });
            }
        }
        if !values.all_finite() {
            return Err(SolverError::NonFinite {
                what: "an initial value",
            });
        }
        Ok(structure)
    }
}
