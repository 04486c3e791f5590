//! w15.4, the kernel influence plot, as JavaScript sees it.
//!
//! ```text
//! const k = new Kernels();                      // the chapter's defaults: e = 30σ, k = c = 1
//! k.weight("gm");                               // 1/901², exercise 3
//! k.set_param(2); k.set_e(12); k.set_kernel("tls", true);
//! k.estimate;                                   // IRLS from the start, under Geman–McClure
//! while (k.gnc_step()) { k.render(w, h, dpr); … }   // GNC, one frame per tick
//! k.render(w, h, devicePixelRatio);
//! new ImageData(new Uint8ClampedArray(memory.buffer, k.pixels_ptr(), k.pixels_len()), w, h);
//! ```
//!
//! The figure (ranges, the rule that a new problem turns GNC off, the
//! pointer's grab, the status sentence) is [`KernelsFigure`] in
//! springs-widgets; each method here forwards.

use springs_widgets::format;
use springs_widgets::kernels::{kernel_named, KernelsFigure, PlotKernel, Readout};
use wasm_bindgen::prelude::*;

use crate::error::{js, text, Text};
use crate::frame::{canvas_api, Frame};

/// w15.4: ρ, ρ′ and w of the robust kernels, and the price of redescending.
#[wasm_bindgen]
pub struct Kernels {
    figure: KernelsFigure,
    frame: Frame,
}

canvas_api!(Kernels);

impl Default for Kernels {
    fn default() -> Self {
        Self::new()
    }
}

impl Kernels {
    fn readout(&self, name: &Text) -> Result<Readout, JsError> {
        self.figure.readout(&text("kernel", name)?).map_err(js)
    }
}

#[wasm_bindgen]
impl Kernels {
    /// `new Kernels()`: L2, Huber, Cauchy, Geman–McClure; k = c = 1; e = 30σ.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Kernels {
        crate::panic_hook::install();
        Kernels {
            figure: KernelsFigure::new(),
            frame: Frame::default(),
        }
    }

    /// `kernel-<name>`: show (true) or hide one of l2, huber, cauchy, gm, dcs, tls.
    pub fn set_kernel(&mut self, name: Text, on: bool) -> Result<(), JsError> {
        let name = text("kernel", &name)?;
        self.figure.set_kernel(&name, on).map_err(js)
    }

    pub fn is_shown(&self, name: Text) -> Result<bool, JsError> {
        self.figure.is_shown(&text("kernel", &name)?).map_err(js)
    }

    /// `param`: Huber's k = the others' c (DCS: Φ = param²), 0.1–10σ.
    pub fn set_param(&mut self, value: f64) -> Result<f64, JsError> {
        self.figure.set_param(value).map_err(js)
    }

    /// `e`: the marker, 0–40σ.
    pub fn set_e(&mut self, value: f64) -> Result<f64, JsError> {
        self.figure.set_e(value).map_err(js)
    }

    /// `outlier`: where the outlier sits, 2–38σ.
    pub fn set_outlier(&mut self, value: f64) -> Result<f64, JsError> {
        self.figure.set_outlier(value).map_err(js)
    }

    /// `start`: IRLS's and GNC's initial guess, −6–42σ.
    pub fn set_start(&mut self, value: f64) -> Result<f64, JsError> {
        self.figure.set_start(value).map_err(js)
    }

    /// `linear` or `log`.
    pub fn set_axis(&mut self, name: Text) -> Result<(), JsError> {
        self.figure.set_axis(&text("axis", &name)?).map_err(js)
    }

    /// Keyboard: `e`, `start` or `outlier` moved by `steps` steps.
    pub fn nudge(&mut self, target: Text, steps: f64) -> Result<f64, JsError> {
        let target = text("target", &target)?;
        self.figure.nudge(&target, steps).map_err(js)
    }

    /// ρ(e) of kernel `name` at the marker.
    pub fn rho(&self, name: Text) -> Result<f64, JsError> {
        Ok(self.readout(&name)?.rho)
    }

    /// ρ′(e) at the marker.
    pub fn influence(&self, name: Text) -> Result<f64, JsError> {
        Ok(self.readout(&name)?.influence)
    }

    /// w(e) = ρ′(e)/e at the marker.
    pub fn weight(&self, name: Text) -> Result<f64, JsError> {
        Ok(self.readout(&name)?.weight)
    }

    /// The minima of C(x) under kernel `name`, ascending.
    pub fn minima(&self, name: Text) -> Result<Vec<f64>, JsError> {
        self.figure.minima(&text("kernel", &name)?).map_err(js)
    }

    /// A number as the figure writes it ("1.23×10⁻⁶").
    pub fn format(value: f64) -> String {
        format::value(value)
    }

    /// One GNC frame forward (starting it if off); false once the last
    /// frame is showing.
    pub fn gnc_step(&mut self) -> bool {
        self.figure.gnc_step()
    }

    /// Straight to GNC's last frame (reduced motion).
    pub fn gnc_finish(&mut self) {
        self.figure.gnc_finish()
    }

    /// Back to plain IRLS.
    pub fn gnc_off(&mut self) {
        self.figure.gnc_off()
    }

    /// The GNC frame showing (0-based), `undefined` when GNC is off.
    #[wasm_bindgen(getter)]
    pub fn gnc_frame(&self) -> Option<u32> {
        self.figure.view().gnc().map(|f| f as u32)
    }

    #[wasm_bindgen(getter)]
    pub fn gnc_frames(&self) -> u32 {
        self.figure.view().gnc_stage_count() as u32
    }

    /// GNC's estimate at the frame shown, else IRLS's from the start.
    #[wasm_bindgen(getter)]
    pub fn estimate(&self) -> f64 {
        self.figure.view().estimate()
    }

    #[wasm_bindgen(getter)]
    pub fn param(&self) -> f64 {
        self.figure.view().param()
    }

    #[wasm_bindgen(getter)]
    pub fn e(&self) -> f64 {
        self.figure.view().e()
    }

    #[wasm_bindgen(getter)]
    pub fn outlier(&self) -> f64 {
        self.figure.view().outlier()
    }

    #[wasm_bindgen(getter)]
    pub fn start(&self) -> f64 {
        self.figure.view().start()
    }

    #[wasm_bindgen(getter)]
    pub fn axis(&self) -> String {
        self.figure.view().axis().name().to_string()
    }

    /// Every kernel name, in the figure's order.
    pub fn kernel_names() -> Vec<String> {
        PlotKernel::ALL
            .iter()
            .map(|k| k.name().to_string())
            .collect()
    }

    /// The name the figure prints ("Geman–McClure").
    pub fn kernel_label(name: Text) -> Result<String, JsError> {
        let k = kernel_named(&text("kernel", &name)?).map_err(js)?;
        Ok(k.label().to_string())
    }

    /// Pointer down at CSS px (x, y): `e`, `start`, `outlier`, `kernel-<name>` or `undefined`.
    pub fn press(&mut self, x: f64, y: f64) -> Option<String> {
        self.figure.press(x, y)
    }

    pub fn drag(&mut self, x: f64) -> bool {
        self.figure.drag(x)
    }

    pub fn release(&mut self) {
        self.figure.release()
    }

    pub fn hover(&self, x: f64, y: f64) -> Option<String> {
        self.figure.hover(x, y)
    }

    pub fn describe(&self) -> String {
        self.figure.describe()
    }
}
