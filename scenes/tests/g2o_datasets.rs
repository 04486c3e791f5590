//! The shared benchmark files: counts, dialect, and exact round trips.
//! The files are in `tests/datasets/`; a missing one fails.

mod common;

use std::time::Instant;

use common::{assert_same_graph, dataset};
use springs_scenes::g2o::{self, Edge, Format};

fn check(name: &str, poses: usize, edges: usize) {
    let path = dataset(name);
    let start = Instant::now();
    let f = g2o::read_file(&path).unwrap();
    eprintln!("{name}: read_file in {:?} (this profile)", start.elapsed());
    assert_eq!(f.format, Format::G2o);
    assert_eq!(f.poses.len(), poses);
    assert_eq!(f.edges.len(), edges);
    assert!(f.points.is_empty());
    assert!(f.unknown_tags.is_empty());
    assert!(!f.has_gauge(), "neither file carries FIX or a prior");
    assert!(f.edges.iter().all(|e| matches!(e, Edge::Se2 { .. })));
    assert_eq!(f.first_pose().map(|p| p.id), Some(0));

    // The string reader and the stream reader agree.
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(g2o::read(&text).unwrap(), f);

    // Exact round trips through both dialects.
    let back = g2o::read(&g2o::write_g2o(&f)).unwrap();
    assert_same_graph(&f, &back);
    let toro = g2o::read(&g2o::write_toro(&f).unwrap()).unwrap();
    assert_eq!(toro.format, Format::Toro);
    assert_same_graph(&f, &toro);
}

#[test]
fn m3500() {
    check("M3500.g2o", 3500, 5453);
}

#[test]
fn city10000() {
    check("city10000.g2o", 10000, 20687);
}
