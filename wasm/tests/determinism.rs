//! Determinism: the same scene and settings give a bit-identical estimate
//! natively and inside wasm (Node, through wasm-bindgen-test-runner).
//!
//! Each case solves a scene and takes [`Values::digest`] (FNV-1a over the
//! bits of every coordinate) of the final estimate; both builds compare
//! their digests with one committed file, `determinism.golden`, so either
//! side drifting fails its own run:
//!
//! ```text
//! cargo test -p springs-wasm --test determinism                 # native
//! CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
//!   cargo test --target wasm32-unknown-unknown -p springs-wasm --test determinism
//! ```
//!
//! After a deliberate change to the numerics, rewrite the golden natively
//! with `SPRINGS_BLESS_DIGESTS=1 cargo test -p springs-wasm --test
//! determinism`, then check that the wasm run agrees with it.

use springs_scenes::apartment::{apartment, apartment_bad_start};
use springs_scenes::g2o;
use springs_scenes::outliers::{with_false_closure, FalseClosure, KernelScope};
use springs_scenes::presets::{hub, loop_graph};
use springs_scenes::scene::Scene;
use springs_scenes::synthetic::synthetic_loop;
use springs_solver::certify::{certify, Certificate, Weighting};
use springs_solver::initialize::Init;
use springs_solver::optimizer::{
    gauss_newton, levenberg_marquardt, GnConfig, LmConfig, SolveConfig,
};
use springs_solver::{FactorGraph, Kernel, Ordering, Values};
use wasm_bindgen_test::wasm_bindgen_test;

const GOLDEN: &str = include_str!("determinism.golden");

enum Method {
    Lm {
        ordering: Ordering,
        schur: bool,
    },
    Gn(Ordering),
    /// The default solve (`optimizer::solve`: a start, then the dogleg).
    Default(Init),
}

fn solve(scene: &Scene, initial: &Values, method: Method) -> Values {
    let graph = scene.graph();
    let initial = initial.clone();
    let solution = match method {
        Method::Lm { ordering, schur } => {
            let config = LmConfig {
                ordering,
                schur,
                ..LmConfig::default()
            };
            levenberg_marquardt(graph, initial, &config)
        }
        Method::Gn(ordering) => {
            let config = GnConfig {
                ordering,
                ..GnConfig::default()
            };
            gauss_newton(graph, initial, &config)
        }
        Method::Default(init) => {
            let config = SolveConfig {
                init,
                ..SolveConfig::default()
            };
            springs_solver::optimizer::solve(graph, &initial, &config).map(|s| s.solution)
        }
    };
    match solution {
        Ok(s) => s.values,
        Err(e) => panic!("{}: {e}", scene.name),
    }
}

fn lied(kernel: Kernel, scope: KernelScope) -> Scene {
    let spec = FalseClosure::default();
    match with_false_closure(&apartment(42), &spec, kernel, scope) {
        Ok((scene, _)) => scene,
        Err(e) => panic!("{e}"),
    }
}

fn kernel(name: &str, param: f64) -> Kernel {
    Kernel::from_name(name, param).unwrap_or_else(|e| panic!("{e}"))
}

/// `(case name, digest)` for every case, in a fixed order.
fn digests() -> Vec<(&'static str, u64)> {
    let lm = |ordering| Method::Lm {
        ordering,
        schur: false,
    };
    let mut out = Vec::new();
    let mut push = |name, scene: &Scene, initial: &Values, method| {
        out.push((name, solve(scene, initial, method).digest()));
    };

    let clean = apartment(42);
    push(
        "apartment_l2_lm_amd",
        &clean,
        &clean.initial,
        lm(Ordering::Amd),
    );
    push(
        "apartment_l2_lm_min_degree",
        &clean,
        &clean.initial,
        lm(Ordering::MinimumDegree),
    );
    push(
        "apartment_l2_gn_chronological",
        &clean,
        &clean.initial,
        Method::Gn(Ordering::Chronological),
    );
    push(
        "apartment_l2_lm_schur",
        &clean,
        &clean.initial,
        Method::Lm {
            ordering: Ordering::Amd,
            schur: true,
        },
    );
    for (name, k) in [
        ("apartment_lie_huber_lm", kernel("huber", 1.345)),
        ("apartment_lie_cauchy_lm", kernel("cauchy", 2.3849)),
        ("apartment_lie_gm_lm", kernel("gm", 1.0)),
    ] {
        let s = lied(k, KernelScope::LoopClosures);
        push(name, &s, &s.initial, lm(Ordering::Amd));
    }
    let bad = lied(kernel("gm", 1.0), KernelScope::All);
    push(
        "apartment_bad_start_gm_all_lm",
        &bad,
        &apartment_bad_start(42),
        lm(Ordering::LandmarksFirst),
    );
    let h = hub();
    push("hub_lm_amd", &h, &h.initial, lm(Ordering::Amd));
    let l = loop_graph();
    push(
        "loop_lm_poses_first",
        &l,
        &l.initial,
        lm(Ordering::PosesFirst),
    );
    let syn = synthetic_loop(300, 7);
    push(
        "synthetic_300_gn_amd",
        &syn,
        &syn.initial,
        Method::Gn(Ordering::Amd),
    );
    push(
        "apartment_default_chordal_dogleg",
        &clean,
        &clean.initial,
        Method::Default(Init::Chordal),
    );
    push(
        "apartment_bad_start_default_odometry_dogleg",
        &clean,
        &apartment_bad_start(42),
        Method::Default(Init::Odometry),
    );
    push(
        "synthetic_300_default_file_dogleg",
        &syn,
        &syn.initial,
        Method::Default(Init::File),
    );
    // The certificate (issue 21): certified (M3500) and refused with its
    // escape direction (MITb's Gauss–Newton minimum), both weightings.
    for (case, text, weighting) in [
        ("m3500_certificate_bound", M3500, Weighting::Bound),
        ("m3500_certificate_sesync", M3500, Weighting::SeSync),
        ("mitb_certificate_bound", MITB, Weighting::Bound),
        ("mitb_certificate_sesync", MITB, Weighting::SeSync),
    ] {
        out.push((case, certificate_digest(text, weighting)));
    }
    // The Apartment: its sightings eliminated pairwise into the pose graph.
    let solved = solve(&clean, &clean.initial, lm(Ordering::Amd));
    out.push((
        "apartment_certificate_bound",
        digest_of(&certify_or_panic(clean.graph(), &solved, Weighting::Bound)),
    ));
    out
}

