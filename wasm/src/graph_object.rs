//! An author's graph as a JavaScript object, for `GraphFile.fromGraph` (the
//! files module, `springs_files`, as w15.1's worker loads it): the
//! JSON graph format's schema (springs-scenes' `json` module, the README's
//! "JSON graph format") read by serde-wasm-bindgen instead of serde_json.
//!
//! ```text
//! const g = GraphFile.fromGraph({ version: 1,
//!   poses: [{ id: 0, x: 0, y: 0, theta: 0 }, { id: 1, x: 1, y: 0, theta: 0 }],
//!   factors: [{ type: 'between', from: 0, to: 1, measurement: [1, 0, 0],
//!               information: [[100, 0, 0], [0, 100, 0], [0, 0, 100]] }] });
//! while (g.step()) {}                   // a GraphFile, as a reader's dropped file
//! ```
//!
//! Each pose, landmark and factor is read on its own, so a refusal names
//! where: `poses[2]: missing field `theta``, `factors[3].information: not
//! symmetric ([0][1] ≠ [1][0])` (the checks after the shape are the JSON
//! reader's own, [`json::from_doc`]).

use serde::de::DeserializeOwned;
use serde::Deserialize;
use springs_scenes::g2o::PoseGraphFile;
use springs_scenes::json::{self, FactorDoc, GraphDoc};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const GRAPH_OBJECT_TS: &str = r#"
/** `GraphFile.fromGraph(graph)`: the JSON graph format's schema (README, "JSON graph format"). */
export interface GraphObject {
  version: 1;
  poses: { id: number; x: number; y: number; theta: number }[];
  landmarks?: { id: number; x: number; y: number }[];
  factors?: (
    | { type: "between"; from: number; to: number; measurement: [number, number, number]; information: number[][] }
    | { type: "point"; pose: number; landmark: number; measurement: [number, number]; information: number[][] }
    | { type: "prior"; pose: number; measurement: [number, number, number]; information: number[][] }
  )[];
  fixed?: number[];
}
"#;

/// One list item, kept as the JavaScript value it is until read on its own.
#[derive(Deserialize)]
#[serde(transparent)]
struct Item(#[serde(with = "serde_wasm_bindgen::preserve")] JsValue);

/// [`GraphDoc`]'s fields, every list still unread.
#[derive(Deserialize)]
#[serde(rename = "GraphObject", deny_unknown_fields)]
struct Lists {
    version: u32,
    poses: Vec<Item>,
    #[serde(default)]
    landmarks: Vec<Item>,
    #[serde(default)]
    factors: Vec<Item>,
    #[serde(default)]
    fixed: Vec<u64>,
}

/// serde-wasm-bindgen's message without the "Error: " its `Display` puts
/// first (it is a JavaScript Error's toString).
fn message(e: serde_wasm_bindgen::Error) -> String {
    let text = e.to_string();
    text.strip_prefix("Error: ").unwrap_or(&text).to_string()
}

/// `list[k]: message` for an item of the wrong shape.
fn each<T: DeserializeOwned>(list: &str, items: Vec<Item>) -> Result<Vec<T>, String> {
    items
        .into_iter()
        .enumerate()
        .map(|(k, item)| {
            serde_wasm_bindgen::from_value(item.0)
                .map_err(|e| format!("{list}[{k}]: {}", message(e)))
        })
        .collect()
}

/// The object as the JSON reader's checked file, or the message naming the
/// field path.
pub(crate) fn read(graph: JsValue) -> Result<PoseGraphFile, String> {
    let lists: Lists =
        serde_wasm_bindgen::from_value(graph).map_err(|e| format!("graph: {}", message(e)))?;
    let doc = GraphDoc {
        version: lists.version,
        poses: each("poses", lists.poses)?,
        landmarks: each("landmarks", lists.landmarks)?,
        factors: lists.factors,
        fixed: lists.fixed,
    };
    json::from_doc(doc, |item: Item| {
        serde_wasm_bindgen::from_value::<FactorDoc>(item.0).map_err(message)
    })
    .map_err(|e| e.to_string())
}
