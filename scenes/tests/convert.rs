//! The converter: ids, conventions (each residual checked by hand), the
//! gauge, errors with their lines, and writing an estimate back.

use nalgebra::{Matrix3, Vector3};
use springs_scenes::g2o::{
    self, ConvertErrorKind, Edge, FactorSource, Format, Information2, Information3, PointVertex,
    PoseGraphFile, PoseVertex, VertexKind, WriteBackError, ANCHOR_SIGMA, FIX_SIGMA,
};
use springs_solver::factors::FactorModel;
use springs_solver::noise::NoiseError;
use springs_solver::optimizer::{levenberg_marquardt, LmConfig};
use springs_solver::{Key, LieGroup, Se2};

fn convert(text: &str) -> g2o::Converted {
    g2o::to_factor_graph(&g2o::read(text).unwrap()).unwrap()
}

fn convert_err(text: &str) -> g2o::ConvertError {
    g2o::to_factor_graph(&g2o::read(text).unwrap()).unwrap_err()
}

const INFO: &str = "100 0 0 100 0 1000";

#[test]
fn ids_map_densely_in_file_order() {
    let c = convert(&format!(
        "VERTEX_SE2 900 0 0 0\n\
         VERTEX_XY 5 3 4\n\
         VERTEX_SE2 18446744073709551615 1 0 0\n\
         VERTEX_SE2 7 2 0 0\n\
         EDGE_SE2 900 18446744073709551615 1 0 0 {INFO}\n\
         EDGE_SE2 18446744073709551615 7 1 0 0 {INFO}\n\
         EDGE_SE2_XY 7 5 1 4 10 0 10\n"
    ));
    let ids = &c.conversion.ids;
    assert_eq!(ids.poses, vec![900, u64::MAX, 7]);
    assert_eq!(ids.points, vec![5]);
    assert_eq!(ids.key(u64::MAX), Some(Key::Pose(1)));
    assert_eq!(ids.key(5), Some(Key::Landmark(0)));
    assert_eq!(ids.key(6), None);
    assert_eq!(ids.id(Key::Pose(2)), Some(7));
    assert_eq!(ids.id(Key::Landmark(0)), Some(5));
    assert_eq!(ids.id(Key::Landmark(1)), None);
    assert_eq!(ids.id(Key::Scalar(0)), None);
    assert_eq!(c.values.poses.len(), 3);
    assert_eq!(c.values.landmarks[0], nalgebra::Vector2::new(3.0, 4.0));
    // Three edges and the anchor on the first pose in file order.
    assert_eq!(c.graph.len(), 4);
    assert_eq!(c.conversion.anchored, Some(900));
    let lines: Vec<_> = c.conversion.sources.to_vec();
    assert_eq!(
        lines,
        vec![
            FactorSource::Edge { index: 0, line: 5 },
            FactorSource::Edge { index: 1, line: 6 },
            FactorSource::Edge { index: 2, line: 7 },
            FactorSource::Anchor { id: 900 },
        ]
    );
    // The file's initial values satisfy every measurement.
    assert!(c.graph.cost(&c.values) < 1e-20);
}

/// EDGE_SE2 is pose j in frame i: r = Log(z⁻¹ xᵢ⁻¹ xⱼ), cost ½ rᵀΛr.
#[test]
fn se2_edge_residual_by_hand() {
    let (xi, xj) = (Se2::new(1.0, 2.0, 0.3), Se2::new(2.5, 1.0, -0.4));
    let z = Se2::new(1.2, -0.9, -0.6);
    let text = format!(
        "VERTEX_SE2 0 {} {} {}\nVERTEX_SE2 1 {} {} {}\n\
         EDGE_SE2 0 1 {} {} {} 40 3 1 50 2 700\nFIX 0\n",
        xi.x(),
        xi.y(),
        xi.theta(),
        xj.x(),
        xj.y(),
        xj.theta(),
        z.x(),
        z.y(),
        z.theta()
    );
    let c = convert(&text);
    let r: Vector3<f64> = z.inverse().compose(&xi.inverse()).compose(&xj).log();
    let info = Matrix3::new(40.0, 3.0, 1.0, 3.0, 50.0, 2.0, 1.0, 2.0, 700.0);
    let expect = 0.5 * (r.transpose() * info * r)[0];
    let got = c.graph.factors()[0].cost(&c.values);
    assert!((got - expect).abs() < 1e-12 * expect, "{got} vs {expect}");
    assert!(matches!(
        c.graph.factors()[0].model,
        FactorModel::Between(_)
    ));
}

