//! The chordal objective of a pose graph:
//! `F(x) = Σ κ ‖Rⱼ − Rᵢ R̃ᵢⱼ‖²_F + τ ‖tⱼ − tᵢ − Rᵢ t̃ᵢⱼ‖²` (SE-Sync's
//! convention: no ½).

use nalgebra::{Matrix2, Vector2};

use super::{CertifyError, Weighting};
use crate::factors::FactorModel;
use crate::geometry::Se2;
use crate::graph::FactorGraph;
use crate::kernels::Kernel;

/// One relative-pose measurement `z = (R̃, t̃)` of pose j in pose i's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub i: usize,
    pub j: usize,
    /// `R̃` as (cos, sin).
    pub rotation: [f64; 2],
    pub translation: Vector2<f64>,
    pub kappa: f64,
    pub tau: f64,
}

impl Edge {
    pub fn rotation_matrix(&self) -> Matrix2<f64> {
        let [c, s] = self.rotation;
        Matrix2::new(c, -s, s, c)
    }

    /// This edge's term of F at poses `xi`, `xj`.
    pub fn cost(&self, xi: &Se2, xj: &Se2) -> f64 {
        let (ci, si) = (xi.rotation().cos(), xi.rotation().sin());
        let (cj, sj) = (xj.rotation().cos(), xj.rotation().sin());
        let [c, s] = self.rotation;
        // Rᵢ R̃ is the rotation (cφ, sφ); ‖Rⱼ − R_φ‖²_F = 2 ‖(cⱼ − cφ, sⱼ − sφ)‖².
        let (cp, sp) = (ci * c - si * s, si * c + ci * s);
        let rot = 2.0 * ((cj - cp).powi(2) + (sj - sp).powi(2));
        let (a, b) = (self.translation.x, self.translation.y);
        let ex = xj.x() - xi.x() - (ci * a - si * b);
        let ey = xj.y() - xi.y() - (si * a + ci * b);
        self.kappa * rot + self.tau * (ex * ex + ey * ey)
    }
}

/// A pose graph's chordal objective: `n` poses and the weighted edges.
#[derive(Clone, Debug, PartialEq)]
pub struct ChordalProblem {
    pub poses: usize,
    pub edges: Vec<Edge>,
    pub weighting: Weighting,
}

impl ChordalProblem {
    /// The between factors of `graph` over `poses` poses, weighted by
    /// `weighting`. A single pose prior (the gauge) is ignored; anything
    /// else that is not an L2 between factor is refused with its reason.
    pub fn from_graph(
        graph: &FactorGraph,
        poses: usize,
        weighting: Weighting,
    ) -> Result<Self, CertifyError> {
        let mut edges = Vec::with_capacity(graph.len());
        let mut priors = 0;
        for (k, f) in graph.factors().iter().enumerate() {
            let between = match &f.model {
                FactorModel::Between(b) => b,
                FactorModel::PosePrior(_) => {
                    priors += 1;
                    continue;
                }
                FactorModel::PointObservation(_)
                | FactorModel::RangeBearing(_)
                | FactorModel::Bearing(_)
                | FactorModel::LandmarkPrior(_) => {
                    return Err(CertifyError::Landmarks { factor: k })
                }
                FactorModel::Linear(_) => {
                    return Err(CertifyError::Unsupported {
                        factor: k,
                        what: "linear factor",
                    })
                }
            };
            if f.kernel != Kernel::L2 {
                return Err(CertifyError::RobustKernel {
                    factor: k,
                    kernel: f.kernel.name(),
                });
            }
            let (i, j) = between.poses();
            for p in [i, j] {
                if p >= poses {
                    return Err(CertifyError::MissingPose { factor: k, pose: p });
                }
            }
            let (kappa, tau) =
                weighting
                    .weights(&between.noise.information())
                    .ok_or(CertifyError::NonFinite {
                        what: "an edge's weight",
                    })?;
            let r = between.delta.rotation();
            edges.push(Edge {
                i,
                j,
                rotation: [r.cos(), r.sin()],
                translation: between.delta.translation(),
                kappa,
                tau,
            });
        }
        if priors > 1 {
            return Err(CertifyError::Priors { count: priors });
        }
        if edges.is_empty() {
            return Err(CertifyError::NoEdges);
        }
        let problem = ChordalProblem {
            poses,
            edges,
            weighting,
        };
        problem.check_connected()?;
        Ok(problem)
    }

    fn check_connected(&self) -> Result<(), CertifyError> {
        let mut parent: Vec<usize> = (0..self.poses).collect();
        fn find(parent: &mut [usize], mut a: usize) -> usize {
            while parent[a] != a {
                parent[a] = parent[parent[a]];
                a = parent[a];
            }
            a
        }
        for e in &self.edges {
            let (a, b) = (find(&mut parent, e.i), find(&mut parent, e.j));
            parent[a] = b;
        }
        let root = find(&mut parent, 0);
        match (0..self.poses).find(|&p| find(&mut parent, p) != root) {
            Some(pose) => Err(CertifyError::Disconnected { pose }),
            None => Ok(()),
        }
    }

    /// `F(x)`.
    pub fn cost(&self, poses: &[Se2]) -> f64 {
        self.edges
            .iter()
            .map(|e| e.cost(&poses[e.i], &poses[e.j]))
            .sum()
    }

    /// The pose pairs the edges join (the pattern of every sparse matrix
    /// here, one 3-scalar block per pose).
    pub(crate) fn pairs(&self) -> impl Iterator<Item = [usize; 2]> + '_ {
        self.edges.iter().map(|e| [e.i, e.j])
    }
}
