//! The peer tiny-solver 0.18: our graph as its `Problem`, solved by its
//! `LevenbergMarquardtOptimizer` / `GaussNewtonOptimizer` (sparse Cholesky
//! through faer), single thread.
//!
//! Its `read_g2o` drops the files' information matrices and wraps every
//! edge in Huber(1), and its `BetweenFactorSE2` is not the Log residual, so
//! the problem is built here instead, one [`Whitened`] residual block per
//! factor: our residual (`Log(z⁻¹ xᵢ⁻¹ xⱼ)`, `Log(x̄⁻¹ x)`, range–bearing)
//! written generically over its autodiff scalar, times our `S`, no loss
//! function. tiny-solver has no SE(2) manifold: a pose is the vector
//! (x, y, θ) and a step is added to it, so its iterates differ from ours
//! (which retract on SE(2)) while the objective is the same function.
//!
//! Its cost is Σ‖r̃‖² (no ½); the relative-decrease test is unaffected.
//! λ₀ is set through its initial trust-region radius (`u = 1/radius`), and
//! it damps a Jacobi-scaled system, so equal λ₀ is not equal damping.
//! Threads: its `Problem` evaluates residual blocks with rayon, so the
//! bench builds rayon's global pool with one thread before anything runs.

use std::any::TypeId;
use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use springs_solver::{FactorModel, Se2, Values};
use tiny_solver::factors::Factor;
use tiny_solver::na::{DVector, RealField};
use tiny_solver::optimizer::Optimizer;
use tiny_solver::{GaussNewtonOptimizer, LevenbergMarquardtOptimizer, OptimizerOptions};

use super::{Method, Outcome, PeerError, Prepared, Rule};
use crate::problems::Problem;

const NAME: &str = "tiny-solver";

/// The measurement model of one residual block.
#[derive(Clone, Debug)]
enum Model {
    /// `Log(x̄⁻¹ x)`, mean (x, y, θ).
    PosePrior([f64; 3]),
    /// `Log(z⁻¹ xᵢ⁻¹ xⱼ)`, z = (x, y, θ).
    Between([f64; 3]),
    /// `(‖d‖ − ρ, wrap(∠d − β))`, `d = x⁻¹·m`.
    RangeBearing { range: f64, bearing: f64 },
}

/// One whitened residual block: `S · r(params)`.
#[derive(Clone, Debug)]
pub struct Whitened {
    model: Model,
    /// Row-major `S`, n × n.
    sqrt_inf: Vec<f64>,
    /// Counts the Jacobian evaluations (one block per graph carries it).
    jacobians: Option<Arc<AtomicUsize>>,
}

fn c<T: RealField>(v: f64) -> T {
    T::from_subset(&v)
}

/// `Log` of the relative pose (t, φ) in (x, y, θ) order.
fn se2_log<T: RealField>(tx: T, ty: T, phi: T) -> [T; 3] {
    let th = phi.clone().sin().atan2(phi.cos());
    let half = th.clone() * c::<T>(0.5);
    // a = (θ/2)·cot(θ/2), by its series where the quotient loses digits.
    let a = if th.clone().abs() < c(1e-4) {
        T::one() - th.clone() * th.clone() / c(12.0)
    } else {
        half.clone() * th.clone().sin() / (T::one() - th.clone().cos())
    };
    [
        a.clone() * tx.clone() + half.clone() * ty.clone(),
        -half * tx + a * ty,
        th,
    ]
}

/// `a⁻¹ ∘ b` for poses as (x, y, θ).
fn between<T: RealField>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    let (s, co) = (a[2].clone().sin(), a[2].clone().cos());
    let (dx, dy) = (b[0].clone() - a[0].clone(), b[1].clone() - a[1].clone());
    [
        co.clone() * dx.clone() + s.clone() * dy.clone(),
        -s * dx + co * dy,
        b[2].clone() - a[2].clone(),
    ]
}

fn pose<T: RealField>(v: &DVector<T>) -> [T; 3] {
    [v[0].clone(), v[1].clone(), v[2].clone()]
}

fn constant<T: RealField>(p: [f64; 3]) -> [T; 3] {
    [c(p[0]), c(p[1]), c(p[2])]
}

impl Whitened {
    fn raw<T: RealField>(&self, params: &[DVector<T>]) -> Vec<T> {
        match &self.model {
            Model::PosePrior(mean) => {
                let [x, y, t] = between(constant(*mean), pose(&params[0]));
                se2_log(x, y, t).to_vec()
            }
            Model::Between(z) => {
                let rel = between(pose(&params[0]), pose(&params[1]));
                let [x, y, t] = between(constant(*z), rel);
                se2_log(x, y, t).to_vec()
            }
            Model::RangeBearing { range, bearing } => {
                let x = pose(&params[0]);
                let m = &params[1];
                let (s, co) = (x[2].clone().sin(), x[2].clone().cos());
                let (px, py) = (m[0].clone() - x[0].clone(), m[1].clone() - x[1].clone());
                let dx = co.clone() * px.clone() + s.clone() * py.clone();
                let dy = -s * px + co * py;
                let rho = (dx.clone() * dx.clone() + dy.clone() * dy.clone()).sqrt();
                let e = dy.atan2(dx) - c(*bearing);
                vec![rho - c(*range), e.clone().sin().atan2(e.cos())]
            }
        }
    }
}

