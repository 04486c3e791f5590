//! The peer factrs 0.3: our graph as a factrs `Graph` of `SE2` poses and
//! `VectorVar2` landmarks, solved by its `LevenMarquardt` / `GaussNewton`
//! with its sparse Cholesky (faer), single thread.
//!
//! Translation, factor by factor (factrs orders the SE(2) tangent as
//! (θ, x, y), rotation first; ours is (x, y, θ)):
//!
//! | ours | factrs | whitening |
//! |---|---|---|
//! | pose prior `Log(x̄⁻¹ x)` | `PriorResidual` = `Log(x⁻¹ x̄)` = −ours, reordered | `S·P` |
//! | between `Log(z⁻¹ xᵢ⁻¹ xⱼ)` | `BetweenResidual` = `Log(xⱼ⁻¹ xᵢ z)` = −ours, reordered | `S·P` |
//! | range–bearing | [`RangeBearingResidual`] below (factrs has none), autodiff | `S` |
//!
//! `P` permutes (θ, x, y) to (x, y, θ) and `SᵀS = Λ` is our square-root
//! information, so `‖S·P·r_factrs‖ = ‖S·r_ours‖`: the same ½Σ‖r̃‖², up to
//! factrs's own SE(2) Log, which takes its small-angle branch (`V = I`) for
//! every θ < 1e-5 *without* an absolute value, i.e. for every negative θ —
//! its objective differs slightly from ours wherever a residual's angle is
//! negative. [`Outcome::own_cost`] reports factrs's own number beside ours.
//!
//! Its LM's initial damping is fixed at 1e-10 (a private field), so only the
//! stopping rule is shared: relative decrease, iteration cap (factrs counts
//! outer iterations; the solves inside are counted by `CountingSolver`).

use std::fmt;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use factrs::assign_symbols;
use factrs::containers::{FactorBuilder, Graph, Values as FValues};
use factrs::dtype;
use factrs::linalg::{Const, ForwardProp, Matrix, Numeric, VectorX};
use factrs::linear::{CholeskySolver, LinearSolver};
use factrs::noise::GaussianNoise;
use factrs::optimizers::{
    BaseOptParams, GaussNewton, LevenMarquardt, LevenParams, OptError, Optimizer,
};
use factrs::residuals::{BetweenResidual, PriorResidual, Residual2};
use factrs::variables::{VectorVar2, SE2};
use faer_peers::sparse::SparseColMatRef;
use faer_peers::{Mat, MatRef};
use springs_solver::{FactorModel, Se2, Values};

use super::{Method, Outcome, PeerError, Prepared, Rule};
use crate::problems::Problem;

assign_symbols!(X: SE2; L: VectorVar2);

const NAME: &str = "factrs";

/// Range and bearing of a landmark from a pose, `(‖d‖ − ρ, wrap(∠d − β))`
/// with `d = x⁻¹·m`: our range–bearing model written for factrs's dual
/// numbers (the wrap as `atan2(sin, cos)`, smooth for autodiff).
#[derive(Clone, Debug)]
pub struct RangeBearingResidual {
    range: dtype,
    bearing: dtype,
}

#[factrs::mark]
impl Residual2 for RangeBearingResidual {
    type Differ = ForwardProp<Const<5>>;
    type V1 = SE2;
    type V2 = VectorVar2;
    type DimIn = Const<5>;
    type DimOut = Const<2>;

    fn residual2<T: Numeric>(&self, x: SE2<T>, m: VectorVar2<T>) -> VectorX<T> {
        let (s, c) = (x.theta().sin(), x.theta().cos());
        let (px, py) = (m.0[0] - x.x(), m.0[1] - x.y());
        let (dx, dy) = (c * px + s * py, -s * px + c * py);
        let range = (dx * dx + dy * dy).sqrt();
        let e = dy.atan2(dx) - T::from(self.bearing);
        VectorX::from_vec(vec![range - T::from(self.range), e.sin().atan2(e.cos())])
    }
}

impl fmt::Display for RangeBearingResidual {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "RangeBearing({}, {})", self.range, self.bearing)
    }
}

/// factrs's own sparse Cholesky, counting the linear solves.
struct CountingSolver {
    inner: CholeskySolver,
    solves: Arc<AtomicUsize>,
}

impl LinearSolver for CountingSolver {
    fn solve_symmetric(
        &mut self,
        a: SparseColMatRef<usize, dtype>,
        b: MatRef<dtype>,
    ) -> Mat<dtype> {
        self.solves.fetch_add(1, Ordering::Relaxed);
        self.inner.solve_symmetric(a, b)
    }

    fn solve_lst_sq(&mut self, a: SparseColMatRef<usize, dtype>, b: MatRef<dtype>) -> Mat<dtype> {
        self.solves.fetch_add(1, Ordering::Relaxed);
        self.inner.solve_lst_sq(a, b)
    }
}

fn se2(p: &Se2) -> SE2 {
    SE2::new(p.theta(), p.x(), p.y())
}

/// Our `S` (residual order x, y, θ) times the permutation from factrs's
/// (θ, x, y).
fn pose_sqrt_inf(s: &nalgebra::Matrix3<f64>) -> Matrix<3, 3> {
    const FROM: [usize; 3] = [1, 2, 0];
    Matrix::<3, 3>::from_fn(|i, j| s[(i, FROM.iter().position(|&k| k == j).unwrap_or(0))])
}

