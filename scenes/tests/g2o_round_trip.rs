//! write → read gives back the same data, bit for bit, in both dialects and
//! across them.

mod common;

use common::{assert_same_graph, XorShift};
use springs_scenes::g2o::{
    self, Edge, Format, Information2, Information3, PointVertex, PoseGraphFile, PoseVertex,
    ToroWriteError,
};

/// Numbers that a careless formatter loses.
const TRICKY: [f64; 14] = [
    0.0,
    -0.0,
    0.1,
    1e-300,
    -1e-300,
    5e-324, // smallest subnormal
    f64::MIN_POSITIVE,
    f64::MAX,
    f64::MIN,
    1e16,
    123_456_789.123_456_79,
    std::f64::consts::PI,
    -std::f64::consts::FRAC_PI_2,
    1.0 / 3.0,
];

fn info3(v: [f64; 6]) -> Information3 {
    Information3::from_upper(&v).unwrap()
}

/// A pose-only graph with awkward ids and numbers.
fn poses_only() -> PoseGraphFile {
    let ids = [u64::MAX, 0, 17, 3, 1 << 40];
    let mut f = PoseGraphFile::new(Format::G2o);
    for (i, &id) in ids.iter().enumerate() {
        f.poses.push(PoseVertex {
            id,
            x: TRICKY[i],
            y: TRICKY[i + 5],
            theta: TRICKY[i + 9],
        });
    }
    for (k, w) in ids.windows(2).enumerate() {
        f.edges.push(Edge::Se2 {
            from: w[0],
            to: w[1],
            dx: TRICKY[k + 1],
            dy: TRICKY[13 - k],
            dtheta: -0.0,
            information: info3([1.0, 2.0, 3.0, 4.0, 5.0, 6.0].map(|v| v * TRICKY[k + 2])),
        });
    }
    f.fixed = vec![17, u64::MAX];
    f
}

/// Everything g2o can hold.
fn everything() -> PoseGraphFile {
    let mut f = poses_only();
    f.points.push(PointVertex {
        id: 99,
        x: -0.0,
        y: 1e-300,
    });
    f.edges.push(Edge::Se2Xy {
        pose: 0,
        point: 99,
        x: 0.1,
        y: -5e-324,
        information: Information2::from_upper(&[3.0, -0.0, 1e-300]).unwrap(),
    });
    f.edges.push(Edge::PriorSe2 {
        pose: 3,
        x: 1.0,
        y: 2.0,
        theta: -3.0,
        information: info3([1e6, 0.0, 0.0, 1e6, 0.0, 1e8]),
    });
    f
}

#[test]
fn g2o_to_g2o_is_exact() {
    let f = everything();
    let text = g2o::write_g2o(&f);
    let back = g2o::read(&text).unwrap();
    assert_same_graph(&f, &back);
    assert_eq!(back.format, Format::G2o);
    // And writing again gives the same bytes.
    assert_eq!(g2o::write_g2o(&back), text);
    assert!(text.contains(" -0.0"), "{text}");
    assert!(text.contains(" 1e-300"), "{text}");
    assert!(text.contains(" 5e-324"), "{text}");
}

#[test]
fn toro_to_toro_is_exact() {
    let f = poses_only();
    let text = g2o::write_toro(&f).unwrap();
    assert!(text.starts_with("VERTEX2 "));
    let back = g2o::read(&text).unwrap();
    assert_eq!(back.format, Format::Toro);
    assert_same_graph(&f, &back);
    assert_eq!(g2o::write_toro(&back).unwrap(), text);
}

#[test]
fn g2o_to_toro_to_g2o_is_exact() {
    let f = poses_only();
    let g2o_text = g2o::write_g2o(&f);
    let toro_text = g2o::write_toro(&g2o::read(&g2o_text).unwrap()).unwrap();
    let back = g2o::read(&toro_text).unwrap();
    assert_same_graph(&f, &back);
    assert_eq!(g2o::write_g2o(&back), g2o_text);
}

