//! w15.1, the loop-closure smoother, as JavaScript sees it.
//!
//! ```text
//! const s = new Smoother("apartment", 42);   // solved, from dead reckoning and the bad start
//! // or Smoother.deferred("apartment", 42): the bad start's row (bad_*) waits
//! // for s.solve_bad_row(), so the first frame is drawn sooner
//! s.set_inject(true); s.set_kernel("gm");    // every change re-solves
//! s.reset(); while (s.step()) { … }          // or replay it one LM trial at a time
//! s.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()), w, h);
//! ```
//!
//! The figure (settings, the solve and its replay, readouts, hovers and
//! keyboard focus, the view) is [`SmootherFigure`] in springs-widgets; each
//! method here forwards, and a refusal becomes a `JsError` with its message.

use std::collections::BTreeMap;

use serde::Serialize;
use springs_widgets::smoother::{Readouts, SmootherFigure, BACK_ENDS};
use wasm_bindgen::prelude::*;

use crate::back_ends::BackEndEntry;
use crate::error::{js, text, Text};
use crate::frame::{canvas_api, Frame};

/// The tiles' ids, as `Readouts::text` takes them.
const TILES: [&str; 8] = [
    "rmse",
    "landmark-rmse",
    "drift",
    "cost",
    "iterations",
    "switched-off",
    "false-weight",
    "false-sigma",
];

#[wasm_bindgen(typescript_custom_section)]
const READOUTS_TS: &str = r#"
/** One row of w15.1's readouts (`Smoother.readouts()`); a closure's fields are undefined when none is injected. */
export interface SmootherRow {
  rmse: number; landmarkRmse: number; drift: number; cost: number;
  iterations: number; switchedOff: number;
  falseWeight?: number; falseSigma?: number;
  /** Each tile as the figure writes it, by its test id ("rmse", "landmark-rmse", …). */
  text: Record<string, string>;
}
/** `Smoother.readouts()`: the row from the chosen start (`row`), and the bad start's (`bad`, undefined while it is solving). */
export interface SmootherReadouts { row: SmootherRow; bad?: SmootherRow; }
"#;

/// One row, as `SmootherRow` above.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct Row {
    rmse: f64,
    landmark_rmse: f64,
    drift: f64,
    cost: f64,
    iterations: u32,
    switched_off: u32,
    false_weight: Option<f64>,
    false_sigma: Option<f64>,
    text: BTreeMap<&'static str, String>,
}

impl Row {
    fn of(r: &Readouts) -> Row {
        Row {
            rmse: r.rmse,
            landmark_rmse: r.landmark_rmse,
            drift: r.drift,
            cost: r.cost,
            iterations: r.iterations as u32,
            switched_off: r.switched_off as u32,
            false_weight: r.false_weight,
            false_sigma: r.false_sigma,
            text: TILES
                .iter()
                .filter_map(|&id| Some((id, r.text(id)?)))
                .collect(),
        }
    }
}

/// `SmootherReadouts` (not flattened: serde's `flatten` costs the
/// figures' bundle a buffering serializer).
#[derive(Serialize)]
struct AllReadouts {
    row: Row,
    bad: Option<Row>,
}

/// w15.1: the Apartment loop, smoothed by Levenberg–Marquardt, with a false
/// loop closure to inject and a robust kernel to defend against it.
#[wasm_bindgen]
pub struct Smoother {
    figure: SmootherFigure,
    frame: Frame,
}

canvas_api!(Smoother);

impl Smoother {
    fn skin(figure: SmootherFigure) -> Smoother {
        Smoother {
            figure,
            frame: Frame::default(),
        }
    }

    fn row(&self) -> &Readouts {
        self.figure.readouts()
    }

    fn bad_row(&self) -> Option<&Readouts> {
        self.figure.bad_row()
    }
}

