//! Every number the chapter cites: the exact ones exactly, the calibrated
//! ones within their tolerance (3 %; the flops at the printed digits), and
//! the one unreachable number explained.

use springs_scenes::chapter::{
    chapter_numbers, hub_numbers, worked_example, ChapterNumber, Tolerance, CALIBRATED,
};

fn numbers() -> Vec<ChapterNumber> {
    chapter_numbers().expect("the default scenes solve")
}

/// The rows the calibration does not reach yet (issue 16 item 4): `springs
/// chapter` flags them; `examples/calibrate_search/` is the search to
/// continue (`examples/structure_search/` for the ordering table's rows,
/// see `chapter`'s doc). A row that starts agreeing must leave this list,
/// and one that stops must not join it silently.
const NOT_YET: &[&str] = &[
    "dead reckoning: trajectory RMSE (m)",
    "smoothed: landmark RMSE (m)",
    "mean residual (σ)",
    "worst factor (σ)",
    "room C poses move (m, mean)",
    "landmarks-first: flops",
    "robustness Huber (closures robust): RMSE (m)",
];

#[test]
fn exact_numbers_are_exact() {
    let all = numbers();
    let exact: Vec<_> = all.iter().filter(|n| n.exact).collect();
    // 18 before, and nnz(L) and fill under the three naive orderings.
    assert!(exact.len() >= 24, "{} exact numbers", exact.len());
    for n in exact.iter().filter(|n| !NOT_YET.contains(&n.name.as_str())) {
        assert!(
            (n.ours - n.chapter).abs() <= 1e-9,
            "{}: chapter {} ours {}",
            n.name,
            n.chapter,
            n.ours
        );
    }
}

#[test]
fn only_the_rows_not_yet_calibrated_are_flagged() {
    let off: Vec<String> = numbers()
        .iter()
        .filter(|n| n.note.is_none() && !n.agrees())
        .map(|n| n.name.clone())
        .collect();
    assert_eq!(off, NOT_YET, "rows outside their tolerance");
}

#[test]
fn the_unreachable_numbers_say_why_and_are_few() {
    let all = numbers();
    let noted: Vec<_> = all.iter().filter(|n| n.note.is_some()).collect();
    // GM's weight: the chapter's 2e-5 contradicts its own 34.7σ; minimum
    // degree's 34 k flops its own 2 563 (and so the 22×).
    let names: Vec<&str> = noted.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "min-degree: flops",
            "flops ratio, worst / best ordering",
            "robustness Geman–McClure (closures robust): weight on false factor"
        ],
        "{noted:?}"
    );
    // The bound the notes cite: Σ c² ≥ (Σ c)² / n for the chapter's own
    // nnz(L) over 189 columns, and the ratio it leaves.
    let bound = (2563.0f64 * 2563.0 / 189.0).ceil();
    assert_eq!(bound, 34757.0);
    assert!(bound >= 34500.0 && 743_499.0 / bound < 21.5);
    for n in noted {
        assert!(!n.exact);
        assert!(n.note.is_some_and(|w| w.len() > 40), "{}", n.name);
    }
    let fill = all
        .iter()
        .find(|n| n.name == "min-degree: fill edges")
        .unwrap();
    assert!(fill.ours >= 52.0, "a chordless 55-cycle needs 52 chords");
}

#[test]
fn every_table_row_is_present() {
    let all = numbers();
    let names: Vec<&str> = all.iter().map(|n| n.name.as_str()).collect();
    for must in [
        "J initial",
        "J final",
        "smoothed: trajectory RMSE (m)",
        "landmarks-first: nnz(L)",
        "robustness Geman–McClure (closures robust): false factor residual (σ)",
        "hub first: nnz(L)",
        "worked example: final J",
    ] {
        assert!(names.contains(&must), "{must} missing");
    }
    let unique: std::collections::HashSet<_> = names.iter().collect();
    assert_eq!(unique.len(), names.len(), "names are unique");
}

#[test]
fn worked_example_and_hub_alone() {
    let w = worked_example().unwrap();
    assert!(w.iter().all(|n| n.exact && n.agrees()));
    let h = hub_numbers().unwrap();
    assert!(h.iter().all(ChapterNumber::agrees));
}