/// EDGE_SE2_XY is the point in the pose's body frame.
#[test]
fn point_edge_residual_by_hand() {
    let x = Se2::new(1.0, 1.0, std::f64::consts::FRAC_PI_2);
    // World point (1, 3) is 2 m straight ahead of a pose facing +y.
    let text = format!(
        "VERTEX_SE2 0 {} {} {}\nVERTEX_XY 1 1 3\n\
         EDGE_SE2_XY 0 1 2.1 0.2 4 0 9\n",
        x.x(),
        x.y(),
        x.theta()
    );
    let c = convert(&text);
    // r = Rᵀ(m − t) − z = (2, 0) − (2.1, 0.2).
    let expect = 0.5 * (4.0 * 0.01 + 9.0 * 0.04);
    let got = c.graph.factors()[0].cost(&c.values);
    assert!((got - expect).abs() < 1e-12, "{got} vs {expect}");
}

#[test]
fn prior_edge_is_a_pose_prior_and_sets_the_gauge() {
    let c = convert(&format!(
        "VERTEX_SE2 3 0.1 0 0\nVERTEX_SE2 4 1 0 0\n\
         EDGE_SE2 3 4 1 0 0 {INFO}\nEDGE_PRIOR_SE2 3 0 0 0 {INFO}\n"
    ));
    assert_eq!(c.conversion.anchored, None);
    assert_eq!(c.graph.len(), 2);
    assert!(matches!(
        c.graph.factors()[1].model,
        FactorModel::PosePrior(_)
    ));
    // r = Log(z⁻¹ x) = (0.1, 0, 0): ½·100·0.01.
    assert!((c.graph.factors()[1].cost(&c.values) - 0.5).abs() < 1e-12);
    assert!(c.conversion.notes.iter().all(|n| !n.contains("anchored")));
}

#[test]
fn a_file_without_gauge_gets_the_documented_anchor() {
    let c = convert(&format!(
        "VERTEX_SE2 10 1 2 0.5\nVERTEX_SE2 2 2 2 0.5\nEDGE_SE2 10 2 1 0 0 {INFO}\n"
    ));
    assert_eq!(ANCHOR_SIGMA, 1e-3);
    let Some(FactorModel::PosePrior(p)) = c.graph.factors().last().map(|f| &f.model) else {
        panic!("the anchor is a pose prior");
    };
    assert_eq!(p.pose(), 0);
    assert_eq!(p.mean, Se2::new(1.0, 2.0, 0.5));
    assert!((p.noise.information() - Matrix3::identity() * 1e6).norm() < 1e-6);
    assert!(
        c.conversion.notes[0].contains("vertex 10"),
        "{:?}",
        c.conversion.notes
    );
    assert!(
        c.conversion.notes[0].contains("σ = 1e-3"),
        "{:?}",
        c.conversion.notes
    );
}

#[test]
fn fix_is_a_stiff_prior_and_holds_the_vertex() {
    let text = format!(
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.3 0.2 0.1\nVERTEX_XY 9 2 1\n\
         EDGE_SE2 0 1 1 0 0 {INFO}\nEDGE_SE2_XY 1 9 1 1 100 0 100\n\
         EDGE_PRIOR_SE2 1 1.5 0 0 {INFO}\nFIX 0 9\n"
    );
    let c = convert(&text);
    assert_eq!(FIX_SIGMA, 1e-6);
    let fixes: Vec<_> = c
        .conversion
        .sources
        .iter()
        .filter(|s| matches!(s, FactorSource::Fix { .. }))
        .collect();
    assert_eq!(
        fixes,
        [&FactorSource::Fix { id: 0 }, &FactorSource::Fix { id: 9 }]
    );
    assert!(matches!(
        c.graph.factors()[3].model,
        FactorModel::PosePrior(_)
    ));
    assert!(matches!(
        c.graph.factors()[4].model,
        FactorModel::LandmarkPrior(_)
    ));
    assert!(c.conversion.notes.iter().any(|n| n.contains("FIX")));
    let s = levenberg_marquardt(&c.graph, c.values.clone(), &LmConfig::default()).unwrap();
    // The free pose moves; the fixed ones stay within ~σ_fix·(residual in σ).
    assert!((s.values.poses[1].x() - c.values.poses[1].x()).abs() > 0.01);
    assert!(s.values.poses[0].local(&c.values.poses[0]).norm() < 1e-4);
    assert!((s.values.landmarks[0] - c.values.landmarks[0]).norm() < 1e-4);
}

#[test]
fn toro_converts_like_g2o() {
    let g = convert(
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1.1 0.1 0.05 10 2 3 20 5 90\n",
    );
    let t = convert("VERTEX2 0 0 0 0\nVERTEX2 1 1 0 0\nEDGE2 0 1 1.1 0.1 0.05 10 2 20 90 3 5\n");
    assert_eq!(g.graph, t.graph);
    assert_eq!(g.values, t.values);
}

