#![forbid(unsafe_code)]
//! The fuzz targets as plain functions: arbitrary bytes in, nothing out; a
//! panic is a finding. `fuzz_targets/*.rs` hand them to libFuzzer, and
//! `tests/replay.rs` runs the committed corpus and generated inputs through
//! them on stable Rust.
//!
//! * [`g2o_reader`] — the g2o/TORO reader from a stream and from a string
//!   (they must agree), the writers' round trip, the converter, and, for a
//!   small file, one Levenberg–Marquardt solve.
//! * [`solve_bytes`] — a factor graph decoded from the bytes (every factor
//!   kind, any kernel, numbers from ordinary to NaN, information matrices
//!   from any 3×3), then one Levenberg–Marquardt solve.
//!
//! Both are bounded — at most [`MAX_VERTICES`] variables, [`MAX_FACTORS`]
//! factors and [`MAX_TRIALS`] trials — so no input can make a run hang.
//!
//! What a solve must give, whatever the input: an `Err` whose message is
//! not empty, or an estimate that is all finite with a finite cost that no
//! accepted step increased.

use nalgebra::Vector2;
use springs_scenes::g2o;
use springs_solver::factors::{
    Bearing, Between, LandmarkPrior, LinearFactor, PointObservation, PosePrior, RangeBearing,
};
use springs_solver::optimizer::{levenberg_marquardt, LmConfig, Solution};
use springs_solver::{Factor, FactorGraph, Kernel, Noise, Ordering, Se2, SolverError, Values};

/// Largest graph either target solves (poses + landmarks + scalars).
pub const MAX_VERTICES: usize = 64;
/// Most factors either target solves.
pub const MAX_FACTORS: usize = 256;
/// Trial cap of the one solve.
pub const MAX_TRIALS: usize = 12;

/// How far an input got; the replay test checks that inputs reach every
/// stage, not only the first refusal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Outcome {
    /// The reader refused it.
    Unreadable,
    /// The converter refused the file.
    Unconvertible,
    /// Read and converted, but over the size bounds: not solved.
    TooBig,
    /// The solver refused it (a typed error).
    Refused,
    /// Solved: a finite estimate, every accepted step downhill.
    Solved,
}

/// The reader, the round trip, the converter and (small files) a solve.
pub fn g2o_reader(data: &[u8]) -> Outcome {
    let streamed = g2o::read_from(data);
    if let Ok(text) = std::str::from_utf8(data) {
        assert_eq!(streamed, g2o::read(text), "read and read_from disagree");
    }
    let file = match streamed {
        Ok(file) => file,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return Outcome::Unreadable;
        }
    };
    let again = g2o::read(&g2o::write_g2o(&file)).expect("write_g2o's output reads back");
    assert_same_content(&file, &again);
    if let Ok(toro) = g2o::write_toro(&file) {
        let again = g2o::read(&toro).expect("write_toro's output reads back");
        assert_same_content(&file, &again);
    }
    let converted = match g2o::to_factor_graph(&file) {
        Ok(c) => c,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return Outcome::Unconvertible;
        }
    };
    if converted.values.num_variables() > MAX_VERTICES || converted.graph.len() > MAX_FACTORS {
        return Outcome::TooBig;
    }
    match solve_checked(&converted.graph, converted.values) {
        Some(solution) => {
            g2o::write_back(&file, &converted.conversion, &solution.values)
                .expect("an estimate of the converted graph writes back into its file");
            Outcome::Solved
        }
        None => Outcome::Refused,
    }
}

fn assert_same_content(a: &g2o::PoseGraphFile, b: &g2o::PoseGraphFile) {
    assert_eq!(a.poses, b.poses, "poses changed in a round trip");
    assert_eq!(a.points, b.points, "points changed in a round trip");
    assert_eq!(a.edges, b.edges, "edges changed in a round trip");
    assert_eq!(a.fixed, b.fixed, "FIX changed in a round trip");
}

/// A graph decoded from the bytes, then one solve.
pub fn solve_bytes(data: &[u8]) -> Outcome {
    let mut bytes = Bytes(data);
    let (ordering, schur) = match bytes.u8() % 5 {
        0 => (Ordering::Amd, false),
        1 => (Ordering::MinimumDegree, false),
        2 => (Ordering::Chronological, false),
        3 => (Ordering::LandmarksFirst, false),
        _ => (Ordering::Amd, true),
    };
    let (graph, values) = decode_graph(&mut bytes);
    let config = LmConfig {
        ordering,
        schur,
        ..lm_config()
    };
    match solve_checked_with(&graph, values, &config) {
        Some(_) => Outcome::Solved,
        None => Outcome::Refused,
    }
}

fn lm_config() -> LmConfig {
    LmConfig {
        max_iterations: MAX_TRIALS,
        ..LmConfig::default()
    }
}

/// One LM solve of at most [`MAX_TRIALS`] trials, and the invariants every
/// outcome must keep. Returns the solution when there is one.
pub fn solve_checked(graph: &FactorGraph, values: Values) -> Option<Solution> {
    solve_checked_with(graph, values, &lm_config())
}

fn solve_checked_with(graph: &FactorGraph, values: Values, config: &LmConfig) -> Option<Solution> {
    match levenberg_marquardt(graph, values, config) {
        Ok(s) => {
            assert!(
                s.values.all_finite(),
                "a non-finite estimate left the solver"
            );
            let history = s.report.cost_history();
            for pair in history.windows(2) {
                assert!(
                    pair[1] <= pair[0],
                    "an accepted step raised the cost: {} → {}",
                    pair[0],
                    pair[1]
                );
            }
            let cost = s.report.final_cost();
            assert!(cost.is_finite(), "final cost {cost}");
            assert_eq!(
                graph.cost(&s.values),
                cost,
                "reported cost is not the estimate's"
            );
            Some(s)
        }
        Err(e) => {
            assert!(!e.to_string().is_empty());
            if let SolverError::MissingVariable { .. } = e {
                // The decoder only names variables it created.
                panic!("decoded graph names a missing variable: {e}");
            }
            None
        }
    }
}

