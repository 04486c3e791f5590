//! A reader's g2o or TORO file on w15.1, as a Web Worker sees it.
//!
//! ```text
//! const g = new GraphFile(file.name, await file.text()); // read + convert, or throws "line 12: …"
//! while (g.step()) postMessage({ progress: g.progress, status: g.status() });
//! g.render(w, h, dpr);                                   // the solved graph, drawn as w15.1 draws
//! const rgba = new Uint8ClampedArray(memory.buffer, g.pixels_ptr(), g.pixels_len()).slice();
//! ```
//!
//! Parsing, conversion and the solve are [`FileSolve`]'s (springs-widgets
//! over springs-scenes and springs-solver); this is its skin. It runs in a
//! worker so a 10,000-pose file never blocks the page; one LM trial per
//! `step` lets the worker report progress between trials.

use springs_widgets::smoother::FileSolve;
use wasm_bindgen::prelude::*;

use crate::error::{js, js_string, FigureError, Text};
use crate::frame::{canvas_api, Frame};

/// A pose-graph file, read and being solved by Levenberg–Marquardt.
#[wasm_bindgen]
pub struct GraphFile {
    solve: FileSolve,
    frame: Frame,
}

canvas_api!(GraphFile);

/// The plain-Rust API, tested natively.
impl GraphFile {
    pub fn try_new(name: &str, text: &str) -> Result<GraphFile, FigureError> {
        crate::panic_hook::install();
        Ok(GraphFile {
            solve: FileSolve::parse(name, text)?,
            frame: Frame::default(),
        })
    }

    pub fn try_step(&mut self) -> Result<bool, FigureError> {
        Ok(self.solve.step()?)
    }

    pub fn try_render(&mut self, width: u32, height: u32, dpr: f64) -> Result<(), FigureError> {
        // The file's solve checks the size and the ratio (the same limits).
        let pixmap = self.solve.render_pixmap(width, height, dpr)?;
        self.frame.store(pixmap, dpr as f32);
        Ok(())
    }

    pub fn pixels(&self) -> &[u8] {
        self.frame.pixels()
    }

    pub fn solve(&self) -> &FileSolve {
        &self.solve
    }
}

#[wasm_bindgen]
impl GraphFile {
    /// Reads and converts `text`; a malformed file throws the reader's
    /// message, which names the line ("line 12: EDGE_SE2 field 'I22': …").
    #[wasm_bindgen(constructor)]
    pub fn new(name: Text, text: Text) -> Result<GraphFile, JsError> {
        let name = &js_string("file name", &name).map_err(js)?;
        let text = &js_string("file text", &text).map_err(js)?;
        GraphFile::try_new(name, text).map_err(js)
    }

    /// One LM trial; false once LM has stopped.
    pub fn step(&mut self) -> Result<bool, JsError> {
        self.try_step().map_err(js)
    }

    /// 0 to 1: an estimate while LM runs, 1 once it has stopped.
    #[wasm_bindgen(getter)]
    pub fn progress(&self) -> f64 {
        self.solve.progress()
    }

    #[wasm_bindgen(getter)]
    pub fn is_done(&self) -> bool {
        self.solve.done()
    }

    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> u32 {
        self.solve.iterations() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn max_iterations(&self) -> u32 {
        self.solve.max_iterations() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn cost(&self) -> f64 {
        self.solve.cost()
    }

    #[wasm_bindgen(getter)]
    pub fn initial_cost(&self) -> f64 {
        self.solve.initial_cost()
    }

    #[wasm_bindgen(getter)]
    pub fn poses(&self) -> u32 {
        self.solve.poses() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn landmarks(&self) -> u32 {
        self.solve.landmarks() as u32
    }

    #[wasm_bindgen(getter)]
    pub fn factors(&self) -> u32 {
        self.solve.factors() as u32
    }

    /// "city10000.g2o: 10000 poses, 20688 factors".
    pub fn summary(&self) -> String {
        self.solve.summary()
    }

    /// "converged: …: J = 255.994 after 16 LM trials".
    pub fn status(&self) -> String {
        self.solve.status()
    }

    /// The converter's notes, one per line (the anchor it added, …).
    pub fn notes(&self) -> String {
        self.solve.notes().join("\n")
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn reads_solves_renders_and_refuses_with_the_line() {
        let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1.3 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n";
        let mut g = GraphFile::try_new("two.g2o", text).unwrap();
        while g.try_step().unwrap() {}
        assert!(g.solve().cost() < 1e-9);
        g.try_render(40, 20, 1.0).unwrap();
        assert_eq!(g.pixels().len(), 40 * 20 * 4);
        let e = GraphFile::try_new("bad.g2o", "VERTEX_SE2 0 0 0\n")
            .err()
            .unwrap();
        assert!(e.message().starts_with("line 1: "), "{}", e.message());
    }
}
