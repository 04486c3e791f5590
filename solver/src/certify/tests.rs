//! The lower-bound weighting on random edges, and the sparse certificate
//! against a dense eigenvalue computation on small graphs.

use nalgebra::{DMatrix, Matrix3};

use super::{certify, multipliers, ChordalProblem, Weighting};
use crate::factors::{Between, PosePrior};
use crate::{FactorGraph, Noise, Se2, Values};

struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
}

/// A random SPD information matrix with correlations and spread scales.
fn information(rng: &mut Rng) -> Matrix3<f64> {
    let a = Matrix3::from_fn(|_, _| rng.range(-1.0, 1.0));
    let scale = Matrix3::from_diagonal(&nalgebra::Vector3::new(
        rng.range(0.5, 30.0),
        rng.range(0.5, 30.0),
        rng.range(0.5, 100.0),
    ));
    scale * (a * a.transpose() + Matrix3::identity() * 0.05) * scale
}

#[test]
fn the_bound_weighting_keeps_every_chordal_term_below_the_geodesic_one() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for _ in 0..5000 {
        let info = information(&mut rng);
        let noise = Noise::from_information(info).unwrap();
        let z = [
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(-3.2, 3.2),
        ];
        let mut g = FactorGraph::new();
        g.add(Between::new(0, 1, z, noise).unwrap());
        // Errors from tiny to ±π.
        let spread = [1e-3, 0.1, 1.0, 10.0][(rng.uniform() * 4.0) as usize];
        let poses = vec![
            Se2::new(
                rng.range(-5.0, 5.0),
                rng.range(-5.0, 5.0),
                rng.range(-3.2, 3.2),
            ),
            Se2::new(
                rng.range(-spread, spread),
                rng.range(-spread, spread),
                rng.range(-3.2, 3.2),
            ),
        ];
        let values = Values {
            poses,
            ..Values::default()
        };
        let geodesic = g.cost(&values);
        let chordal = ChordalProblem::from_graph(&g, 2, Weighting::Bound)
            .unwrap()
            .cost(&values.poses);
        assert!(
            chordal <= geodesic * (1.0 + 1e-12) + 1e-15,
            "chordal {chordal} > geodesic {geodesic} for Ω = {info}"
        );
    }
}

/// A noisy loop with chords, solved by refinement from the truth.
fn small_graph(seed: u64, n: usize, noise_level: f64) -> (FactorGraph, Values) {
    let mut rng = Rng(seed);
    let truth: Vec<Se2> = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            Se2::new(
                3.0 * a.cos(),
                3.0 * a.sin(),
                a + std::f64::consts::FRAC_PI_2,
            )
        })
        .collect();
    let noise = Noise::from_sigmas([0.1, 0.1, 0.05]).unwrap();
    let mut g = FactorGraph::new();
    g.add(PosePrior::new(0, [truth[0].x(), truth[0].y(), truth[0].theta()], noise).unwrap());
    let mut add = |i: usize, j: usize, rng: &mut Rng| {
        use crate::geometry::LieGroup;
        let d = truth[i].inverse().compose(&truth[j]);
        let z = [
            d.x() + noise_level * rng.range(-1.0, 1.0),
            d.y() + noise_level * rng.range(-1.0, 1.0),
            d.theta() + noise_level * rng.range(-1.0, 1.0),
        ];
        g.add(Between::new(i, j, z, noise).unwrap());
    };
    for i in 0..n {
        add(i, (i + 1) % n, &mut rng);
    }
    for i in (0..n).step_by(3) {
        add(i, (i + n / 2) % n, &mut rng);
    }
    (
        g,
        Values {
            poses: truth,
            ..Values::default()
        },
    )
}

