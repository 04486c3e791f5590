//! The chordal objective of a pose graph:
//! `F(x) = Σ κ ‖Rⱼ − Rᵢ R̃ᵢⱼ‖²_F + τ ‖tⱼ − tᵢ − Rᵢ t̃ᵢⱼ‖²` (SE-Sync's
//! convention: no ½).
//!
//! **Landmarks** (CPL-SLAM's observation, in real form): a sighting of
//! landmark ℓ from pose i at the point z in the pose's frame has the chordal
//! term `τ ‖ℓ − tᵢ − Rᵢ z‖²`, linear in X and ℓ; ℓ is unconstrained, so it
//! can be minimised out exactly. With `uᵢ = tᵢ + Rᵢ zᵢ` over ℓ's sightings
//! and `T = Σ τᵢ`, `min_ℓ Σ τᵢ ‖ℓ − uᵢ‖² = Σ_{p<q} (τ_p τ_q / T) ‖u_q − u_p‖²`
//! (the weighted variance as pairwise differences), so each pair of
//! sightings becomes a translation-only edge `τ ‖tⱼ + Rⱼ b − tᵢ − Rᵢ a‖²`
//! (κ = 0, a = z_p, b = z_q) and the problem, its multipliers and its
//! certificate stay over poses only. Two sightings from one pose give the
//! constant `τ ‖b − a‖²` ([`ChordalProblem::constant`]).

use nalgebra::{Matrix2, Vector2};

use super::{CertifyError, Weighting};
use crate::factors::FactorModel;
use crate::geometry::{sin_cos, Se2};
use crate::graph::FactorGraph;
use crate::kernels::Kernel;

/// One relative-pose measurement `z = (R̃, t̃)` of pose j in pose i's
/// frame; or (κ = 0) a pair of sightings of one landmark, whose translation
/// residual `tⱼ + Rⱼ b − tᵢ − Rᵢ t̃` has the lever `b` on pose j too.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub i: usize,
    pub j: usize,
    /// `R̃` as (cos, sin).
    pub rotation: [f64; 2],
    pub translation: Vector2<f64>,
    /// `b`: zero for a relative-pose measurement.
    pub offset: Vector2<f64>,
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
        let (p, q) = (self.offset.x, self.offset.y);
        let ex = xj.x() + (cj * p - sj * q) - xi.x() - (ci * a - si * b);
        let ey = xj.y() + (sj * p + cj * q) - xi.y() - (si * a + ci * b);
        self.kappa * rot + self.tau * (ex * ex + ey * ey)
    }
}

/// A pose graph's chordal objective: `n` poses and the weighted edges.
#[derive(Clone, Debug, PartialEq)]
pub struct ChordalProblem {
    pub poses: usize,
    pub edges: Vec<Edge>,
    /// The part of F no pose moves (pairs of sightings from one pose).
    pub constant: f64,
    pub weighting: Weighting,
}

/// The pairs of sightings one landmark may give before the elimination is
/// refused (it grows with the square of the sightings per landmark).
pub const MAX_SIGHTING_PAIRS: usize = 4_000_000;

/// One sighting: the point `z` in pose `pose`'s frame, weight τ.
struct Sighting {
    pose: usize,
    point: Vector2<f64>,
    tau: f64,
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
        let mut sightings: Vec<Vec<Sighting>> = Vec::new();
        let mut priors = 0;
        for (k, f) in graph.factors().iter().enumerate() {
            if matches!(f.model, FactorModel::PosePrior(_)) {
                priors += 1;
                continue;
            }
            if f.kernel != Kernel::L2 {
                return Err(CertifyError::RobustKernel {
                    factor: k,
                    kernel: f.kernel.name(),
                });
            }
            let weight_error = CertifyError::NonFinite {
                what: "a factor's weight",
            };
            let (pose, landmark, point, tau) = match &f.model {
                FactorModel::Between(between) => {
                    let (i, j) = between.poses();
                    check_pose(k, i, poses)?;
                    check_pose(k, j, poses)?;
                    let (kappa, tau) = weighting
                        .weights(&between.noise.information())
                        .ok_or(weight_error)?;
                    let r = between.delta.rotation();
                    edges.push(Edge {
                        i,
                        j,
                        rotation: [r.cos(), r.sin()],
                        translation: between.delta.translation(),
                        offset: Vector2::zeros(),
                        kappa,
                        tau,
                    });
                    continue;
                }
                FactorModel::PointObservation(o) => {
                    let (p, l) = (o.keys()[0].index(), o.keys()[1].index());
                    let tau = weighting
                        .point_weight(&o.noise.information())
                        .ok_or(weight_error)?;
                    (p, l, o.point, tau)
                }
                FactorModel::RangeBearing(o) => {
                    let (p, l) = o.ends();
                    let tau = weighting
                        .range_bearing_weight(o.range, &o.noise.information())
                        .ok_or(weight_error)?;
                    // libm's sin and cos: the same bits natively and in wasm.
                    let (sin, cos) = sin_cos(o.bearing);
                    let point = Vector2::new(cos, sin) * o.range;
                    (p, l, point, tau)
                }
                FactorModel::Bearing(_) => {
                    return Err(CertifyError::Unsupported {
                        factor: k,
                        what: "bearing-only sighting (no range, so no point in the pose's frame)",
                    })
                }
                FactorModel::LandmarkPrior(_) => {
                    return Err(CertifyError::Unsupported {
                        factor: k,
                        what: "landmark prior",
                    })
                }
                FactorModel::Linear(_) => {
                    return Err(CertifyError::Unsupported {
                        factor: k,
                        what: "linear factor",
                    })
                }
                FactorModel::PosePrior(_) => continue, // counted above
            };
            check_pose(k, pose, poses)?;
            if sightings.len() <= landmark {
                sightings.resize_with(landmark + 1, Vec::new);
            }
            sightings[landmark].push(Sighting { pose, point, tau });
        }
        let pairs: usize = sightings
            .iter()
            .map(|s| s.len() * s.len().saturating_sub(1) / 2)
            .sum();
        if pairs > MAX_SIGHTING_PAIRS {
            return Err(CertifyError::TooManySightings { pairs });
        }
        let mut constant = 0.0;
        for seen in &sightings {
            let total: f64 = seen.iter().map(|s| s.tau).sum();
            for (n, p) in seen.iter().enumerate() {
                for q in &seen[n + 1..] {
                    let tau = p.tau * q.tau / total;
                    if p.pose == q.pose {
                        constant += tau * (q.point - p.point).norm_squared();
                        continue;
                    }
                    edges.push(Edge {
                        i: p.pose,
                        j: q.pose,
                        rotation: [1.0, 0.0],
                        translation: p.point,
                        offset: q.point,
                        kappa: 0.0,
                        tau,
                    });
                }
            }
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
            constant,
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
        self.constant
            + self
                .edges
                .iter()
                .map(|e| e.cost(&poses[e.i], &poses[e.j]))
                .sum::<f64>()
    }

    /// The pose pairs the edges join (the pattern of every sparse matrix
    /// here, one 3-scalar block per pose).
    pub(crate) fn pairs(&self) -> impl Iterator<Item = [usize; 2]> + '_ {
        self.edges.iter().map(|e| [e.i, e.j])
    }
}

fn check_pose(factor: usize, pose: usize, poses: usize) -> Result<(), CertifyError> {
    if pose < poses {
        Ok(())
    } else {
        Err(CertifyError::MissingPose { factor, pose })
    }
}