#[wasm_bindgen]
impl Smoother {
    /// `new Smoother("apartment", 42)`: the scene, solved from dead
    /// reckoning (the figure) and from the bad start (the second row).
    #[wasm_bindgen(constructor)]
    pub fn new(scene: Text, seed: f64) -> Result<Smoother, JsError> {
        crate::panic_hook::install();
        let scene = text("scene", &scene)?;
        Ok(Smoother::skin(
            SmootherFigure::try_new(&scene, seed).map_err(js)?,
        ))
    }

    /// `Smoother.deferred("apartment", 42)`: as `new`, but the bad-start
    /// row is not solved yet (`bad_pending`; its getters are `undefined`)
    /// — nothing drawn depends on it, so a page draws its first frame
    /// first and calls `solve_bad_row()` after. Any setting change solves
    /// it too.
    pub fn deferred(scene: Text, seed: f64) -> Result<Smoother, JsError> {
        crate::panic_hook::install();
        let scene = text("scene", &scene)?;
        Ok(Smoother::skin(
            SmootherFigure::try_new_deferred(&scene, seed).map_err(js)?,
        ))
    }

    /// Every readout of this frame in one plain object (`SmootherReadouts`:
    /// both rows' numbers and their tiles' text), instead of a call per
    /// tile.
    #[wasm_bindgen(unchecked_return_type = "SmootherReadouts")]
    pub fn readouts(&self) -> Result<JsValue, JsError> {
        let all = AllReadouts {
            row: Row::of(self.row()),
            bad: self.bad_row().map(Row::of),
        };
        // Objects, not Maps, for `text` and the flattened row.
        let to_js = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
        all.serialize(&to_js).map_err(js)
    }

    /// The graph shown, as a file to take home: `format` `"g2o"` or
    /// `"json"`, `values` `"start"` or `"estimate"` (the page makes the
    /// Blob and the link).
    pub fn export(&self, format: Text, values: Text) -> Result<String, JsError> {
        let format = text("format", &format)?;
        let values = text("values", &values)?;
        self.figure.export(&format, &values).map_err(js)
    }

    /// Solves the bad-start row if it is still pending; nothing otherwise.
    pub fn solve_bad_row(&mut self) -> Result<(), JsError> {
        self.figure.try_solve_bad_row().map_err(js)
    }

    /// Whether the bad-start row waits for `solve_bad_row()`.
    #[wasm_bindgen(getter)]
    pub fn bad_pending(&self) -> bool {
        self.bad_row().is_none()
    }

    pub fn set_inject(&mut self, on: bool) -> Result<(), JsError> {
        self.figure.try_set_inject(on).map_err(js)
    }

    /// The false closure's error, 0–5 m.
    pub fn set_lie(&mut self, metres: f64) -> Result<(), JsError> {
        self.figure.try_set_lie(metres).map_err(js)
    }

    /// `l2`, `huber`, `cauchy`, `gm`, `dcs` or `gnc-gm` (graduated
    /// non-convexity towards Geman–McClure), on every factor.
    pub fn set_kernel(&mut self, name: Text) -> Result<(), JsError> {
        let name = text("kernel", &name)?;
        self.figure.try_set_kernel(&name).map_err(js)
    }

    /// Huber's k or the others' c, in σ; DCS's Φ, in σ².
    pub fn set_kernel_param(&mut self, value: f64) -> Result<(), JsError> {
        self.figure.try_set_kernel_param(value).map_err(js)
    }

    /// `odometry` or `bad`.
    pub fn set_init(&mut self, name: Text) -> Result<(), JsError> {
        let name = text("init", &name)?;
        self.figure.try_set_init(&name).map_err(js)
    }

    /// Draw the 95 % covariance ellipses from the marginals.
    pub fn set_ellipses(&mut self, on: bool) {
        self.figure.set_ellipses(on);
    }