#[test]
fn bad_information_names_the_line() {
    // Indefinite: eigenvalues of [[1, 2], [2, 1]] are 3 and −1.
    let e = convert_err(&format!(
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n# a comment\n\
         EDGE_SE2 0 1 1 0 0 {INFO}\nEDGE_SE2 0 1 1 0 0 1 2 0 1 0 1\n"
    ));
    assert_eq!(e.line, 5);
    assert_eq!(e.edge, Some(1));
    assert_eq!(
        e.kind,
        ConvertErrorKind::Information {
            tag: "EDGE_SE2",
            error: NoiseError::NotPositiveDefinite { pivot: 1 }
        }
    );
    assert!(e
        .to_string()
        .starts_with("line 5: EDGE_SE2 information matrix refused"));
    // A zero information on a point edge, in TORO too.
    let e = convert_err("VERTEX_SE2 0 0 0 0\nVERTEX_XY 1 1 0\nEDGE_SE2_XY 0 1 1 0 0 0 0\n");
    assert_eq!((e.line, e.edge), (3, Some(0)));
    assert!(matches!(
        e.kind,
        ConvertErrorKind::Information {
            tag: "EDGE_SE2_XY",
            ..
        }
    ));
    let e = convert_err("VERTEX2 0 0 0 0\nVERTEX2 1 1 0 0\nEDGE2 0 1 1 0 0 1 0 1 -1 0 0\n");
    assert!(matches!(
        e.kind,
        ConvertErrorKind::Information { tag: "EDGE2", .. }
    ));
    let e = convert_err("VERTEX_SE2 0 0 0 0\nEDGE_PRIOR_SE2 0 0 0 0 0 0 0 0 0 0\n");
    assert_eq!(e.line, 2);
}

#[test]
fn self_loops_are_refused_with_their_line() {
    let e = convert_err(&format!(
        "VERTEX_SE2 4 0 0 0\n\n\nEDGE_SE2 4 4 0 0 0 {INFO}\n"
    ));
    assert_eq!(e.line, 4);
    assert_eq!(
        e.kind,
        ConvertErrorKind::SelfLoop {
            tag: "EDGE_SE2",
            id: 4
        }
    );
    assert_eq!(
        e.to_string(),
        "line 4: EDGE_SE2 joins vertex 4 to itself; such an edge constrains nothing and is refused"
    );
}

fn pose(id: u64) -> PoseVertex {
    PoseVertex {
        id,
        x: id as f64,
        y: 0.0,
        theta: 0.0,
    }
}

fn se2(from: u64, to: u64, dx: f64) -> Edge {
    Edge::Se2 {
        from,
        to,
        dx,
        dy: 0.0,
        dtheta: 0.0,
        information: Information3::identity(),
    }
}