/// I11..I33 = 1..6 in g2o order must come out of TORO as I11 I12 I22 I33 I13
/// I23 = 1 2 4 6 3 5, and a TORO line written by hand must land in the same
/// matrix as the g2o line.
#[test]
fn toro_reorders_the_information_entries() {
    let g2o_line = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 0 0 0\nEDGE_SE2 0 1 1 2 3 1 2 3 4 5 6\n";
    let f = g2o::read(g2o_line).unwrap();
    let toro = g2o::write_toro(&f).unwrap();
    assert!(
        toro.contains("EDGE2 0 1 1.0 2.0 3.0 1.0 2.0 4.0 6.0 3.0 5.0\n"),
        "{toro}"
    );

    let by_hand =
        g2o::read("VERTEX2 0 0 0 0\nVERTEX2 1 0 0 0\nEDGE2 0 1 1 2 3 1 2 4 6 3 5\n").unwrap();
    let Edge::Se2 { information, .. } = by_hand.edges[0] else {
        panic!("not an SE(2) edge")
    };
    assert_eq!(
        *information.matrix(),
        [[1.0, 2.0, 3.0], [2.0, 4.0, 5.0], [3.0, 5.0, 6.0]]
    );
    assert_eq!(by_hand.edges, f.edges);
}

#[test]
fn toro_refuses_what_it_cannot_hold() {
    let mut f = poses_only();
    f.edges.push(Edge::PriorSe2 {
        pose: 0,
        x: 0.0,
        y: 0.0,
        theta: 0.0,
        information: Information3::identity(),
    });
    assert_eq!(
        g2o::write_toro(&f),
        Err(ToroWriteError::Priors { count: 1 })
    );
    let e = everything();
    assert_eq!(
        g2o::write_toro(&e),
        Err(ToroWriteError::Points { count: 1 })
    );
    assert_eq!(
        g2o::write_toro(&e).unwrap_err().to_string(),
        "TORO 2-D cannot hold the file's 1 point vertices (VERTEX_XY); write it as g2o instead"
    );
    let mut p = poses_only();
    p.edges.push(match everything().edges[4] {
        e @ Edge::Se2Xy { .. } => e,
        _ => unreachable!(),
    });
    assert_eq!(
        g2o::write_toro(&p),
        Err(ToroWriteError::PointEdges { count: 1 })
    );
}

/// Random bit patterns (finite ones) survive both dialects.
#[test]
fn random_finite_numbers_round_trip() {
    let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
    let mut finite = || loop {
        let v = rng.any_f64();
        if v.is_finite() {
            return v;
        }
    };
    let mut f = PoseGraphFile::new(Format::G2o);
    for id in 0..200u64 {
        f.poses.push(PoseVertex {
            id: id * 7919,
            x: finite(),
            y: finite(),
            theta: finite(),
        });
    }
    for id in 1..200u64 {
        let m = [finite(), finite(), finite(), finite(), finite(), finite()];
        f.edges.push(Edge::Se2 {
            from: (id - 1) * 7919,
            to: id * 7919,
            dx: finite(),
            dy: finite(),
            dtheta: finite(),
            information: info3(m),
        });
    }
    let back = g2o::read(&g2o::write_g2o(&f)).unwrap();
    assert_same_graph(&f, &back);
    let back = g2o::read(&g2o::write_toro(&f).unwrap()).unwrap();
    assert_same_graph(&f, &back);
}

#[test]
fn fix_ids_are_deduplicated_in_first_mention_order() {
    let f = g2o::read("VERTEX_SE2 5 0 0 0\nVERTEX_SE2 2 0 0 0\nFIX 5 2 5\nFIX 2\n").unwrap();
    assert_eq!(f.fixed, vec![5, 2]);
    assert!(f.has_gauge());
    assert_eq!(g2o::write_g2o(&f).matches("FIX").count(), 2);
}