    /// One LM trial (for `gnc-gm`, one GNC stage: an LM solve at the next
    /// μ); false once the solve has stopped.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.figure.try_step().map_err(js)
    }

    pub fn run_to_end(&mut self) -> Result<(), JsError> {
        self.figure.try_run_to_end().map_err(js)
    }

    /// Back to the start, before the first trial.
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.figure.try_reset().map_err(js)
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.figure.done()
    }

    /// Names the spring under (x, y), CSS px from the canvas's top left.
    pub fn hover(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    /// Keyboard: the next (+1) or previous (−1) spring, tensest first.
    pub fn focus_spring(&mut self, delta: i32) -> Option<String> {
        self.figure.focus_spring(delta)
    }

    pub fn clear_focus(&mut self) {
        self.figure.clear_focus()
    }

    pub fn worst(&self) -> String {
        self.figure.worst()
    }

    pub fn status(&self) -> String {
        self.figure.status()
    }

    /// Tile `id` (`rmse`, …, `false-weight`, `false-sigma`) as the figure
    /// writes it; `undefined` for an unknown id or an absent closure.
    pub fn readout_text(&self, id: Text) -> Option<String> {
        self.row().text(&text("readout", &id).ok()?)
    }

    /// The bad-start row's tile `id`; `undefined` while `bad_pending`.
    pub fn bad_readout_text(&self, id: Text) -> Option<String> {
        self.bad_row()?.text(&text("readout", &id).ok()?)
    }

    /// The settings, as the controls show them.
    #[wasm_bindgen(getter)]
    pub fn inject(&self) -> bool {
        self.figure.settings().inject
    }

    #[wasm_bindgen(getter)]
    pub fn lie(&self) -> f64 {
        self.figure.settings().lie
    }

    #[wasm_bindgen(getter)]
    pub fn kernel(&self) -> String {
        self.figure.settings().kernel.name().to_string()
    }

    /// The back-end menu, in order: names, labels, parameter symbols,
    /// units and ranges (JS lists none of its own).
    pub fn back_ends() -> Vec<BackEndEntry> {
        BACK_ENDS.into_iter().map(BackEndEntry::of).collect()
    }

    #[wasm_bindgen(getter)]
    pub fn kernel_param(&self) -> f64 {
        self.figure.settings().kernel_param
    }

    #[wasm_bindgen(getter)]
    pub fn init(&self) -> String {
        self.figure.settings().start.name().to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn ellipses(&self) -> bool {
        self.figure.ellipses()
    }

    #[wasm_bindgen(getter)]
    pub fn rmse(&self) -> f64 {
        self.row().rmse
    }

    #[wasm_bindgen(getter)]
    pub fn landmark_rmse(&self) -> f64 {
        self.row().landmark_rmse
    }

    #[wasm_bindgen(getter)]
    pub fn drift(&self) -> f64 {
        self.row().drift
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.row().cost
    }

    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.row().iterations as u32
    }

    /// Factors the kernel has switched off (weight below 0.01).
    #[wasm_bindgen(getter)]
    pub fn switched_off(&self) -> u32 {
        self.row().switched_off as u32
    }

    /// `undefined` when no false closure is injected.
    #[wasm_bindgen(getter)]
    pub fn false_weight(&self) -> Option<f64> {
        self.row().false_weight
    }

    #[wasm_bindgen(getter)]
    pub fn false_sigma(&self) -> Option<f64> {
        self.row().false_sigma
    }

    /// The bad-start row's readouts: `undefined` while `bad_pending`.
    #[wasm_bindgen(getter)]
    pub fn bad_rmse(&self) -> Option<f64> {
        self.bad_row().map(|r| r.rmse)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_landmark_rmse(&self) -> Option<f64> {
        self.bad_row().map(|r| r.landmark_rmse)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_drift(&self) -> Option<f64> {
        self.bad_row().map(|r| r.drift)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_cost(&self) -> Option<f64> {
        self.bad_row().map(|r| r.cost)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_iterations(&self) -> Option<u32> {
        self.bad_row().map(|r| r.iterations as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_switched_off(&self) -> Option<u32> {
        self.bad_row().map(|r| r.switched_off as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_weight(&self) -> Option<f64> {
        self.bad_row().and_then(|r| r.false_weight)
    }

    #[wasm_bindgen(getter)]
    pub fn bad_false_sigma(&self) -> Option<f64> {
        self.bad_row().and_then(|r| r.false_sigma)
    }
}
