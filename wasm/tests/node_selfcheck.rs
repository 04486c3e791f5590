//! The chapter's self-checks, run *inside wasm* (Node, through
//! wasm-bindgen-test-runner): the same arithmetic the page runs, checked on
//! the same target.
//!
//! ```text
//! CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
//!   cargo test --target wasm32-unknown-unknown -p springs-wasm --tests
//! ```
//!
//! 1. the worked example: J = 2.125 at the start, ŷ = (−0.125, 0.75, 1.625),
//!    J = 1/32 at the end (after `solver/tests/worked_example.rs`);
//! 2. every factor's analytic Jacobian against central differences of the
//!    ⊞ perturbation: the solver's `check_jacobians` on the factors and
//!    values of `solver/tests/common/every_factor.rs`;
//! 3. w = ρ′(e)/e, and ρ′ = dρ/de, for all four kernels;
//! 4. the Schur-reduced solve equals the full solve to 1e-7 on the Apartment;
//! 5. every figure's pixels equal every one of the widgets' golden PNGs
//!    (rendered natively), case for case from `widgets/tests/golden/cases/`;
//!    and the exported structs throw the figures' messages.
//!
//! Natively the same file runs as ordinary tests (`cargo test -p springs-wasm`).

#[path = "../../widgets/tests/golden/cases/mod.rs"]
mod cases;
#[path = "../../solver/tests/common/every_factor.rs"]
mod every_factor;

use springs_scenes::apartment::apartment;
use springs_solver::factors::LinearFactor;
use springs_solver::kernels::Kernel;
use springs_solver::linear::{linearize_graph, schur_marginalize, NormalEquations, OmegaPattern};
use springs_solver::optimizer::{gauss_newton, GnConfig, Workspace};
use springs_solver::ordering::Ordering;
use springs_solver::{FactorGraph, Values, VarKind};
use springs_widgets::smoother::SmootherFigure;
use wasm_bindgen_test::wasm_bindgen_test;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9
}

// 1. The worked example --------------------------------------------------

/// Three scalars on a line: a prior y₀ = 0, odometry +1 and +1, a fix y₂ = 1.5.
fn micro_chain() -> FactorGraph {
    let mut g = FactorGraph::new();
    let f = |vars: &[usize], coeffs: &[f64], z: f64| {
        LinearFactor::new(vars, coeffs, z, 1.0).expect("a valid linear factor")
    };
    g.add(f(&[0], &[1.0], 0.0));
    g.add(f(&[0, 1], &[-1.0, 1.0], 1.0));
    g.add(f(&[1, 2], &[-1.0, 1.0], 1.0));
    g.add(f(&[2], &[1.0], 1.5));
    g
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn worked_example_cost_at_the_start_is_2_125() {
    let g = micro_chain();
    let y0 = Values::from_scalars(vec![0.0; 3]);
    let structure = g.validate(&y0).unwrap();
    let pattern = OmegaPattern::new(&structure);
    let mut sys = NormalEquations::zeros(&pattern);
    linearize_graph(&g, &y0, &pattern, &mut sys);
    assert!(close(sys.cost, 2.125), "J = {}", sys.cost);
    let omega = sys.omega_dense(&pattern);
    let expect = [[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 2.0]];
    for (r, row) in expect.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            assert!(close(omega[(r, c)], v), "Ω[{r}][{c}] = {}", omega[(r, c)]);
        }
    }
    for (got, want) in sys.b.iter().zip([1.0, 0.0, -2.5]) {
        assert!(close(*got, want), "b = {:?}", sys.b);
    }
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn worked_example_solution_and_final_cost() {
    let g = micro_chain();
    let s = gauss_newton(&g, Values::from_scalars(vec![0.0; 3]), &GnConfig::default()).unwrap();
    let y = &s.values.scalars;
    for (got, want) in y.iter().zip([-0.125, 0.75, 1.625]) {
        assert!(close(*got, want), "ŷ = {y:?}");
    }
    assert!(close(s.report.initial_cost, 2.125));
    assert!(
        (s.report.final_cost() - 1.0 / 32.0).abs() < 1e-12,
        "J = {}",
        s.report.final_cost()
    );
    for f in g.factors() {
        assert!(
            close(f.error(&s.values), 0.125),
            "every residual ends at ±0.125"
        );
    }
}

// 2. Jacobians against central differences -------------------------------

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn every_factor_jacobian_matches_central_differences() {
    every_factor::check_every_factor();
}

// 3. Kernels: w = ρ′(e)/e -------------------------------------------------

