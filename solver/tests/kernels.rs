//! The kernel table in closed form: exercise 3, dynamic covariance scaling
//! against its switch, truncated least squares, and GNC's surrogates at both
//! ends of their μ schedules.

mod common;

use springs_solver::factors::{Between, LinearFactor};
use springs_solver::kernels::{dcs_scaling, GncFamily, Kernel, KernelError, Scale};
use springs_solver::optimizer::Workspace;
use springs_solver::ordering::Ordering;
use springs_solver::{Factor, FactorGraph, FactorModel, Noise, Values};

fn s(v: f64) -> Scale {
    Scale::new(v).unwrap()
}

/// Central difference of ρ.
fn numeric_influence(k: &Kernel, e: f64) -> f64 {
    let h = 1e-6 * e.max(1.0);
    (k.rho(e + h) - k.rho(e - h)) / (2.0 * h)
}

#[test]
fn exercise_3_at_thirty_sigma() {
    let e = 30.0;
    assert_eq!(Kernel::huber(1.0).unwrap().weight(e), 1.0 / 30.0);
    assert_eq!(Kernel::cauchy(1.0).unwrap().weight(e), 1.0 / 901.0);
    assert_eq!(
        Kernel::geman_mcclure(1.0).unwrap().weight(e),
        1.0 / (901.0 * 901.0)
    );
    // Relative to a 1σ inlier: Huber's outlier still pulls as hard as a kσ
    // inlier, Cauchy's pulls 1/30 of a 1σ inlier under Cauchy (which pulls ½).
    let inlier = |k: Kernel| k.influence(1.0);
    let huber = Kernel::huber(1.0).unwrap();
    assert_eq!(huber.influence(e) / inlier(huber), 1.0);
    let cauchy = Kernel::cauchy(1.0).unwrap();
    assert!((cauchy.influence(e) / inlier(cauchy) - 60.0 / 901.0).abs() < 1e-15);
}

#[test]
fn dcs_weight_is_its_switch_squared_and_rho_prime_over_e() {
    for phi in [0.25, 1.0, 4.0, 30.0] {
        let k = Kernel::dcs(phi).unwrap();
        assert_eq!(k.weight(0.0), 1.0, "w(0) = 1");
        assert_eq!(k.rho(0.0), 0.0);
        for e in [1e-4, 0.1, 0.4, 0.9, 1.3, 2.0, 3.1, 6.0, 30.0, 400.0] {
            let sw = dcs_scaling(phi, e);
            assert!((0.0..=1.0).contains(&sw));
            assert!((k.weight(e) - sw * sw).abs() <= 1e-15, "Φ {phi}, e {e}");
            if (e * e - phi).abs() > 1e-3 {
                let numeric = numeric_influence(&k, e);
                let analytic = k.weight(e) * e;
                assert!(
                    (numeric - analytic).abs() <= 1e-7 * (1.0 + analytic),
                    "Φ {phi}, e {e}: ρ′ {numeric} vs e·w {analytic}"
                );
            }
        }
        // Continuous at the kink e = √Φ (value and slope), ½e² inside it,
        // 3Φ/2 at infinity.
        let kink = phi.sqrt();
        let (a, b) = (k.rho(kink * (1.0 - 1e-9)), k.rho(kink * (1.0 + 1e-9)));
        assert!((a - b).abs() < 1e-8 * phi && (a - 0.5 * phi).abs() < 1e-8 * phi);
        assert_eq!(k.rho(0.5 * kink), 0.125 * phi);
        assert!((k.rho(1e12) - 1.5 * phi).abs() < 1e-9 * phi);
        assert_eq!(k.rho(f64::INFINITY), 1.5 * phi);
    }
    // The paper's closed form at Φ = 1: s(30σ) = 2/901.
    assert_eq!(dcs_scaling(1.0, 30.0), 2.0 / 901.0);
    // Beyond the kink, four times Geman–McClure's weight at c² = Φ.
    let gm = Kernel::geman_mcclure(2.0).unwrap();
    let dcs = Kernel::dcs(4.0).unwrap();
    assert!((dcs.weight(9.0) - 4.0 * gm.weight(9.0)).abs() < 1e-15);
}

