//! Every number the chapter cites: the exact ones exactly, the calibrated
//! ones within ±25 %, and the unreachable ones explained.

use springs_scenes::chapter::{chapter_numbers, hub_numbers, worked_example, ChapterNumber};

fn numbers() -> Vec<ChapterNumber> {
    chapter_numbers().expect("the default scenes solve")
}

#[test]
fn exact_numbers_are_exact() {
    let all = numbers();
    let exact: Vec<_> = all.iter().filter(|n| n.exact).collect();
    assert!(exact.len() >= 18, "{} exact numbers", exact.len());
    for n in exact {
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
fn calibrated_numbers_are_within_a_quarter() {
    let mut off = Vec::new();
    for n in numbers().iter().filter(|n| !n.exact && n.note.is_none()) {
        if !n.agrees() {
            off.push(format!("{}: chapter {} ours {}", n.name, n.chapter, n.ours));
        }
    }
    assert!(off.is_empty(), "outside ±25 %:\n{}", off.join("\n"));
}

#[test]
fn the_unreachable_numbers_say_why_and_are_few() {
    let all = numbers();
    let noted: Vec<_> = all.iter().filter(|n| n.note.is_some()).collect();
    // GM's weight, and the robust kernels' residual and weight on the false
    // factor under w15.1's scope (Huber, Cauchy, GM's residual).
    assert_eq!(noted.len(), 6, "{noted:?}");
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
        "robustness Geman–McClure: false factor residual (σ)",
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
        ours: 2.4,
        exact: false,
        note: None,
    };
    assert_eq!(n.ratio(), Some(1.2));
    assert!(n.agrees());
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