fn certify_or_panic(graph: &FactorGraph, values: &Values, weighting: Weighting) -> Certificate {
    certify(graph, values, weighting).unwrap_or_else(|e| panic!("{e}"))
}

const M3500: &str = include_str!("../../tests/datasets/M3500.g2o");
const MITB: &str = include_str!("../../tests/datasets/MITb.g2o");

/// FNV-1a over the bits of everything a certificate holds: the refined
/// poses, F, tr(Λ), η, the bound, the verdict, and the escape eigenpair.
fn certificate_digest(text: &str, weighting: Weighting) -> u64 {
    let file = g2o::read(text).unwrap_or_else(|e| panic!("{e}"));
    let converted = g2o::to_factor_graph(&file).unwrap_or_else(|e| panic!("{e}"));
    let config = GnConfig {
        relative_tolerance: 1e-10,
        ..GnConfig::default()
    };
    let solved = gauss_newton(&converted.graph, converted.values.clone(), &config)
        .unwrap_or_else(|e| panic!("{e}"));
    digest_of(&certify_or_panic(
        &converted.graph,
        &solved.values,
        weighting,
    ))
}

fn digest_of(c: &Certificate) -> u64 {
    let mut bits: Vec<u64> = c
        .poses
        .iter()
        .flat_map(|p| [p.x(), p.y(), p.theta()])
        .chain([c.objective, c.multipliers_trace, c.eta, c.lower_bound])
        .map(f64::to_bits)
        .collect();
    bits.push(u64::from(c.certified));
    if let Some((eigenvalue, direction)) = &c.escape {
        bits.extend(
            std::iter::once(eigenvalue)
                .chain(direction)
                .map(|v| v.to_bits()),
        );
    }
    bits.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        b.to_le_bytes().iter().fold(h, |h, &byte| {
            (h ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
        })
    })
}

fn golden() -> Vec<(String, u64)> {
    GOLDEN
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut f = l.split_whitespace();
            let name = f.next().unwrap_or_default().to_owned();
            let hex = f.next().unwrap_or_default();
            let d = u64::from_str_radix(hex, 16)
                .unwrap_or_else(|_| panic!("determinism.golden: bad digest in '{l}'"));
            (name, d)
        })
        .collect()
}

fn table(rows: &[(&str, u64)]) -> String {
    let mut s = String::from(
        "# FNV-1a of the final estimate's f64 bits, per case (wasm/tests/determinism.rs)\n",
    );
    for (name, d) in rows {
        s.push_str(&format!("{name} {d:016x}\n"));
    }
    s
}

#[cfg(not(target_arch = "wasm32"))]
fn bless(rows: &[(&str, u64)]) -> bool {
    if std::env::var_os("SPRINGS_BLESS_DIGESTS").is_none() {
        return false;
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/determinism.golden");
    std::fs::write(path, table(rows)).unwrap_or_else(|e| panic!("{path}: {e}"));
    true
}

#[cfg(target_arch = "wasm32")]
fn bless(_: &[(&str, u64)]) -> bool {
    false
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn final_estimates_match_the_committed_digests() {
    let got = digests();
    if bless(&got) {
        return;
    }
    let want = golden();
    let names: Vec<&str> = got.iter().map(|(n, _)| *n).collect();
    let want_names: Vec<&str> = want.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, want_names, "cases differ from determinism.golden");
    let differ: Vec<&str> = got
        .iter()
        .zip(&want)
        .filter(|((_, a), (_, b))| a != b)
        .map(|((n, _), _)| *n)
        .collect();
    assert!(
        differ.is_empty(),
        "estimates differ from determinism.golden in {differ:?} on {}; this build gives:\n{}",
        std::env::consts::ARCH,
        table(&got)
    );
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn the_digest_sees_a_one_ulp_change_in_a_solved_estimate() {
    let s = hub();
    let v = solve(&s, &s.initial, Method::Gn(Ordering::Amd));
    let mut nudged = v.clone();
    let m = &mut nudged.landmarks[0];
    m.x = f64::from_bits(m.x.to_bits() + 1);
    assert_ne!(v.digest(), nudged.digest());
    assert_eq!(
        v.digest(),
        solve(&s, &s.initial, Method::Gn(Ordering::Amd)).digest()
    );
}