/// IRLS with w = s² assembles exactly the normal equations DCS solves:
/// the same factor with its residual (and Jacobian) scaled by s.
#[test]
fn dcs_reproduces_the_scaled_normal_equations() {
    let (mut g, init, _) = common::square_loop(8);
    let phi = 1.0;
    // A false closure between poses 0 and 4, 1.5 m out.
    let false_delta = [1.5, 0.3, 0.2];
    let sigma = 0.05;
    let lie = Between::new(0, 4, false_delta, Noise::isotropic(sigma).unwrap()).unwrap();
    let k = g.add(Factor::from(lie).with_kernel(Kernel::dcs(phi).unwrap()));
    let e = g.factors()[k].error(&init);
    let sw = dcs_scaling(phi, e);
    assert!(sw < 0.1, "the lie is far out: s = {sw}");

    let mut scaled = g.clone();
    let model = Between::new(0, 4, false_delta, Noise::isotropic(sigma / sw).unwrap()).unwrap();
    if let Some(f) = scaled.factor_mut(k) {
        f.model = FactorModel::Between(model);
        f.kernel = Kernel::L2;
    }
    let mut a = Workspace::new(&g, &init, &Ordering::Amd).unwrap();
    let mut b = Workspace::new(&scaled, &init, &Ordering::Amd).unwrap();
    a.linearize(&g, &init).unwrap();
    b.linearize(&scaled, &init).unwrap();
    let (na, nb) = (a.normal_equations(), b.normal_equations());
    for (x, y) in na.omega.iter().zip(&nb.omega).chain(na.b.iter().zip(&nb.b)) {
        assert!((x - y).abs() <= 1e-9 * (1.0 + x.abs()), "{x} vs {y}");
    }
}

#[test]
fn truncated_least_squares() {
    let k = Kernel::truncated_least_squares(2.0).unwrap();
    assert_eq!(k.rho(1.5), 1.125);
    assert_eq!(k.rho(2.0), 2.0);
    assert_eq!(k.rho(50.0), 2.0);
    assert_eq!(
        (k.weight(1.99), k.weight(2.0), k.weight(2.01)),
        (1.0, 1.0, 0.0)
    );
    assert_eq!(k.influence(f64::INFINITY), 0.0);
    assert_eq!(Kernel::from_name("tls", 2.0), Ok(k));
}

#[test]
fn gm_surrogate_runs_from_least_squares_to_geman_mcclure() {
    let c = s(1.0);
    let gm = Kernel::GemanMcClure(c);
    let at = |mu: f64| GncFamily::GemanMcClure.surrogate(c, mu).unwrap();
    for e in [0.0, 0.5, 1.0, 3.0, 30.0] {
        // μ = 1 is GM itself, to rounding.
        assert!((at(1.0).rho(e) - gm.rho(e)).abs() <= 1e-15 * (1.0 + gm.rho(e)));
        assert!((at(1.0).weight(e) - gm.weight(e)).abs() <= 1e-15);
        // μ → ∞ is least squares.
        let wide = at(1e14);
        assert!((wide.weight(e) - 1.0).abs() < 1e-10);
        assert!((wide.rho(e) - 0.5 * e * e).abs() < 1e-9 * (1.0 + e * e));
        // Paper's closed form: (μc²/(e² + μc²))².
        let mu = 7.3;
        let w = (mu / (e * e + mu)).powi(2);
        assert!((at(mu).weight(e) - w).abs() < 1e-15);
    }
}