#[test]
fn ratios_and_agreement() {
    let n = ChapterNumber {
        name: "x".into(),
        chapter: 2.0,
        ours: 2.05,
        exact: false,
        tolerance: CALIBRATED,
        note: None,
    };
    assert!((n.ratio().unwrap() - 1.025).abs() < 1e-12);
    assert!(n.agrees());
    let off = ChapterNumber {
        ours: 2.07,
        ..n.clone()
    };
    assert!(!off.agrees());
    // "34 k": 33 500 up to 34 499 print the same.
    let kilo = |ours| ChapterNumber {
        chapter: 34e3,
        ours,
        tolerance: Tolerance::Printed { unit: 1e3 },
        ..n.clone()
    };
    assert!(kilo(33_500.0).agrees() && kilo(34_499.0).agrees());
    assert!(!kilo(33_499.0).agrees() && !kilo(34_500.0).agrees());
    let zero = ChapterNumber {
        chapter: 0.0,
        ours: 0.02,
        ..n.clone()
    };
    assert_eq!(zero.ratio(), None);
    assert!(!zero.agrees());
    let exact = ChapterNumber { exact: true, ..n };
    assert!(!exact.agrees());
}

/// What the searches aim at is what `springs chapter` accepts: a value
/// agrees exactly when it lies in its tolerance's interval, at the ends and
/// just outside them, for every tolerance the ordering table uses.
#[test]
fn a_tolerance_interval_is_what_agrees() {
    use springs_scenes::chapter::{FLOPS_PRINTED, ORDERING_TABLE};
    let mut cases = vec![(CALIBRATED, 0.0), (CALIBRATED, 0.4), (FLOPS_PRINTED, 22.0)];
    for row in &ORDERING_TABLE {
        cases.push((FLOPS_PRINTED, row.flops));
        cases.extend(row.nnz_tolerance.map(|t| (t, row.nnz_l)));
        cases.extend(row.fill_tolerance.map(|t| (t, row.fill)));
    }
    assert!(
        cases.len() >= 9,
        "the minimum-degree row has its two tolerances"
    );
    for (tolerance, chapter) in cases {
        let (lo, hi) = tolerance.interval(chapter);
        assert!(lo <= chapter && chapter <= hi, "{tolerance:?} of {chapter}");
        for (ours, inside) in [
            (lo, true),
            (hi, true),
            (0.5 * (lo + hi), true),
            (lo - 1e-6 * (1.0 + lo.abs()), false),
            (hi + 1e-6 * (1.0 + hi.abs()), false),
        ] {
            let n = ChapterNumber {
                name: "row".into(),
                chapter,
                ours,
                exact: false,
                tolerance,
                note: None,
            };
            assert_eq!(n.agrees(), inside, "{tolerance:?} of {chapter}: {ours}");
        }
    }
}

/// The closed forms the structure search prunes with
/// (`springs_scenes::ordering_identities`) hold on the default Apartment:
/// poses-first's nnz(L) and fill are its first sightings' sum,
/// landmarks-first's fill its Σmₜ, and landmarks-first's nnz(L) is nnz(Ω)
/// plus nine entries per fill edge.
#[test]
fn the_naive_orderings_are_two_integers() {
    use springs_scenes::apartment::apartment;
    use springs_scenes::chapter::ordering_table;
    use springs_scenes::ordering_identities::{LoopIncidence, Predicted};
    let scene = apartment(springs_scenes::apartment::DEFAULT_SEED);
    let structure = scene.graph().structure(&scene.initial).unwrap();
    let t = ordering_table(&structure).unwrap();
    let inc = LoopIncidence::of(&scene).expect("every landmark is seen");
    let p = inc.predicted();
    assert_eq!(
        (t[1].nnz_l, t[1].fill_edges),
        (p.poses_first_nnz_l, p.poses_first_fill)
    );
    assert_eq!(
        (t[2].nnz_l, t[2].fill_edges),
        (p.poses_first_nnz_l, p.poses_first_fill)
    );
    assert_eq!(t[3].fill_edges, p.landmarks_first_fill);
    assert_eq!(t[3].nnz_l, t[3].nnz_omega + 9 * t[3].fill_edges);
    assert_eq!(t[3].nnz_l, p.landmarks_first_nnz_l);
    // The chapter's rows, read back through the identities: Σf = 122 and
    // Σm = 428, the Apartment's own.
    assert_eq!((inc.first_sum(), inc.lowest_sum()), (122, 428));
    let chapter = Predicted::of(inc.poses, inc.landmarks, inc.sightings, 122, 428);
    let rows = springs_scenes::chapter::ORDERING_TABLE;
    assert_eq!(chapter.poses_first_nnz_l as f64, rows[2].nnz_l);
    assert_eq!(chapter.poses_first_fill as f64, rows[2].fill);
    assert_eq!(chapter.landmarks_first_fill as f64, rows[3].fill);
    let nnz_lf = t[3].nnz_omega + 9 * chapter.landmarks_first_fill;
    assert_eq!(nnz_lf as f64, rows[3].nnz_l);
    assert_eq!(chapter.landmarks_first_nnz_l as f64, rows[3].nnz_l);
}
