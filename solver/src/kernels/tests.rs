//! Laws every kernel obeys. The chapter's numbers, DCS against its switch,
//! and the surrogates' limits are in `solver/tests/kernels*.rs`.

use super::*;

fn s(v: f64) -> Scale {
    Scale::new(v).unwrap()
}

fn all() -> Vec<Kernel> {
    vec![
        Kernel::L2,
        Kernel::huber(1.0).unwrap(),
        Kernel::huber(2.5).unwrap(),
        Kernel::cauchy(1.0).unwrap(),
        Kernel::cauchy(0.3).unwrap(),
        Kernel::geman_mcclure(1.0).unwrap(),
        Kernel::geman_mcclure(4.0).unwrap(),
        Kernel::dcs(1.0).unwrap(),
        Kernel::dcs(6.0).unwrap(),
        Kernel::truncated_least_squares(2.5).unwrap(),
        Kernel::GncGm {
            c: s(1.0),
            mu: s(37.0),
        },
        Kernel::GncGm {
            c: s(1.0),
            mu: s(1.0),
        },
        Kernel::GncTls {
            c: s(2.5),
            mu: s(0.02),
        },
        Kernel::GncTls {
            c: s(2.5),
            mu: s(3.0),
        },
    ]
}

#[test]
fn weight_is_influence_over_e() {
    for k in all() {
        for e in [1e-6, 0.1, 0.5, 1.0, 1.7, 3.0, 30.0, 400.0] {
            let w = k.weight(e);
            assert!(
                (w - k.influence(e) / e).abs() <= 1e-15 * w.max(1e-300),
                "{k:?} {e}"
            );
        }
        assert_eq!(k.weight(0.0), 1.0, "{k:?}: the limit at 0 is 1");
        assert_eq!(k.rho(0.0), 0.0);
    }
}

#[test]
fn influence_is_the_derivative_of_rho() {
    for k in all() {
        // Clear of TLS(2.5)'s jump in ρ′ at e = 2.5.
        for e in [0.05f64, 0.3, 0.9, 1.4, 2.0, 3.3, 10.0, 35.0] {
            let h = 1e-6 * e.max(1.0);
            let numeric = (k.rho(e + h) - k.rho(e - h)) / (2.0 * h);
            let analytic = k.influence(e);
            assert!(
                (numeric - analytic).abs() <= 1e-6 * (1.0 + analytic.abs()),
                "{k:?} at {e}: {numeric} vs {analytic}"
            );
        }
    }
}

#[test]
fn exercise_3_weights_at_thirty_sigma() {
    // Huber(1): k/e; Cauchy(1): 1/(1 + 900); Geman–McClure(1): 1/901².
    assert_eq!(Kernel::huber(1.0).unwrap().weight(30.0), 1.0 / 30.0);
    assert_eq!(Kernel::cauchy(1.0).unwrap().weight(30.0), 1.0 / 901.0);
    assert_eq!(
        Kernel::geman_mcclure(1.0).unwrap().weight(30.0),
        1.0 / (901.0 * 901.0)
    );
    assert_eq!(Kernel::L2.weight(30.0), 1.0);
    // Huber's influence saturates at k; the redescending ones go back to 0.
    assert_eq!(Kernel::huber(1.0).unwrap().influence(30.0), 1.0);
    assert!(Kernel::geman_mcclure(1.0).unwrap().influence(1e3) < 1e-8);
}

#[test]
fn bad_scales_are_refused() {
    for v in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-200] {
        assert!(Kernel::huber(v).is_err(), "{v}");
        assert!(Kernel::dcs(v).is_err(), "{v}");
        assert!(Kernel::truncated_least_squares(v).is_err(), "{v}");
    }
    assert!(Kernel::from_name("tukey", 1.0).is_err());
    assert_eq!(Kernel::from_name("gm", 2.0).unwrap().scale(), Some(2.0));
}

#[test]
fn names_round_trip() {
    for name in Kernel::NAMES {
        let k = Kernel::from_name(name, 1.5).unwrap();
        assert_eq!(k.name(), name);
        if name != "l2" {
            assert_eq!(k.scale(), Some(1.5));
        }
    }
    for name in ["gnc-gm", "gnc-tls"] {
        assert_eq!(
            Kernel::from_name(name, 1.0),
            Err(KernelError::NotAKernel {
                name: name.to_string()
            })
        );
    }
    let gnc = GncFamily::GemanMcClure.surrogate(s(1.0), 4.0).unwrap();
    assert_eq!((gnc.name(), gnc.mu()), ("gnc-gm", Some(4.0)));
    assert!(!KernelError::NotAKernel { name: "x".into() }
        .to_string()
        .is_empty());
}

#[test]
fn rho_stays_finite_for_huge_residuals() {
    for k in all() {
        for e in [1e200, f64::INFINITY] {
            assert!(!k.rho(e).is_nan(), "{k:?} {e}");
            assert!(k.weight(e).is_finite(), "{k:?} {e}");
            assert!(!k.influence(e).is_nan(), "{k:?} {e}");
        }
    }
    // A surrogate whose μc² overflows is least squares, not NaN.
    let wide = Kernel::GncGm {
        c: s(1e150),
        mu: s(1e16),
    };
    assert_eq!(wide.weight(3.0), 1.0);
    assert_eq!(wide.rho(2.0), 2.0);
    assert!(!wide.rho(f64::INFINITY).is_nan());
}

#[test]
fn convexity_and_redescent() {
    let convex: Vec<&str> = all()
        .iter()
        .filter(|k| k.is_convex())
        .map(|k| k.name())
        .collect();
    assert_eq!(convex, ["l2", "huber", "huber"]);
    assert!(all().iter().all(|k| k.is_convex() != k.is_redescending()));
}