#[test]
fn tls_surrogate_bands_join_continuously() {
    let c = 2.0;
    for mu in [1e-3, 0.05, 0.7, 3.0, 40.0, 1e6] {
        let k = GncFamily::TruncatedLeastSquares
            .surrogate(s(c), mu)
            .unwrap();
        let inner = c * (mu / (mu + 1.0)).sqrt();
        let outer = c * ((mu + 1.0) / mu).sqrt();
        // Steps small against the middle band, whose width is ~ c/μ.
        let d = 1e-10 / (1.0 + mu);
        for edge in [inner, outer] {
            let (a, b) = (k.rho(edge * (1.0 - d)), k.rho(edge * (1.0 + d)));
            assert!(
                (a - b).abs() < 1e-7 * (1.0 + a),
                "μ {mu}, edge {edge}: {a} vs {b}"
            );
            let (wa, wb) = (k.weight(edge * (1.0 - d)), k.weight(edge * (1.0 + d)));
            assert!((wa - wb).abs() < 1e-4, "μ {mu}: weight jumps {wa} → {wb}");
        }
        assert_eq!(k.weight(0.9 * inner), 1.0);
        assert_eq!(k.weight(1.1 * outer), 0.0);
        assert_eq!(k.rho(1.1 * outer), 0.5 * c * c);
        // The paper's middle-band weight.
        let e = 0.5 * (inner + outer);
        let w = c / e * (mu * (mu + 1.0)).sqrt() - mu;
        assert!((k.weight(e) - w).abs() < 1e-12 * (1.0 + mu));
    }
    // μ → ∞: TLS itself.
    let tls = Kernel::truncated_least_squares(c).unwrap();
    let end = GncFamily::TruncatedLeastSquares
        .surrogate(s(c), 1e12)
        .unwrap();
    for e in [0.5, 1.9, 2.1, 10.0] {
        assert!((end.rho(e) - tls.rho(e)).abs() < 1e-9);
        assert_eq!(end.weight(e), tls.weight(e));
    }
}

#[test]
fn mu_schedules_are_the_papers() {
    let c = s(2.0);
    let gm = GncFamily::GemanMcClure;
    // μ₀ = 2 r²max / c̄²; ÷1.4 down to exactly 1.
    assert_eq!(gm.initial_mu(c, 50.0), Some(25.0));
    assert_eq!(gm.initial_mu(c, 0.1), Some(1.0));
    assert_eq!(gm.next_mu(25.0, 1.4), 25.0 / 1.4);
    assert_eq!(gm.next_mu(1.2, 1.4), 1.0);
    assert!(gm.is_final(1.0) && !gm.is_final(1.0001));
    // μ₀ = c̄² / (2 r²max − c̄²); ×1.4 upwards; nothing to do when every
    // residual is within c̄/√2.
    let tls = GncFamily::TruncatedLeastSquares;
    assert_eq!(tls.initial_mu(c, 10.0), Some(4.0 / 16.0));
    assert_eq!(tls.initial_mu(c, 2.0), None);
    assert_eq!(tls.next_mu(0.25, 1.4), 0.35);
    assert_eq!(gm.initial_mu(c, f64::NAN), None);
    assert_eq!(
        gm.next_mu(10.0, f64::NAN),
        10.0 / 1.4,
        "a bad step is the paper's"
    );
    assert!(gm.surrogate(c, 0.0).is_err() && gm.surrogate(c, f64::NAN).is_err());
    for f in GncFamily::ALL {
        assert_eq!(GncFamily::from_name(f.name()), Some(f));
        assert_eq!(GncFamily::of(&f.target(c)), Some((f, c)));
    }
    assert_eq!(GncFamily::of(&Kernel::L2), None);
    assert!(matches!(
        Kernel::from_name("gnc-gm", 1.0),
        Err(KernelError::NotAKernel { .. })
    ));
}

/// One scalar read six times, Geman–McClure on all: the kernel's IRLS weight
/// is what the assembled normal equations carry.
#[test]
fn assembled_weight_is_the_kernels() {
    let mut g = FactorGraph::new();
    let kernel = Kernel::dcs(1.0).unwrap();
    for z in [0.0, 0.2, 9.0] {
        g.add(Factor::from(LinearFactor::new(&[0], &[1.0], z, 1.0).unwrap()).with_kernel(kernel));
    }
    let v = Values::from_scalars(vec![0.1]);
    let mut ws = Workspace::new(&g, &v, &Ordering::Chronological).unwrap();
    ws.linearize(&g, &v).unwrap();
    let w: f64 = [0.0, 0.2, 9.0].iter().map(|z| kernel.weight(0.1 - z)).sum();
    assert!((ws.normal_equations().omega[0] - w).abs() < 1e-15);
}
