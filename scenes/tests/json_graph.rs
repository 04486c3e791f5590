//! The JSON graph format: exact round trips beside g2o, and bad JSON
//! answered like bad g2o — an error naming where, never a panic.
#![cfg(feature = "serde")]

mod common;

use common::dataset;
use springs_scenes::g2o::{self, Format, PoseGraphFile};
use springs_scenes::json::{self, JsonGraphError, Problem};
use springs_scenes::{apartment, presets};

/// J at the converted values, bit for bit.
fn cost_bits(file: &PoseGraphFile) -> u64 {
    let c = g2o::to_factor_graph(file).unwrap();
    c.graph.cost(&c.values).to_bits()
}

/// g2o → JSON → graph → JSON is a fixed point, the file's numbers and the
/// graph's J are the same bits.
fn round_trip(name: &str, file: &PoseGraphFile) {
    let text = json::write_json(file);
    let back = json::read(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(back.poses, file.poses, "{name}");
    assert_eq!(back.points, file.points, "{name}");
    assert_eq!(back.edges, file.edges, "{name}");
    assert_eq!(back.fixed, file.fixed, "{name}");
    assert_eq!(back.format, Format::G2o);
    assert_eq!(json::write_json(&back), text, "{name}");
    assert_eq!(cost_bits(&back), cost_bits(file), "{name}");
    // And the same bits through g2o text once more.
    let via_g2o = g2o::read(&g2o::write_g2o(&back)).unwrap();
    assert_eq!(json::write_json(&via_g2o), text, "{name}");
}

#[test]
fn benchmark_files_round_trip_bit_for_bit() {
    for name in ["INTEL.g2o", "MITb.g2o", "M3500.g2o"] {
        let file = g2o::read_file(dataset(name)).unwrap();
        round_trip(name, &file);
    }
}

#[test]
fn scenes_with_landmarks_priors_and_awkward_numbers_round_trip() {
    let scene = apartment::apartment(42);
    let file = g2o::from_factor_graph(scene.graph(), &scene.initial).unwrap();
    assert!(!file.points.is_empty());
    round_trip("apartment", &file);
    let hub = presets::by_name("hub").unwrap();
    round_trip(
        "hub",
        &g2o::from_factor_graph(hub.graph(), &hub.initial).unwrap(),
    );
    let text = "\
VERTEX_SE2 7 -0.0 1e-300 3.141592653589793
VERTEX_SE2 9 0.1 0.2 -3.0
VERTEX_XY 11 5e-324 -1.7976931348623157e308
EDGE_SE2 7 9 0.30000000000000004 -0.0 1e-7 1e10 -0.0 0 1e10 0 2.5
EDGE_SE2_XY 9 11 1 2 3 0.5 4
EDGE_PRIOR_SE2 7 0 0 0 1 0 0 1 0 1
FIX 7
";
    let file = g2o::read(text).unwrap();
    let back = json::read(&json::write_json(&file)).unwrap();
    assert_eq!(back.poses[0].x.to_bits(), (-0.0f64).to_bits());
    assert_eq!(back.points[0].x, 5e-324);
    assert_eq!(back.edges, file.edges);
    assert_eq!(back.fixed, vec![7]);
}

const GOOD: &str = r#"{
  "version": 1,
  "poses": [
    {"id":0,"x":0.0,"y":0.0,"theta":0.0},
    {"id":1,"x":1.0,"y":0.0,"theta":0.1}
  ],
  "landmarks": [{"id":2,"x":1.0,"y":1.0}],
  "factors": [
    {"type":"between","from":0,"to":1,"measurement":[1.0,0.0,0.1],"information":[[100.0,0.0,0.0],[0.0,100.0,0.0],[0.0,0.0,1000.0]]},
    {"type":"point","pose":1,"landmark":2,"measurement":[0.0,1.0],"information":[[10.0,1.0],[1.0,10.0]]},
    {"type":"prior","pose":0,"measurement":[0.0,0.0,0.0],"information":[[1e6,0.0,0.0],[0.0,1e6,0.0],[0.0,0.0,1e6]]}
  ]
}"#;

fn refused(text: &str) -> String {
    json::read(text).unwrap_err().to_string()
}

