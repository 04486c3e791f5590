//! w15.2 state: the chapter's numbers through the Sparsity Scope, the game
//! played to its end, and hostile input refused without a panic.

use springs_widgets::sparsity::{
    hit_test_sparsity, layout, render_sparsity, CellContent, Hover, Matrix, Preset, SparsityError,
    SparsityView,
};

const ORDERINGS: [&str; 4] = [
    "min-degree",
    "chronological",
    "poses-first",
    "landmarks-first",
];

fn state(preset: Preset, ordering: &str) -> SparsityView {
    let mut s = SparsityView::new(preset).unwrap();
    s.set_ordering(ordering).unwrap();
    s
}

#[test]
fn hub_landmark_first_and_last() {
    let first = state(Preset::Hub, "landmarks-first").readouts();
    assert_eq!((first.nnz_l, first.fill_edges), (351, 20));
    assert_eq!(first.density, 1.0);
    let last = state(Preset::Hub, "poses-first").readouts();
    assert_eq!((last.nnz_l, last.fill_edges), (216, 5));
    assert_eq!(first.nnz_omega, 171);
}

#[test]
fn on_the_loop_landmarks_first_beats_chronological() {
    let lf = state(Preset::Loop, "landmarks-first").readouts();
    let ch = state(Preset::Loop, "chronological").readouts();
    eprintln!(
        "loop: landmarks-first {} / {} fill, chronological {} / {} fill",
        lf.nnz_l, lf.fill_edges, ch.nnz_l, ch.fill_edges
    );
    assert!(lf.nnz_l < ch.nnz_l);
    assert!(lf.flops < ch.flops);
}

#[test]
fn on_the_apartment_the_schur_trick_is_the_worst() {
    let r: Vec<_> = ORDERINGS
        .iter()
        .map(|o| state(Preset::Apartment, o).readouts())
        .collect();
    for (o, x) in ORDERINGS.iter().zip(&r) {
        eprintln!(
            "apartment {o:<16} nnz(Ω) {} nnz(L) {} ({:.1}%) fill {} flops {}",
            x.nnz_omega,
            x.nnz_l,
            100.0 * x.density,
            x.fill_edges,
            x.flops
        );
    }
    let (md, ch, pf, lf) = (&r[0], &r[1], &r[2], &r[3]);
    assert!(md.nnz_l < ch.nnz_l);
    assert_eq!(ch.nnz_l, pf.nnz_l);
    assert!(pf.nnz_l < lf.nnz_l);
    assert!(lf.flops >= 10 * md.flops, "{} vs {}", lf.flops, md.flops);
}

/// Playing the game from Ω to the end writes exactly nnz(L) and makes
/// exactly the fill the readout promised, on every preset and ordering;
/// the running counts only grow; and back to the start undoes it all.
#[test]
fn stepping_to_the_end_reproduces_the_readouts() {
    for preset in Preset::ALL {
        for o in ORDERINGS {
            let mut s = state(preset, o);
            let promised = s.readouts();
            s.reset();
            let mut last = s.readouts();
            assert_eq!((last.nnz_l_written, last.fill_so_far), (0, 0));
            let mut steps = 0;
            while s.step_forward() {
                steps += 1;
                let now = s.readouts();
                assert!(now.nnz_l_written > last.nnz_l_written);
                assert!(now.fill_so_far >= last.fill_so_far);
                let step = s.current().unwrap();
                assert!(!s.is_live(step.variable));
                assert!(step.clique.iter().all(|&u| s.is_live(u)));
                last = now;
            }
            assert_eq!(steps, promised.steps, "{preset} {o}");
            assert_eq!(last.nnz_l_written, promised.nnz_l, "{preset} {o}");
            assert_eq!(last.fill_so_far, promised.fill_edges, "{preset} {o}");
            while s.step_back() {}
            assert_eq!(s.step(), 0);
        }
    }
}

/// Exercise 2, on the hub: eliminating the landmark first welds its eight
/// observers into a clique — 8·7/2 = 28 pairs, less the 8 ring edges.
#[test]
fn the_hub_landmark_welds_its_observers() {
    let mut s = state(Preset::Hub, "landmarks-first");
    s.reset();
    s.step_forward();
    let step = s.current().unwrap().clone();
    assert_eq!(s.model().variables[step.variable].name, "m₀");
    assert_eq!(step.clique.len(), 8);
    assert_eq!(step.fill.len(), 28 - 8);
    // Every fill block of L is now present in the Schur complement.
    for f in &step.fill {
        assert!(s.block_present(f.a, f.b));
        assert_eq!(
            s.cell_content(Matrix::L, f.b.max(f.a), f.a.min(f.b))
                .map(|c| matches!(c, CellContent::Fill { created_by } if created_by == 8)),
            Some(true)
        );
    }
}

