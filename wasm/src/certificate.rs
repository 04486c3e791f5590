//! w15.1's certificate of global optimality, computed off the page.
//!
//! ```text
//! // in the file worker (pkg/springs_files), after each settled change:
//! const c = new ApartmentCertificate(42, true, 1.6, 'l2', 1.0, 'odometry');
//! postMessage({ kind: c.kind, text: c.text });
//! ```
//!
//! The refinement, the multipliers and the sparse Cholesky of S are about
//! 20 KB of the figures' bundle, and the first frame needs none of them, so
//! they live in the files module, which the page's worker loads: it rebuilds
//! the Apartment at the figure's seed and settings (the same pure function
//! of them, so the same map bit for bit), solves it and certifies it.

use springs_widgets::smoother::SmootherFigure;
use wasm_bindgen::prelude::*;

use crate::error::{self, js, Text};

/// The verdict on the Apartment's solved map at one set of settings.
#[wasm_bindgen]
pub struct ApartmentCertificate {
    kind: String,
    text: String,
}

#[wasm_bindgen]
impl ApartmentCertificate {
    /// The Apartment at `seed` with w15.1's settings, solved to the end and
    /// certified; a bad setting throws its message, as the figure's setters do.
    #[wasm_bindgen(constructor)]
    pub fn new(
        seed: f64,
        inject: bool,
        lie: f64,
        kernel: Text,
        kernel_param: f64,
        init: Text,
    ) -> Result<ApartmentCertificate, JsError> {
        crate::panic_hook::install();
        let kernel = error::text("kernel", &kernel)?;
        let init = error::text("init", &init)?;
        let mut figure = SmootherFigure::try_new_deferred("apartment", seed).map_err(js)?;
        figure.try_set_inject(inject).map_err(js)?;
        figure.try_set_lie(lie).map_err(js)?;
        figure.try_set_kernel(&kernel).map_err(js)?;
        figure.try_set_kernel_param(kernel_param).map_err(js)?;
        figure.try_set_init(&init).map_err(js)?;
        let verdict = figure.certificate();
        Ok(ApartmentCertificate {
            kind: verdict.kind().to_string(),
            text: verdict.to_string(),
        })
    }

    /// `certified`, `not-certified`, `not-certifiable` or `failed`.
    #[wasm_bindgen(getter)]
    pub fn kind(&self) -> String {
        self.kind.clone()
    }

    /// The verdict in words.
    #[wasm_bindgen(getter)]
    pub fn text(&self) -> String {
        self.text.clone()
    }
}