/// `λ_min(Q − Λ)` by dense linear algebra: Q is S's Schur complement on the
/// rotations with the translations (anchored at pose 0) eliminated.
fn dense_min_eigenvalue(problem: &ChordalProblem, poses: &[Se2]) -> f64 {
    let n = problem.poses;
    let (lambda, _) = multipliers(problem, poses);
    let mut s = DMatrix::zeros(3 * n, 3 * n);
    for e in &problem.edges {
        let rt = e.rotation_matrix();
        let idx = [
            3 * e.i,
            3 * e.i + 1,
            3 * e.i + 2,
            3 * e.j,
            3 * e.j + 1,
            3 * e.j + 2,
        ];
        // Build A (6×2) and a (6) as in the module doc, then add κAAᵀ + τaaᵀ.
        let mut a_r = DMatrix::zeros(6, 2);
        for p in 0..2 {
            for q in 0..2 {
                a_r[(1 + p, q)] = -rt[(p, q)];
            }
            a_r[(4 + p, p)] = 1.0;
        }
        let a_t = nalgebra::DVector::from_vec(vec![
            -1.0,
            -e.translation.x,
            -e.translation.y,
            1.0,
            e.offset.x,
            e.offset.y,
        ]);
        let local = &a_r * a_r.transpose() * e.kappa + &a_t * a_t.transpose() * e.tau;
        for r in 0..6 {
            for c in 0..6 {
                s[(idx[r], idx[c])] += local[(r, c)];
            }
        }
    }
    for (p, l) in lambda.iter().enumerate() {
        for r in 0..2 {
            for c in 0..2 {
                s[(3 * p + 1 + r, 3 * p + 1 + c)] -= l[(r, c)];
            }
        }
    }
    let t: Vec<usize> = (1..n).map(|p| 3 * p).collect();
    let rot: Vec<usize> = (0..n).flat_map(|p| [3 * p + 1, 3 * p + 2]).collect();
    let pick = |rows: &[usize], cols: &[usize]| -> DMatrix<f64> {
        DMatrix::from_fn(rows.len(), cols.len(), |r, c| s[(rows[r], cols[c])])
    };
    let (stt, str_, srr) = (pick(&t, &t), pick(&t, &rot), pick(&rot, &rot));
    let q: DMatrix<f64> = srr - str_.transpose() * stt.cholesky().unwrap().solve(&str_);
    q.symmetric_eigenvalues().min()
}

#[test]
fn the_sparse_verdict_agrees_with_dense_eigenvalues() {
    for (seed, level) in [
        (1u64, 0.05),
        (2, 0.2),
        (3, 0.5),
        (4, 1.5),
        (5, 2.5),
        (6, 3.0),
    ] {
        let (g, values) = small_graph(seed, 12, level);
        let (gl, vl) = small_landmark_graph(seed, 12, level);
        for ((g, values), weighting) in [(&g, &values), (&gl, &vl)]
            .into_iter()
            .flat_map(|c| [(c, Weighting::SeSync), (c, Weighting::Bound)])
        {
            let (g, values) = (g, values);
            let c = certify(g, values, weighting).unwrap();
            let problem = ChordalProblem::from_graph(g, 12, weighting).unwrap();
            let dense = dense_min_eigenvalue(&problem, &c.poses);
            assert_eq!(
                c.certified,
                dense > -c.eta,
                "seed {seed}, {weighting:?}: dense λ_min {dense}, η {}",
                c.eta
            );
            if let Some((l, _)) = &c.escape {
                assert!((l - dense).abs() <= 1e-6 * dense.abs(), "{l} vs {dense}");
            }
            // At a critical point F = tr Λ (+ the constant of sightings
            // from one pose).
            let constant = problem.constant;
            assert!(
                (c.objective - c.multipliers_trace - constant).abs() <= 1e-9 * c.objective.max(1.0),
                "seed {seed}, {weighting:?}: F {} vs tr Λ {}, gradient {:e}, {} iterations",
                c.objective,
                c.multipliers_trace,
                c.refinement.gradient,
                c.refinement.iterations
            );
        }
    }
}