fn every_kernel() -> Vec<Kernel> {
    let mut out = vec![Kernel::L2];
    for scale in [0.3, 1.0, 2.5] {
        out.push(Kernel::huber(scale).unwrap());
        out.push(Kernel::cauchy(scale).unwrap());
        out.push(Kernel::geman_mcclure(scale).unwrap());
    }
    out
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn weight_is_influence_over_e_for_all_four_kernels() {
    let names: std::collections::BTreeSet<&str> = every_kernel().iter().map(|k| k.name()).collect();
    assert_eq!(names.len(), 4, "{names:?}");
    for k in every_kernel() {
        assert_eq!(k.weight(0.0), 1.0, "{k:?}: w(0) = 1");
        for e in [0.05f64, 0.3, 0.9, 1.4, 2.0, 3.3, 10.0, 35.0] {
            let w = k.weight(e);
            assert!(
                (w - k.influence(e) / e).abs() <= 1e-15 * w.max(1e-300),
                "{k:?} at {e}"
            );
            // ρ′ = dρ/de, by central differences.
            let h = 1e-6 * e.max(1.0);
            let numeric = (k.rho(e + h) - k.rho(e - h)) / (2.0 * h);
            let analytic = k.influence(e);
            assert!(
                (numeric - analytic).abs() <= 1e-6 * (1.0 + analytic.abs()),
                "{k:?} at {e}: dρ/de {numeric} vs ρ′ {analytic}"
            );
        }
    }
    // The chapter's exercise 3, at 30σ with unit scales.
    assert_eq!(Kernel::huber(1.0).unwrap().weight(30.0), 1.0 / 30.0);
    assert_eq!(Kernel::cauchy(1.0).unwrap().weight(30.0), 1.0 / 901.0);
    assert_eq!(
        Kernel::geman_mcclure(1.0).unwrap().weight(30.0),
        1.0 / (901.0 * 901.0)
    );
}

// 4. Schur versus the full solve ------------------------------------------

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn schur_reduced_solve_equals_the_full_solve_on_the_apartment() {
    let scene = apartment(42);
    let (g, y) = (scene.graph(), &scene.initial);
    let mut ws = Workspace::new(g, y, &Ordering::Amd).unwrap();
    ws.linearize(g, y).unwrap();
    let structure = ws.structure().clone();
    let landmarks: Vec<usize> = (0..structure.num_variables())
        .filter(|&v| structure.kind(v) == VarKind::Landmark)
        .collect();
    assert_eq!(landmarks.len(), 12);
    let normal = ws.normal_equations().clone();
    let schur = schur_marginalize(&structure, ws.pattern(), &normal, &landmarks).unwrap();
    let delta = schur.solve(ws.pattern().index()).unwrap();

    let omega = normal.omega_dense(ws.pattern());
    let b = nalgebra::DVector::from_column_slice(&normal.b);
    let full = omega
        .cholesky()
        .expect("Ω is positive definite")
        .solve(&(-&b));
    assert_eq!(delta.len(), 189);
    for (a, f) in delta.iter().zip(full.iter()) {
        assert!(
            (a - f).abs() < 1e-7 * (1.0 + f.abs()),
            "Schur {a} vs full {f}"
        );
    }
}

// 5. The figures end to end, and pixels identical to the native goldens ---

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn the_smoother_solves_injects_and_refuses_bad_input() {
    let mut s = SmootherFigure::apartment().unwrap();
    let clean = s.readouts().rmse;
    s.try_set_inject(true).unwrap();
    assert!(s.readouts().rmse > clean);
    s.try_set_kernel("gm").unwrap();
    assert!(s.readouts().false_weight.unwrap() < 1e-2);
    let e = s.try_set_lie(12.0).unwrap_err();
    assert_eq!(e.to_string(), "lie must be between 0 and 5 m, got 12");
    let pixmap = s.render(320, 200, 1.5).unwrap();
    assert_eq!((pixmap.width(), pixmap.height()), (320, 200));
}

/// The skin itself, as JavaScript calls it: a refusal is an exception with
/// the figure's message, and pixels land in wasm memory.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen_test]
fn the_skin_throws_the_figures_messages() {
    use springs_wasm::{Kernels, Orderings, Smoother, Sparsity};
    use wasm_bindgen::{JsCast, JsValue};
    let text = |s: &str| JsValue::from_str(s).unchecked_into();
    let message = |e: wasm_bindgen::JsError| format!("{:?}", JsValue::from(e));
    let mut s = Smoother::new(text("apartment"), 42.0).unwrap();
    let m = message(s.set_lie(12.0).unwrap_err());
    assert!(m.contains("lie must be between 0 and 5 m, got 12"), "{m}");
    s.render(64.0, 40.0, 1.0).unwrap();
    assert_eq!(s.pixels_len(), 64 * 40 * 4);
    // The theme: a name the palettes know is taken, any other refused with
    // its reason (the page shows it).
    let m = message(s.set_theme("sepia").unwrap_err());
    assert!(
        m.contains("theme must be light or dark, got \"sepia\""),
        "{m}"
    );
    s.set_theme("dark").unwrap();
    s.render(64.0, 40.0, 1.0).unwrap();
    let mut k = Kernels::new();
    let m = message(k.set_param(50.0).unwrap_err());
    assert!(
        m.contains("param must be between 0.1 and 10 σ, got 50"),
        "{m}"
    );
    let mut o = Orderings::new(text("hub")).unwrap();
    let m = message(o.prepare(1.5).unwrap_err());
    assert!(m.contains("ordering index must be a whole number"), "{m}");
    let m = message(o.prepare(4.0).unwrap_err());
    assert!(
        m.contains("ordering index must be between 0 and 3, got 4"),
        "{m}"
    );
    let mut p = Sparsity::new(text("hub")).unwrap();
    let m = message(
        p.set_preset(JsValue::from_f64(5.0).unchecked_into())
            .unwrap_err(),
    );
    assert!(
        m.contains("preset must be a string, got the number 5"),
        "{m}"
    );
}

/// The widgets' golden PNGs, embedded (wasm in Node has no file system).
macro_rules! golden {
    ($name:literal) => {
        (
            $name,
            include_bytes!(concat!("../../widgets/tests/images/", $name, ".png")).as_slice(),
        )
    };
}

const GOLDENS: &[(&str, &[u8])] = &[
    golden!("canvas/palette_glyphs_ellipses"),
    golden!("canvas/palette_glyphs_ellipses_dark"),
    golden!("canvas/text_dpr1"),
    golden!("canvas/text_dpr2"),
    golden!("incremental/loop_closed_dpr2"),
    golden!("incremental/mid_drive"),
    golden!("incremental/narrow"),
    golden!("incremental/start"),
    golden!("kernels/default_dark"),
    golden!("kernels/default_dpr1"),
    golden!("kernels/default_dpr2"),
    golden!("kernels/gnc_end"),
    golden!("kernels/gnc_mid"),
    golden!("kernels/gnc_mid_dark_dpr2"),
    golden!("kernels/log_all"),
    golden!("kernels/narrow"),
    golden!("orderings/hub"),
    golden!("orderings/loop_dark"),
    golden!("orderings/loop_dpr2"),
    golden!("orderings/loop_narrow_in_progress"),
    golden!("smoother/narrow_hover"),
    golden!("smoother/narrow_hover_dark_dpr2"),
    golden!("smoother/robust_faded"),
    golden!("smoother/robust_faded_dark"),
    golden!("smoother/small_loop_dark"),
    golden!("smoother/small_loop_dpr1"),
    golden!("smoother/small_loop_dpr2"),
    golden!("sparsity/hub_landmarks_first_step1"),
    golden!("sparsity/hub_poses_first_dpr2"),
    golden!("sparsity/loop_chronological_step12_dark"),
    golden!("sparsity/loop_chronological_step12_hover"),
    golden!("sparsity/loop_landmarks_first"),
    golden!("sparsity/loop_narrow_step7"),
];

/// Every golden case of every figure (`widgets/tests/golden/cases/`), drawn
/// here and compared with the PNG the native golden test compares with.
#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn every_figures_pixels_equal_the_widgets_golden_pngs() {
    let mut checked = Vec::new();
    for case in cases::all() {
        let bytes = GOLDENS
            .iter()
            .find(|(name, _)| *name == case.name)
            .map(|(_, b)| *b)
            .unwrap_or_else(|| panic!("no embedded golden for {}: add it to GOLDENS", case.name));
        let golden = tiny_skia::Pixmap::decode_png(bytes).expect("the golden PNG decodes");
        let ours = (case.draw)();
        assert_eq!(
            (ours.width(), ours.height()),
            (golden.width(), golden.height()),
            "{}",
            case.name
        );
        let differ = ours
            .pixels()
            .iter()
            .zip(golden.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert_eq!(
            differ, 0,
            "{}: {differ} pixels differ from the native golden",
            case.name
        );
        checked.push(case.name);
    }
    let embedded: Vec<&str> = GOLDENS.iter().map(|(name, _)| *name).collect();
    checked.sort_unstable();
    assert_eq!(checked, embedded, "every embedded golden is a case");
}