/// Our problem, translated once.
pub struct Factrs<'p> {
    problem: &'p Problem,
    graph: Graph,
    initial: FValues,
    spare: Option<Graph>,
}

impl<'p> Factrs<'p> {
    pub fn new(problem: &'p Problem) -> Result<Self, PeerError> {
        let mut graph = Graph::with_capacity(problem.graph.len());
        for (k, f) in problem.graph.factors().iter().enumerate() {
            let factor = match &f.model {
                FactorModel::PosePrior(p) => {
                    let noise = GaussianNoise::from_matrix_sqrt_inf(pose_sqrt_inf(
                        p.noise.sqrt_information(),
                    ));
                    FactorBuilder::new1(PriorResidual::new(se2(&p.mean)), X(p.pose() as u32))
                        .noise(noise)
                        .build()
                }
                FactorModel::Between(b) => {
                    let (i, j) = b.poses();
                    let noise = GaussianNoise::from_matrix_sqrt_inf(pose_sqrt_inf(
                        b.noise.sqrt_information(),
                    ));
                    FactorBuilder::new2(
                        BetweenResidual::new(se2(&b.delta)),
                        X(i as u32),
                        X(j as u32),
                    )
                    .noise(noise)
                    .build()
                }
                FactorModel::RangeBearing(rb) => {
                    let (p, l) = rb.ends();
                    let s = rb.noise.sqrt_information();
                    let noise =
                        GaussianNoise::from_matrix_sqrt_inf(Matrix::<2, 2>::from_fn(|i, j| {
                            s[(i, j)]
                        }));
                    FactorBuilder::new2(
                        RangeBearingResidual {
                            range: rb.range,
                            bearing: rb.bearing,
                        },
                        X(p as u32),
                        L(l as u32),
                    )
                    .noise(noise)
                    .build()
                }
                _ => {
                    return Err(PeerError::Unsupported {
                        solver: NAME,
                        factor: format!("#{k} ({:?})", f.keys()),
                    })
                }
            };
            graph.add_factor(factor);
        }
        let mut initial = FValues::new();
        for (i, p) in problem.initial.poses.iter().enumerate() {
            initial.insert(X(i as u32), se2(p));
        }
        for (j, m) in problem.initial.landmarks.iter().enumerate() {
            initial.insert(L(j as u32), VectorVar2::new(m.x, m.y));
        }
        Ok(Factrs {
            problem,
            graph,
            initial,
            spare: None,
        })
    }

    fn back(&self, v: &FValues) -> Result<Values, PeerError> {
        let missing = |what: String| PeerError::Failed {
            solver: NAME,
            message: format!("{what} is missing from the result"),
        };
        let mut out = self.problem.initial.clone();
        for (i, p) in out.poses.iter_mut().enumerate() {
            let x: &SE2 = v.get(X(i as u32)).ok_or_else(|| missing(format!("x{i}")))?;
            *p = Se2::new(x.x(), x.y(), x.theta());
        }
        for (j, m) in out.landmarks.iter_mut().enumerate() {
            let l: &VectorVar2 = v.get(L(j as u32)).ok_or_else(|| missing(format!("l{j}")))?;
            *m = nalgebra::Vector2::new(l.0[0], l.0[1]);
        }
        Ok(out)
    }
}

fn base(rule: &Rule) -> BaseOptParams {
    BaseOptParams {
        max_iterations: rule.max_iterations,
        error_tol_relative: rule.relative_tolerance,
        // Off: our rule has no absolute-decrease or absolute-cost stop.
        error_tol_absolute: -1.0,
        error_tol: 0.0,
    }
}

fn run<O: Optimizer>(mut opt: O, initial: FValues) -> Result<(FValues, f64), PeerError> {
    let result = match opt.optimize(initial) {
        Ok(v) | Err(OptError::MaxIterations(v)) => v,
        Err(e) => {
            return Err(PeerError::Failed {
                solver: NAME,
                message: format!("{e:?}"),
            })
        }
    };
    let own = opt.error(&result);
    Ok((result, own))
}

impl Prepared for Factrs<'_> {
    fn name(&self) -> &'static str {
        NAME
    }

    fn reset(&mut self) {
        if self.spare.is_none() {
            self.spare = Some(self.graph.clone());
        }
    }

    fn solve(&mut self, method: Method, rule: &Rule) -> Result<Outcome, PeerError> {
        let graph = self.spare.take().unwrap_or_else(|| self.graph.clone());
        let solves = Arc::new(AtomicUsize::new(0));
        let solver = CountingSolver {
            inner: CholeskySolver::default(),
            solves: Arc::clone(&solves),
        };
        let (v, own) = match method {
            Method::LevenbergMarquardt => {
                let params = LevenParams {
                    base: base(rule),
                    ..LevenParams::default()
                };
                let mut opt = LevenMarquardt::new(params, graph);
                opt.set_solver(solver);
                run(opt, self.initial.clone())?
            }
            Method::GaussNewton => {
                let mut opt = GaussNewton::new(base(rule), graph);
                opt.set_solver(solver);
                run(opt, self.initial.clone())?
            }
        };
        Ok(Outcome {
            iterations: solves.load(Ordering::Relaxed),
            values: self.back(&v)?,
            own_cost: Some(own),
        })
    }
}