#[test]
fn the_verdict_speaks_of_j_and_names_what_it_cannot_cover() {
    use super::{verdict, Verdict};
    use crate::factors::Bearing;
    // A square with one noisy loop closure, solved: certified, with J's gap.
    let noise = Noise::from_sigmas([0.1, 0.1, 0.05]).unwrap();
    let mut g = FactorGraph::new();
    g.add(PosePrior::new(0, [0.0; 3], noise).unwrap());
    let q = std::f64::consts::FRAC_PI_2;
    for (i, z) in [
        [1.0, 0.0, q],
        [1.05, 0.02, q],
        [0.97, -0.01, q],
        [1.0, 0.03, q + 0.02],
    ]
    .into_iter()
    .enumerate()
    {
        g.add(Between::new(i, (i + 1) % 4, z, noise).unwrap());
    }
    let start = Values {
        poses: vec![
            Se2::new(0.0, 0.0, 0.0),
            Se2::new(1.0, 0.0, q),
            Se2::new(1.0, 1.0, 2.0 * q),
            Se2::new(0.0, 1.0, -q),
        ],
        ..Values::default()
    };
    let solved = crate::optimizer::gauss_newton(&g, start, &Default::default())
        .unwrap()
        .values;
    let v = verdict(&g, &solved);
    let Verdict::Certified {
        lower_bound,
        gap,
        cost,
    } = v
    else {
        panic!("{v}");
    };
    assert!(
        lower_bound > 0.0 && lower_bound <= cost && gap < 1e-3,
        "{v}"
    );
    assert_eq!(v.kind(), "certified");
    assert!(
        v.to_string().starts_with("certified: no map has J below "),
        "{v}"
    );
    // A bearing-only sighting: not certifiable, said once (the reason's words).
    let mut with_bearing = g.clone();
    with_bearing.add(Bearing::new(0, 0, 0.4, Noise::isotropic(0.01).unwrap()).unwrap());
    let mut values = solved.clone();
    values.landmarks.push(nalgebra::Vector2::new(1.0, 0.5));
    let v = verdict(&with_bearing, &values);
    assert_eq!(v.kind(), "not-certifiable");
    assert_eq!(v.to_string().matches("not certifiable").count(), 1, "{v}");
    assert!(v.to_string().contains("bearing-only"), "{v}");
    // A NaN in the estimate: no certificate, said so.
    let mut broken = solved;
    broken.poses[2] = Se2::new(f64::NAN, 0.0, 0.0);
    let v = verdict(&g, &broken);
    assert_eq!(v.kind(), "failed", "{v}");
    assert!(v.to_string().starts_with("no certificate: "), "{v}");
}

/// [`small_graph`] with four landmarks, each seen by range and bearing from
/// several poses (one of them twice from one pose: the constant term), and
/// one seen once (no pair: it drops out).
fn small_landmark_graph(seed: u64, n: usize, noise_level: f64) -> (FactorGraph, Values) {
    use crate::factors::{PointObservation, RangeBearing};
    let (mut g, mut values) = small_graph(seed, n, noise_level);
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let rb_noise = Noise::from_sigmas([0.05, 0.02]).unwrap();
    let landmarks: Vec<nalgebra::Vector2<f64>> = (0..5)
        .map(|_| nalgebra::Vector2::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)))
        .collect();
    for (l, m) in landmarks.iter().enumerate().take(4) {
        for i in (l..n).step_by(2) {
            let d = values.poses[i].inverse_transform_point(m);
            let range = d.norm() * (1.0 + 0.1 * noise_level * rng.range(-1.0, 1.0));
            let bearing = d.y.atan2(d.x) + 0.1 * noise_level * rng.range(-1.0, 1.0);
            g.add(RangeBearing::new(i, l, range, bearing, rb_noise).unwrap());
        }
    }
    let d = values.poses[1].inverse_transform_point(&landmarks[0]);
    g.add(
        PointObservation::new(
            1,
            0,
            [d.x + 0.03, d.y - 0.02],
            Noise::isotropic(0.1).unwrap(),
        )
        .unwrap(),
    );
    let d = values.poses[3].inverse_transform_point(&landmarks[4]);
    g.add(PointObservation::new(3, 4, [d.x, d.y], Noise::isotropic(0.1).unwrap()).unwrap());
    values.landmarks = landmarks;
    (g, values)
}

