//! A reader's g2o or TORO file on w15.1, as a Web Worker sees it.
//!
//! ```text
//! const g = new GraphFile(file.name, await file.text()); // read + convert, or throws "line 12: …"
//! while (g.step()) postMessage({ progress: g.progress, status: g.status() });
//! g.render(w, h, dpr);                                   // the solved graph, drawn as w15.1 draws
//! const rgba = new Uint8ClampedArray(memory.buffer, g.pixels_ptr(), g.pixels_len()).slice();
//! ```
//!
//! Parsing, conversion, the solve and the picture are [`FileSolve`]'s
//! (springs-widgets over springs-scenes and springs-solver); this is its
//! skin. It runs in a
//! worker so a 10,000-pose file never blocks the page; one LM trial per
//! `step` lets the worker report progress between trials.

use springs_widgets::smoother::FileSolve;
use wasm_bindgen::prelude::*;

use crate::error::{self, js, Text};
use crate::frame::{canvas_api, Frame};

/// A pose-graph file, read and being solved by Levenberg–Marquardt.
#[wasm_bindgen]
pub struct GraphFile {
    figure: FileSolve,
    frame: Frame,
    /// The last [`certify`](GraphFile::certify)'s verdict, in words.
    certificate: String,
}

canvas_api!(GraphFile);

#[wasm_bindgen]
impl GraphFile {
    /// Reads and converts `text`; a malformed file throws the reader's
    /// message, which names the line ("line 12: EDGE_SE2 field 'I22': …").
    #[wasm_bindgen(constructor)]
    pub fn new(name: Text, text: Text) -> Result<GraphFile, JsError> {
        crate::panic_hook::install();
        let name = error::text("file name", &name)?;
        let contents = error::text("file text", &text)?;
        Ok(GraphFile {
            figure: FileSolve::parse(&name, &contents).map_err(js)?,
            frame: Frame::default(),
            certificate: String::new(),
        })
    }

    /// `GraphFile.fromGraph({ version: 1, poses, landmarks, factors })`: an
    /// author's graph, a JavaScript object in the JSON graph format's schema
    /// (`graph_object`), solved and drawn as w15.1 shows a reader's file. A
    /// wrong field throws its path (`factors[3].information: not symmetric
    /// ([0][1] ≠ [1][0])`).
    #[wasm_bindgen(js_name = fromGraph)]
    pub fn from_graph(
        #[wasm_bindgen(unchecked_param_type = "GraphObject")] graph: JsValue,
    ) -> Result<GraphFile, JsError> {
        crate::panic_hook::install();
        let file = crate::graph_object::read(graph).map_err(|e| JsError::new(&e))?;
        Ok(GraphFile {
            figure: FileSolve::from_file("graph", &file).map_err(js)?,
            frame: Frame::default(),
            certificate: String::new(),
        })
    }

    /// One LM trial; false once LM has stopped.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.figure.step().map_err(js)
    }

    /// 0 to 1: an estimate while LM runs, 1 once it has stopped.
    #[wasm_bindgen(getter)]
    pub fn progress(&self) -> f64 {
        self.figure.progress()
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.figure.done()
    }

    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.figure.iterations() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn max_iterations(&self) -> u32 {
        self.figure.max_iterations() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.figure.cost()
    }

    #[wasm_bindgen(getter)]
    pub fn initial_cost(&self) -> f64 {
        self.figure.initial_cost()
    }

    #[wasm_bindgen(getter)]
    pub fn poses(&self) -> u32 {
        self.figure.poses() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn landmarks(&self) -> u32 {
        self.figure.landmarks() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn factors(&self) -> u32 {
        self.figure.factors() as u32
    }

    /// "city10000.g2o: 10000 poses, 20688 factors".
    pub fn summary(&self) -> String {
        self.figure.summary()
    }

    /// "converged: …: J = 255.994 after 16 LM trials".
    pub fn status(&self) -> String {
        self.figure.status()
    }

    /// The converter's notes, one per line (the anchor it added, …).
    pub fn notes(&self) -> String {
        self.figure.notes().join("\n")
    }

    /// Certifies the current estimate (call it once `step` is false): the
    /// refinement to the chordal critical point and a sparse Cholesky of
    /// the certificate matrix, in the worker. Returns the verdict's kind:
    /// `certified`, `not-certified`, `not-certifiable` or `failed`.
    pub fn certify(&mut self) -> String {
        let verdict = self.figure.certify();
        self.certificate = verdict.to_string();
        verdict.kind().to_string()
    }

    /// The last verdict in words ("certified: no map has J below 255.968811,
    /// and this one has J = 255.993725 (0.0097 % above that bound)"); empty
    /// before `certify`.
    pub fn certificate(&self) -> String {
        self.certificate.clone()
    }
}