#[test]
fn the_readme_example_reads_and_solves_as_its_g2o_twin() {
    let file = json::read(GOOD).unwrap();
    assert_eq!((file.poses.len(), file.points.len()), (2, 1));
    assert!(file.has_gauge());
    let twin = g2o::read(
        "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0.1\nVERTEX_XY 2 1 1\n\
         EDGE_SE2 0 1 1 0 0.1 100 0 0 100 0 1000\nEDGE_SE2_XY 1 2 0 1 10 1 10\n\
         EDGE_PRIOR_SE2 0 0 0 0 1e6 0 0 1e6 0 1e6\n",
    )
    .unwrap();
    assert_eq!(file.edges, twin.edges);
    assert_eq!(cost_bits(&file), cost_bits(&twin));
    // Without a prior the converter anchors the first pose, as for g2o.
    let c = g2o::to_factor_graph(
        &json::read(r#"{"version":1,"poses":[{"id":4,"x":0,"y":0,"theta":0}]}"#).unwrap(),
    )
    .unwrap();
    assert_eq!(c.conversion.anchored, Some(4));
}

#[test]
fn a_bad_value_is_named_by_its_field_path() {
    let cases = [
        (
            GOOD.replace("[[10.0,1.0],[1.0,10.0]]", "[[10.0,1.0],[2.0,10.0]]"),
            "factors[1].information: not symmetric ([0][1] ≠ [1][0])",
        ),
        (
            GOOD.replace("[[10.0,1.0],[1.0,10.0]]", "[[1.0,2.0],[2.0,1.0]]"),
            "factors[1].information: not positive definite",
        ),
        (
            GOOD.replace("\"from\":0,\"to\":1", "\"from\":0,\"to\":5"),
            "factors[0].to: 5 is not the id of any pose",
        ),
        (
            GOOD.replace("\"landmark\":2", "\"landmark\":1"),
            "factors[1].landmark: 1 is not the id of any landmark",
        ),
        (
            GOOD.replace("\"from\":0,\"to\":1", "\"from\":1,\"to\":1"),
            "factors[0].to: joins pose 1 to itself",
        ),
        (
            GOOD.replace("{\"id\":2,", "{\"id\":1,"),
            "landmarks[0].id: id 1 is defined twice",
        ),
        (
            GOOD.replace("\"version\": 1", "\"version\": 2"),
            "version: version 2 is not one this reader speaks",
        ),
        (
            GOOD.replace("]\n}", "],\n  \"fixed\": [9]\n}"),
            "fixed[0]: 9 is not the id of any pose or landmark",
        ),
    ];
    for (text, expected) in cases {
        assert_ne!(text, GOOD, "{expected}");
        let message = refused(&text);
        assert!(
            message.starts_with(expected),
            "{message}\nexpected {expected}"
        );
        assert!(matches!(
            json::read(&text),
            Err(JsonGraphError::Field { .. })
        ));
    }
    let Err(JsonGraphError::Field { path, problem }) =
        json::read(&GOOD.replace("[[10.0,1.0],[1.0,10.0]]", "[[10.0,1.0],[2.0,10.0]]"))
    else {
        panic!("a field error");
    };
    assert_eq!(path, "factors[1].information");
    assert_eq!(problem, Problem::NotSymmetric { row: 0, col: 1 });
}

#[test]
fn bad_json_is_named_by_line_and_column() {
    let cases = [
        ("", "line 1 column 0: EOF while parsing a value"),
        ("{\"version\": 1,\n \"poses\": [}", "line 2 column 12:"),
        (
            "{\"version\":1,\"poses\":[{\"id\":0,\"x\":0,\"y\":0}]}",
            "line 1 column 42: missing field `theta`",
        ),
        (
            "{\"version\":1,\"poses\":[],\"edges\":[]}",
            "line 1 column 31: unknown field `edges`",
        ),
        (
            "{\"version\":1,\"poses\":[{\"id\":0,\"x\":1e999,\"y\":0,\"theta\":0}]}",
            "line 1 column 39: number out of range",
        ),
        (
            "{\"version\":1,\"poses\":[{\"id\":-1,\"x\":0,\"y\":0,\"theta\":0}]}",
            "line 1 column 30: invalid value: integer `-1`, expected u64",
        ),
        (
            "[1,2]",
            "line 1 column 4: invalid type: integer `2`, expected a sequence",
        ),
    ];
    for (text, expected) in cases {
        let message = refused(text);
        assert!(
            message.starts_with(expected),
            "{message}\nexpected {expected}"
        );
        assert!(
            matches!(json::read(text), Err(JsonGraphError::Syntax { .. })),
            "{text}"
        );
    }
    // Inside a factor, the shape is named by the factor's index.
    let bad_type = GOOD.replace("\"type\":\"point\"", "\"type\":\"range\"");
    assert!(
        refused(&bad_type).starts_with("factors[1]: unknown variant `range`"),
        "{}",
        refused(&bad_type)
    );
    let short = GOOD.replace("[1.0,0.0,0.1]", "[1.0,0.0]");
    assert_eq!(
        refused(&short),
        "factors[0]: invalid length 2, expected an array of length 3"
    );
    let missing = GOOD.replace("\"from\":0,", "");
    assert_eq!(refused(&missing), "factors[0]: missing field `from`");
}

#[test]
fn no_prefix_and_no_nesting_panics() {
    // Every cut of a good document is an error or (the whole) a graph.
    for end in 0..GOOD.len() {
        if GOOD.is_char_boundary(end) {
            let _ = json::read(&GOOD[..end]);
        }
    }
    let deep = "[".repeat(100_000);
    assert!(json::read(&deep).is_err());
    assert!(json::read("\u{feff}{\"version\":1,\"poses\":[]}").is_ok());
}