impl<T: RealField> Factor<T> for Whitened {
    fn residual_func(&self, params: &[DVector<T>]) -> DVector<T> {
        if let Some(n) = &self.jacobians {
            if TypeId::of::<T>() != TypeId::of::<f64>() {
                n.fetch_add(1, Ordering::Relaxed);
            }
        }
        let r = self.raw(params);
        let n = r.len();
        DVector::from_fn(n, |i, _| {
            (0..n).fold(T::zero(), |acc, j| {
                acc + c::<T>(self.sqrt_inf[i * n + j]) * r[j].clone()
            })
        })
    }
}

fn flat<const N: usize>(s: &nalgebra::SMatrix<f64, N, N>) -> Vec<f64> {
    (0..N * N).map(|k| s[(k / N, k % N)]).collect()
}

fn pose_name(i: usize) -> String {
    format!("x{i}")
}

fn landmark_name(j: usize) -> String {
    format!("l{j}")
}

/// Our problem, translated once.
pub struct TinySolver<'p> {
    problem: &'p Problem,
    tiny: tiny_solver::Problem,
    initial: HashMap<String, DVector<f64>>,
    jacobians: Arc<AtomicUsize>,
}

impl<'p> TinySolver<'p> {
    pub fn new(problem: &'p Problem) -> Result<Self, PeerError> {
        let jacobians = Arc::new(AtomicUsize::new(0));
        let mut tiny = tiny_solver::Problem::new();
        for (k, f) in problem.graph.factors().iter().enumerate() {
            let counter = (k == 0).then(|| Arc::clone(&jacobians));
            let (model, sqrt_inf, keys) = match &f.model {
                FactorModel::PosePrior(p) => (
                    Model::PosePrior([p.mean.x(), p.mean.y(), p.mean.theta()]),
                    flat(p.noise.sqrt_information()),
                    vec![pose_name(p.pose())],
                ),
                FactorModel::Between(b) => {
                    let (i, j) = b.poses();
                    (
                        Model::Between([b.delta.x(), b.delta.y(), b.delta.theta()]),
                        flat(b.noise.sqrt_information()),
                        vec![pose_name(i), pose_name(j)],
                    )
                }
                FactorModel::RangeBearing(rb) => {
                    let (p, l) = rb.ends();
                    (
                        Model::RangeBearing {
                            range: rb.range,
                            bearing: rb.bearing,
                        },
                        flat(rb.noise.sqrt_information()),
                        vec![pose_name(p), landmark_name(l)],
                    )
                }
                _ => {
                    return Err(PeerError::Unsupported {
                        solver: NAME,
                        factor: format!("#{k} ({:?})", f.keys()),
                    })
                }
            };
            let dim = f.dim();
            let names: Vec<&str> = keys.iter().map(String::as_str).collect();
            let block = Whitened {
                model,
                sqrt_inf,
                jacobians: counter,
            };
            tiny.add_residual_block(dim, &names, Box::new(block), None);
        }
        let mut initial = HashMap::new();
        for (i, p) in problem.initial.poses.iter().enumerate() {
            initial.insert(
                pose_name(i),
                DVector::from_vec(vec![p.x(), p.y(), p.theta()]),
            );
        }
        for (j, m) in problem.initial.landmarks.iter().enumerate() {
            initial.insert(landmark_name(j), DVector::from_vec(vec![m.x, m.y]));
        }
        Ok(TinySolver {
            problem,
            tiny,
            initial,
            jacobians,
        })
    }

    fn back(&self, v: &HashMap<String, DVector<f64>>) -> Result<Values, PeerError> {
        let get = |name: String, len: usize| {
            v.get(&name)
                .filter(|d| d.len() == len)
                .ok_or_else(|| PeerError::Failed {
                    solver: NAME,
                    message: format!("{name} is missing from the result"),
                })
        };
        let mut out = self.problem.initial.clone();
        for (i, p) in out.poses.iter_mut().enumerate() {
            let d = get(pose_name(i), 3)?;
            *p = Se2::new(d[0], d[1], d[2]);
        }
        for (j, m) in out.landmarks.iter_mut().enumerate() {
            let d = get(landmark_name(j), 2)?;
            *m = nalgebra::Vector2::new(d[0], d[1]);
        }
        Ok(out)
    }
}

impl Prepared for TinySolver<'_> {
    fn name(&self) -> &'static str {
        NAME
    }

    fn solve(&mut self, method: Method, rule: &Rule) -> Result<Outcome, PeerError> {
        let options = OptimizerOptions {
            max_iteration: rule.max_iterations,
            // Off: our rule has no absolute-decrease or absolute-cost stop.
            min_abs_error_decrease_threshold: 0.0,
            min_rel_error_decrease_threshold: rule.relative_tolerance,
            min_error_threshold: 0.0,
            ..OptimizerOptions::default()
        };
        self.jacobians.store(0, Ordering::Relaxed);
        let result =
            match method {
                Method::LevenbergMarquardt => {
                    LevenbergMarquardtOptimizer::new(1e-6, 1e32, 1.0 / rule.lambda_initial)
                        .optimize(&self.tiny, &self.initial, Some(options))
                }
                Method::GaussNewton => {
                    GaussNewtonOptimizer::new().optimize(&self.tiny, &self.initial, Some(options))
                }
            }
            .ok_or(PeerError::Failed {
                solver: NAME,
                message: "the optimizer returned no estimate (NaN cost or failed solve)".into(),
            })?;
        Ok(Outcome {
            iterations: self.jacobians.load(Ordering::Relaxed),
            values: self.back(&result)?,
            own_cost: None,
        })
    }
}