#[test]
fn custom_moves_make_the_chapters_point() {
    let mut s = state(Preset::Hub, "min-degree");
    s.move_first(8).unwrap();
    assert_eq!(s.ordering_name(), "custom");
    assert_eq!(s.order()[0], 8);
    assert_eq!(s.readouts().nnz_l, 351);
    s.move_last(8).unwrap();
    assert_eq!(*s.order().last().unwrap(), 8);
    assert_eq!(s.readouts().nnz_l, 216);
    s.set_ordering("custom:8,0,1,2,3,4,5,6,7").unwrap();
    assert_eq!(s.readouts().fill_edges, 20);
    s.set_ordering("custom").unwrap();
    assert_eq!(s.order()[0], 8, "`custom` keeps the current order");
}

#[test]
fn bad_requests_are_errors_and_change_nothing() {
    let mut s = state(Preset::Loop, "landmarks-first");
    let before = s.readouts();
    assert!(matches!(
        s.move_first(30),
        Err(SparsityError::NoSuchVariable {
            variable: 30,
            num_variables: 30
        })
    ));
    assert!(matches!(
        s.move_last(usize::MAX),
        Err(SparsityError::NoSuchVariable { .. })
    ));
    assert!(matches!(
        s.set_ordering("metis"),
        Err(SparsityError::OrderingName(_))
    ));
    assert!(matches!(
        s.set_ordering("custom:0,0"),
        Err(SparsityError::Ordering(_))
    ));
    assert!(matches!(
        s.set_custom_order(&[1, 2, 3]),
        Err(SparsityError::Ordering(_))
    ));
    assert!(matches!(
        s.set_preset("mall"),
        Err(SparsityError::Preset(_))
    ));
    assert_eq!(s.readouts(), before);
    assert_eq!(s.ordering_name(), "landmarks-first");
    // Switching preset keeps a named ordering.
    s.set_preset("hub").unwrap();
    assert_eq!(s.readouts().nnz_l, 351);
}

#[test]
fn every_cell_hit_names_itself() {
    let s = state(Preset::Loop, "chronological");
    let (w, h) = (960, 420);
    let lay = layout(&s, w, h, 1.0);
    for (m, matrix) in [(&lay.omega, Matrix::Omega), (&lay.l, Matrix::L)] {
        for r in 0..m.order.len() {
            for c in 0..m.order.len() {
                let f = m.block(r, c).unwrap();
                let hit = hit_test_sparsity(&s, w, h, 1.0, f.x + 0.5 * f.w, f.y + 0.5 * f.h);
                let expected = (matrix == Matrix::Omega || r >= c).then_some(Hover::Cell {
                    matrix,
                    row: m.order[r],
                    col: m.order[c],
                });
                assert_eq!(hit, expected, "{matrix:?} ({r}, {c})");
                if let Some(h) = hit {
                    assert!(s.describe(&h).is_some());
                }
            }
        }
    }
}

#[test]
fn hostile_states_and_sizes_render_without_panicking() {
    let mut s = state(Preset::Apartment, "landmarks-first");
    s.hover = Some(Hover::Cell {
        matrix: Matrix::L,
        row: 10_000,
        col: 3,
    });
    s.selected = Some(usize::MAX);
    s.set_step(usize::MAX);
    for (w, h, dpr) in [
        (0, 0, 0.0),
        (1, 1, f32::NAN),
        (50, 30, 9.0),
        (9000, 10, 1.0),
        (300, 900, 2.0),
    ] {
        let p = render_sparsity(&s, w, h, dpr);
        assert!(p.width() >= 1 && p.height() >= 1);
        let _ = hit_test_sparsity(&s, w, h, dpr, 10.0, 10.0);
    }
    s.hover = Some(Hover::Variable { id: 99_999 });
    assert_eq!(s.describe(&Hover::Variable { id: 99_999 }), None);
    let _ = render_sparsity(&s, 960, 420, 1.0);
}

#[test]
fn rendering_is_a_pure_function_of_state() {
    let mut s = state(Preset::Loop, "min-degree");
    s.set_step(7);
    let a = render_sparsity(&s, 700, 380, 1.5);
    let b = render_sparsity(&s.clone(), 700, 380, 1.5);
    assert_eq!(a.data(), b.data());
}

/// Any scene, not only a preset: an empty one, one pose, a scene without
/// ground truth (drawn at its initial values).
#[test]
fn scenes_from_outside_are_drawn_too() {
    use springs_scenes::presets::chain;
    let empty = SparsityView::from_scene(&chain(0), "empty").unwrap();
    assert_eq!(empty.steps(), 0);
    assert_eq!(empty.readouts().nnz_l, 0);
    assert_eq!(empty.status(), "An empty graph.");
    let _ = render_sparsity(&empty, 960, 420, 1.0);
    assert_eq!(hit_test_sparsity(&empty, 960, 420, 1.0, 500.0, 200.0), None);

    let one = SparsityView::from_scene(&chain(1), "one pose").unwrap();
    assert_eq!(one.readouts().nnz_l, 6);
    let _ = render_sparsity(&one, 960, 420, 1.0);

    let mut scene = chain(12);
    scene.truth = None;
    let mut s = SparsityView::from_scene(&scene, "no truth").unwrap();
    assert_eq!(s.preset(), None);
    s.set_step(3);
    let _ = render_sparsity(&s, 640, 300, 1.0);
    assert_eq!(s.model().variables[5].position, {
        let x = scene.initial.poses[5];
        [x.x(), x.y()]
    });
}