#[test]
fn hand_built_files_fail_cleanly() {
    let mut f = PoseGraphFile::new(Format::G2o);
    f.poses = vec![pose(0), pose(1)];
    f.points = vec![PointVertex {
        id: 5,
        x: 0.0,
        y: 0.0,
    }];

    let mut bad = f.clone();
    bad.edges = vec![se2(0, 1, f64::NAN)];
    let e = g2o::to_factor_graph(&bad).unwrap_err();
    assert_eq!(
        (e.line, e.edge),
        (0, Some(0)),
        "no lines for a hand-built file"
    );
    assert!(matches!(
        e.kind,
        ConvertErrorKind::NonFinite {
            tag: "EDGE_SE2",
            field: "dx",
            ..
        }
    ));
    assert!(
        e.to_string()
            .starts_with("edge 0: EDGE_SE2 field 'dx' is NaN"),
        "{e}"
    );

    bad.edges = vec![se2(0, 3, 1.0)];
    let e = g2o::to_factor_graph(&bad).unwrap_err();
    assert_eq!(
        e.kind,
        ConvertErrorKind::MissingVertex {
            tag: "EDGE_SE2",
            id: 3
        }
    );

    bad.edges = vec![se2(0, 5, 1.0)];
    let e = g2o::to_factor_graph(&bad).unwrap_err();
    assert_eq!(
        e.kind,
        ConvertErrorKind::WrongVertexKind {
            tag: "EDGE_SE2",
            id: 5,
            expected: VertexKind::Pose,
            found: VertexKind::Point
        }
    );

    bad.edges = vec![Edge::Se2Xy {
        pose: 5,
        point: 1,
        x: 0.0,
        y: 0.0,
        information: Information2::identity(),
    }];
    assert!(g2o::to_factor_graph(&bad).is_err());

    let mut dup = f.clone();
    dup.points[0].id = 1;
    let e = g2o::to_factor_graph(&dup).unwrap_err();
    assert_eq!(e.kind, ConvertErrorKind::DuplicateVertex { id: 1 });
    assert_eq!(e.to_string(), "vertex 1 is defined twice");

    let mut nan = f.clone();
    nan.poses[1].theta = f64::INFINITY;
    let e = g2o::to_factor_graph(&nan).unwrap_err();
    assert_eq!(e.kind, ConvertErrorKind::NonFiniteVertex { id: 1 });

    let mut fix = f.clone();
    fix.fixed = vec![77];
    let e = g2o::to_factor_graph(&fix).unwrap_err();
    assert_eq!(
        e.kind,
        ConvertErrorKind::MissingVertex { tag: "FIX", id: 77 }
    );

    // An asymmetric matrix cannot come from a file, but Information::new
    // refuses it too, so only PD-ness reaches the noise model.
    assert!(Information3::new([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).is_none());
}

#[test]
fn notes_name_what_the_solver_will_refuse() {
    let c = convert(&format!(
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 5 0 0\nVERTEX_SE2 3 6 0 0\n\
         VERTEX_SE2 4 9 9 0\nEDGE_SE2 0 1 1 0 0 {INFO}\nEDGE_SE2 2 3 1 0 0 {INFO}\n\
         VERTEX_SE3:QUAT 8 0 0 0 0 0 0 1\n"
    ));
    let notes = c.conversion.notes.join("\n");
    assert!(
        notes.contains("anchored the first pose (vertex 0)"),
        "{notes}"
    );
    assert!(
        notes.contains("skipped 1 line(s) tagged VERTEX_SE3:QUAT"),
        "{notes}"
    );
    assert!(
        notes.contains("1 vertex(es) are in no edge (first: vertex 4)"),
        "{notes}"
    );
    assert!(
        notes.contains("1 connected part(s) have no prior or FIX (one contains vertex 2)"),
        "{notes}"
    );
    // …and the solver indeed refuses, naming a key the id map translates.
    let err = levenberg_marquardt(&c.graph, c.values.clone(), &LmConfig::default()).unwrap_err();
    let key = match err {
        springs_solver::SolverError::Unconstrained { key }
        | springs_solver::SolverError::MissingPrior { key } => key,
        other => panic!("{other}"),
    };
    assert!(matches!(c.conversion.ids.id(key), Some(2..=4)));
}

#[test]
fn write_back_keeps_ids_and_edges() {
    let text = format!(
        "VERTEX_SE2 42 0 0 0\nVERTEX_SE2 7 0.9 0.1 0.05\nVERTEX_XY 3 2 2\n\
         EDGE_SE2 42 7 1 0 0 {INFO}\nEDGE_SE2_XY 7 3 1 2 100 0 100\nFIX 42\n"
    );
    let file = g2o::read(&text).unwrap();
    let c = g2o::to_factor_graph(&file).unwrap();
    let s = levenberg_marquardt(&c.graph, c.values.clone(), &LmConfig::default()).unwrap();
    let out = g2o::write_back(&file, &c.conversion, &s.values).unwrap();
    assert_eq!(out.poses.iter().map(|p| p.id).collect::<Vec<_>>(), [42, 7]);
    assert_eq!(out.points[0].id, 3);
    assert_eq!(out.edges, file.edges);
    assert_eq!(out.fixed, file.fixed);
    assert!((out.poses[1].x - 1.0).abs() < 1e-6, "{:?}", out.poses[1]);
    // Written and read back, the estimate is a minimum: LM has nothing to do.
    let again = g2o::to_factor_graph(&g2o::read(&g2o::write_g2o(&out)).unwrap()).unwrap();
    assert!((c.graph.cost(&again.values) - s.report.final_cost()).abs() < 1e-12);

    // Headings come back wrapped to (−π, π].
    let mut turned = s.values.clone();
    turned.poses[1] = Se2::new(1.0, 0.0, 3.0 * std::f64::consts::PI);
    let out = g2o::write_back(&file, &c.conversion, &turned).unwrap();
    assert!((out.poses[1].theta - std::f64::consts::PI).abs() < 1e-12);

    let mut short = s.values.clone();
    short.landmarks.clear();
    assert_eq!(
        g2o::write_back(&file, &c.conversion, &short),
        Err(WriteBackError::Shape {
            poses: 2,
            points: 0,
            expected_poses: 2,
            expected_points: 1
        })
    );
    let mut other = file.clone();
    other.poses[0].id = 43;
    assert_eq!(
        g2o::write_back(&other, &c.conversion, &s.values),
        Err(WriteBackError::OtherFile)
    );
    let mut nan = s.values.clone();
    nan.landmarks[0].x = f64::NAN;
    assert_eq!(
        g2o::write_back(&file, &c.conversion, &nan),
        Err(WriteBackError::NonFinite { id: 3 })
    );
    assert!(!WriteBackError::OtherFile.to_string().is_empty());
}
