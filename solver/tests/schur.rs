//! The Schur complement is exact: reduce, solve, back-substitute equals the
//! full solve (the chapter's self-check, to 1e-7), and LM through it lands
//! on the same estimate.

mod common;

use springs_solver::linear::schur_marginalize;
use springs_solver::optimizer::{levenberg_marquardt, LmConfig, Workspace};
use springs_solver::ordering::Ordering;
use springs_solver::{LieGroup, VarKind};

#[test]
fn reduced_solve_plus_back_substitution_equals_the_full_solve() {
    let (g, init, _) = common::square_loop(10);
    let mut ws = Workspace::new(&g, &init, &Ordering::Amd).unwrap();
    ws.linearize(&g, &init).unwrap();
    let structure = ws.structure().clone();
    let landmarks: Vec<usize> = (0..structure.num_variables())
        .filter(|&v| structure.kind(v) == VarKind::Landmark)
        .collect();
    let normal = ws.normal_equations().clone();
    let schur = schur_marginalize(&structure, ws.pattern(), &normal, &landmarks).unwrap();
    let delta = schur.solve(ws.pattern().index()).unwrap();

    let omega = normal.omega_dense(ws.pattern());
    let b = nalgebra::DVector::from_column_slice(&normal.b);
    let full = omega.clone().cholesky().unwrap().solve(&(-&b));
    for (a, f) in delta.iter().zip(full.iter()) {
        assert!((a - f).abs() < 1e-7 * (1.0 + f.abs()), "{a} vs {f}");
    }
    // Ω̃ is the dense Schur complement.
    let keep: Vec<usize> = schur
        .keep
        .iter()
        .flat_map(|&v| {
            let o = ws.pattern().index().offset(v);
            o..o + structure.dim(v)
        })
        .collect();
    let gone: Vec<usize> = landmarks
        .iter()
        .flat_map(|&v| {
            let o = ws.pattern().index().offset(v);
            o..o + 2
        })
        .collect();
    let pick = |rows: &[usize], cols: &[usize]| {
        nalgebra::DMatrix::from_fn(rows.len(), cols.len(), |r, c| omega[(rows[r], cols[c])])
    };
    let dense = pick(&keep, &keep)
        - pick(&keep, &gone) * pick(&gone, &gone).try_inverse().unwrap() * pick(&gone, &keep);
    assert!((schur.omega_dense() - &dense).norm() < 1e-8 * dense.norm());
}

#[test]
fn lm_through_the_schur_complement_lands_on_the_same_estimate() {
    let (g, init, _) = common::square_loop(12);
    let full = levenberg_marquardt(&g, init.clone(), &LmConfig::default()).unwrap();
    let schur = levenberg_marquardt(
        &g,
        init,
        &LmConfig {
            schur: true,
            ..LmConfig::default()
        },
    )
    .unwrap();
    assert_eq!(full.report.trials.len(), schur.report.trials.len());
    for (a, b) in full.values.poses.iter().zip(&schur.values.poses) {
        assert!(a.local(b).norm() < 1e-9);
    }
}

#[test]
fn eliminating_neighbours_is_refused() {
    let (g, init, _) = common::square_loop(5);
    let mut ws = Workspace::new(&g, &init, &Ordering::Amd).unwrap();
    ws.linearize(&g, &init).unwrap();
    let normal = ws.normal_equations().clone();
    let e = schur_marginalize(ws.structure(), ws.pattern(), &normal, &[0, 1]).unwrap_err();
    assert!(e.to_string().contains("share a factor"), "{e}");
}