#[test]
fn eliminating_the_landmarks_pairwise_is_exact() {
    // At any poses, the reduced F equals the full chordal cost with every
    // landmark at its minimiser (the τ-weighted mean of tᵢ + Rᵢz).
    use crate::factors::FactorModel;
    for seed in 1..6 {
        let (g, values) = small_landmark_graph(seed, 12, 0.5);
        for weighting in [Weighting::SeSync, Weighting::Bound] {
            let problem = ChordalProblem::from_graph(&g, 12, weighting).unwrap();
            let mut rng = Rng(seed + 100);
            let poses: Vec<Se2> = values
                .poses
                .iter()
                .map(|p| {
                    Se2::new(
                        p.x() + rng.range(-0.5, 0.5),
                        p.y() + rng.range(-0.5, 0.5),
                        p.theta() + rng.range(-0.5, 0.5),
                    )
                })
                .collect();
            let mut pose_terms = 0.0;
            let mut seen: Vec<Vec<(nalgebra::Vector2<f64>, f64)>> = vec![Vec::new(); 5];
            for f in g.factors() {
                match &f.model {
                    FactorModel::Between(b) => {
                        let (i, j) = b.poses();
                        let (kappa, tau) = weighting.weights(&b.noise.information()).unwrap();
                        let r = b.delta.rotation();
                        let e = super::Edge {
                            i,
                            j,
                            rotation: [r.cos(), r.sin()],
                            translation: b.delta.translation(),
                            offset: nalgebra::Vector2::zeros(),
                            kappa,
                            tau,
                        };
                        pose_terms += e.cost(&poses[i], &poses[j]);
                    }
                    FactorModel::RangeBearing(o) => {
                        let (p, l) = o.ends();
                        let tau = weighting
                            .range_bearing_weight(o.range, &o.noise.information())
                            .unwrap();
                        let z = nalgebra::Vector2::new(o.bearing.cos(), o.bearing.sin()) * o.range;
                        seen[l].push((poses[p].transform_point(&z), tau));
                    }
                    FactorModel::PointObservation(o) => {
                        let (p, l) = (o.keys()[0].index(), o.keys()[1].index());
                        let tau = weighting.point_weight(&o.noise.information()).unwrap();
                        seen[l].push((poses[p].transform_point(&o.point), tau));
                    }
                    _ => {}
                }
            }
            let landmark_terms: f64 = seen
                .iter()
                .map(|s| {
                    let total: f64 = s.iter().map(|(_, t)| t).sum();
                    let mean = s
                        .iter()
                        .map(|(u, t)| u * *t)
                        .sum::<nalgebra::Vector2<f64>>()
                        / total;
                    s.iter()
                        .map(|(u, t)| t * (u - mean).norm_squared())
                        .sum::<f64>()
                })
                .sum();
            let full = pose_terms + landmark_terms;
            let reduced = problem.cost(&poses);
            assert!(
                (full - reduced).abs() <= 1e-10 * full,
                "seed {seed}: {full} vs {reduced}"
            );
        }
    }
}

#[test]
fn the_bound_weights_keep_every_sighting_below_its_geodesic_term() {
    use crate::factors::{PointObservation, RangeBearing};
    let mut rng = Rng(0x005e_ed0f_5197);
    let mut closest: f64 = 0.0;
    for _ in 0..20000 {
        let a = nalgebra::Matrix2::from_fn(|_, _| rng.range(-1.0, 1.0));
        let scale = nalgebra::Matrix2::from_diagonal(&nalgebra::Vector2::new(
            rng.range(0.5, 40.0),
            rng.range(0.5, 200.0),
        ));
        let info = scale * (a * a.transpose() + nalgebra::Matrix2::identity() * 0.05) * scale;
        let noise = Noise::from_information(info).unwrap();
        let pose = Se2::new(
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(-3.1, 3.1),
        );
        // Errors from tiny to huge: the landmark anywhere near the sighting.
        let spread = [0.01, 0.3, 3.0, 30.0][(rng.uniform() * 4.0) as usize % 4];
        let landmark =
            nalgebra::Vector2::new(rng.range(-spread, spread), rng.range(-spread, spread))
                + pose.translation();
        let values = Values {
            poses: vec![pose],
            landmarks: vec![landmark],
            ..Values::default()
        };
        let range = rng.range(0.0, 8.0);
        let bearing = rng.range(-3.1, 3.1);
        let z = nalgebra::Vector2::new(bearing.cos(), bearing.sin()) * range;
        let chordal = |tau: f64| tau * (landmark - pose.transform_point(&z)).norm_squared();
        let mut g = FactorGraph::new();
        g.add(RangeBearing::new(0, 0, range, bearing, noise).unwrap());
        let geodesic = g.cost(&values);
        let tau = Weighting::Bound.range_bearing_weight(range, &info).unwrap();
        assert!(
            chordal(tau) <= geodesic * (1.0 + 1e-12) + 1e-15,
            "range-bearing: {} > {geodesic}",
            chordal(tau)
        );
        closest = closest.max(chordal(tau) / geodesic.max(1e-300));
        let mut g = FactorGraph::new();
        g.add(PointObservation::new(0, 0, [z.x, z.y], noise).unwrap());
        let geodesic = g.cost(&values);
        let tau = Weighting::Bound.point_weight(&info).unwrap();
        assert!(
            chordal(tau) <= geodesic * (1.0 + 1e-12) + 1e-15,
            "point: {} > {geodesic}",
            chordal(tau)
        );
    }
    // Not vacuous: some sighting comes within 10 % of its bound.
    assert!(closest > 0.9, "largest chordal / geodesic ratio {closest}");
}
