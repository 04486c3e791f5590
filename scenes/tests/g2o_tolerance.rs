//! What the reader tolerates: comments, blank lines, CRLF, tabs, old tag
//! spellings, unknown tags — and that the string and stream readers agree.

use springs_scenes::g2o::{self, Edge, Format};

#[test]
fn comments_blank_lines_crlf_and_tabs() {
    let text = "# header\r\n\r\n   \r\nVERTEX_SE2\t0  0.5\t\t-1   2 # trailing comment\r\n\
                \tVERTEX_SE2 1 0 0 0\r\n#VERTEX_SE2 2 0 0 0\r\n\
                EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\r\n\x0c\r\n";
    let f = g2o::read(text).unwrap();
    assert_eq!(f.poses.len(), 2);
    assert_eq!(
        (f.poses[0].x, f.poses[0].y, f.poses[0].theta),
        (0.5, -1.0, 2.0)
    );
    assert_eq!(f.edges.len(), 1);
    assert_eq!(g2o::read_from(text.as_bytes()).unwrap(), f);
}

#[test]
fn no_final_newline() {
    let f = g2o::read("VERTEX_SE2 0 0 0 0\nVERTEX_XY 1 2 3").unwrap();
    assert_eq!(f.points.len(), 1);
    assert_eq!(
        g2o::read_from(&b"VERTEX_SE2 0 0 0 0\nVERTEX_XY 1 2 3"[..]).unwrap(),
        f
    );
}

#[test]
fn old_spellings_are_read_and_new_ones_written() {
    let text = "VERTEX_SE2 0 0 0 0\nVERTEX_POINT_XY 1 2 3\nEDGE_SE2_POINT_XY 0 1 2 3 10 0 10\n";
    let f = g2o::read(text).unwrap();
    assert!(matches!(
        f.edges[0],
        Edge::Se2Xy {
            pose: 0,
            point: 1,
            ..
        }
    ));
    let out = g2o::write_g2o(&f);
    assert!(out.contains("VERTEX_XY 1 2.0 3.0\n"), "{out}");
    assert!(
        out.contains("EDGE_SE2_XY 0 1 2.0 3.0 10.0 0.0 10.0\n"),
        "{out}"
    );
}

#[test]
fn unknown_tags_are_counted_in_first_seen_order() {
    let text = "PARAMS_SE2OFFSET 0 0 0 0\nVERTEX_SE2 0 0 0 0\nVERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\n\
                PARAMS_SE2OFFSET 1\nvertex_se2 2 0 0 0\nPARAMS_SE2OFFSET\n";
    let f = g2o::read(text).unwrap();
    assert_eq!(
        f.unknown_tags,
        vec![
            ("PARAMS_SE2OFFSET".to_owned(), 3),
            ("VERTEX_SE3:QUAT".to_owned(), 1),
            // Tags are case-sensitive, as in g2o.
            ("vertex_se2".to_owned(), 1),
        ]
    );
    assert_eq!(f.unknown_line_count(), 5);
    assert_eq!(f.poses.len(), 1);
}

#[test]
fn priors_and_fix_give_a_gauge() {
    let base = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
    assert!(!g2o::read(base).unwrap().has_gauge());
    assert!(g2o::read(&format!("{base}FIX 1\n")).unwrap().has_gauge());
    let with_prior = format!("{base}EDGE_PRIOR_SE2 1 1 0 0 1e6 0 0 1e6 0 1e6\n");
    let f = g2o::read(&with_prior).unwrap();
    assert!(f.has_gauge());
    assert_eq!(f.first_pose().map(|p| p.id), Some(0));
    let Edge::PriorSe2 { information, .. } = f.edges[1] else {
        panic!("{:?}", f.edges[1])
    };
    assert!(information.is_positive_definite());
}

#[test]
fn ids_need_not_be_dense_or_sorted() {
    let f = g2o::read(
        "VERTEX2 18446744073709551615 0 0 0\nVERTEX2 42 1 0 0\nEDGE2 42 18446744073709551615 1 0 0 1 0 1 1 0 0\n",
    )
    .unwrap();
    assert_eq!(f.format, Format::Toro);
    assert_eq!(f.poses[0].id, u64::MAX);
    assert!(matches!(
        f.edges[0],
        Edge::Se2 {
            from: 42,
            to: u64::MAX,
            ..
        }
    ));
}

#[test]
fn number_spellings_rust_accepts() {
    let f = g2o::read("VERTEX_SE2 +3 +1.5 .5 -2.E-3\n").unwrap();
    let p = f.poses[0];
    assert_eq!((p.id, p.x, p.y, p.theta), (3, 1.5, 0.5, -2e-3));
}