/// A cursor over the input; reads past the end give zeros, so every input
/// decodes to something.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    fn below(&mut self, n: usize) -> usize {
        usize::from(self.u8()) % n.max(1)
    }

    /// A number: mostly small ones on a grid (what real graphs hold), with
    /// the edge cases — zero, huge, tiny, NaN, ±inf, raw bits — one tag away.
    fn number(&mut self) -> f64 {
        let tag = self.u8();
        match tag {
            0..=199 => (f64::from(self.u8()) - 128.0) / 16.0,
            200..=219 => f64::from(tag - 200) * 0.25,
            220 => 0.0,
            221 => -0.0,
            222 => 1e300,
            223 => -1e300,
            224 => 1e-300,
            225 => f64::NAN,
            226 => f64::INFINITY,
            227 => f64::NEG_INFINITY,
            228 => 1e12,
            229 => 1e-12,
            230 => std::f64::consts::PI,
            231 => -std::f64::consts::PI,
            232 => f64::MIN_POSITIVE,
            233 => f64::MAX,
            _ => {
                let mut b = [0u8; 8];
                for x in &mut b {
                    *x = self.u8();
                }
                f64::from_le_bytes(b)
            }
        }
    }

    /// A σ: mostly sensible, sometimes zero, negative or not finite.
    fn sigma(&mut self) -> f64 {
        match self.u8() {
            0..=239 => 10f64.powf(f64::from(self.u8()) / 16.0 - 8.0),
            _ => self.number(),
        }
    }

    fn noise<const N: usize>(&mut self) -> Option<Noise<N>> {
        let result = match self.u8() % 4 {
            0 | 1 => Noise::from_sigmas(std::array::from_fn(|_| self.sigma())),
            2 => {
                let mut m = nalgebra::SMatrix::<f64, N, N>::zeros();
                for r in 0..N {
                    for c in r..N {
                        let v = self.number();
                        m[(r, c)] = v;
                        m[(c, r)] = v;
                    }
                }
                Noise::from_information(m)
            }
            _ => {
                let m = nalgebra::SMatrix::<f64, N, N>::from_fn(|_, _| self.number());
                Noise::from_information(m)
            }
        };
        result.ok()
    }

    fn kernel(&mut self) -> Kernel {
        let name = ["l2", "huber", "cauchy", "gm", "dcs", "tls"][self.below(6)];
        let param = match self.u8() {
            0..=239 => f64::from(self.u8()) / 32.0,
            _ => self.number(),
        };
        Kernel::from_name(name, param).unwrap_or_default()
    }
}

fn decode_graph(b: &mut Bytes) -> (FactorGraph, Values) {
    let header = b.u8();
    let poses = usize::from(header % 9);
    let landmarks = usize::from((header / 9) % 5);
    let scalars = usize::from((header / 45) % 4);
    let mut values = Values::new();
    for _ in 0..poses {
        values
            .poses
            .push(Se2::new(b.number(), b.number(), b.number()));
    }
    for _ in 0..landmarks {
        values.landmarks.push(Vector2::new(b.number(), b.number()));
    }
    values.scalars = (0..scalars).map(|_| b.number()).collect();

    let mut graph = FactorGraph::new();
    while !b.is_empty() && graph.len() < MAX_FACTORS {
        if let Some(f) = decode_factor(b, poses, landmarks, scalars) {
            let kernel = if b.u8() < 200 { Kernel::L2 } else { b.kernel() };
            graph.add(f.with_kernel(kernel));
        }
    }
    (graph, values)
}

fn decode_factor(b: &mut Bytes, poses: usize, landmarks: usize, scalars: usize) -> Option<Factor> {
    let kind = b.below(7);
    let p = b.below(poses);
    let q = b.below(poses);
    let l = b.below(landmarks);
    let s = b.below(scalars);
    let t = b.below(scalars);
    let has_pose = poses > 0;
    let has_landmark = landmarks > 0 && has_pose;
    let f: Factor = match kind {
        0 if has_pose => {
            let mean = [b.number(), b.number(), b.number()];
            PosePrior::new(p, mean, b.noise()?).ok()?.into()
        }
        1 if has_pose => {
            let z = [b.number(), b.number(), b.number()];
            Between::new(p, q, z, b.noise()?).ok()?.into()
        }
        2 if has_landmark => {
            let (r, theta) = (b.number(), b.number());
            RangeBearing::new(p, l, r, theta, b.noise()?).ok()?.into()
        }
        3 if has_landmark => Bearing::new(p, l, b.number(), b.noise()?).ok()?.into(),
        4 if has_landmark => {
            let z = [b.number(), b.number()];
            PointObservation::new(p, l, z, b.noise()?).ok()?.into()
        }
        5 if landmarks > 0 => {
            let mean = [b.number(), b.number()];
            LandmarkPrior::new(l, mean, b.noise()?).ok()?.into()
        }
        6 if scalars > 0 => {
            let two = b.u8() % 2 == 1 && s != t;
            let (vars, coeffs) = if two {
                (vec![s, t], vec![b.number(), b.number()])
            } else {
                (vec![s], vec![b.number()])
            };
            LinearFactor::new(&vars, &coeffs, b.number(), b.number())
                .ok()?
                .into()
        }
        _ => {
            // A kind the graph has no variables for: consume a byte so the
            // loop always moves on.
            b.u8();
            return None;
        }
    };
    Some(f)
}
