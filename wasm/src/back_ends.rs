//! w15.1's back-end menu as JavaScript sees it: one entry per back end,
//! from the solver's typed menu, so the page lists nothing of its own.
//!
//! ```text
//! for (const b of Smoother.back_ends()) select.add(new Option(b.label, b.name));
//! slider.min = b.min; slider.max = b.max; slider.step = b.step;   // b.symbol, b.unit
//! ```

use springs_widgets::smoother::BackEndKind;
use wasm_bindgen::prelude::*;

/// One menu entry: a back end and its parameter (`symbol` is empty and the
/// range the common one for L2, which has no parameter).
#[wasm_bindgen(getter_with_clone)]
pub struct BackEndEntry {
    /// `l2`, `huber`, … (what `set_kernel` takes).
    pub name: String,
    /// What the reader sees.
    pub label: String,
    /// `k`, `c`, `Φ`, or empty.
    pub symbol: String,
    /// `σ` or `σ²`.
    pub unit: String,
    pub min: f64,
    pub max: f64,
    pub step: f64,
    pub default: f64,
}

impl BackEndEntry {
    pub(crate) fn of(kind: BackEndKind) -> BackEndEntry {
        let p = kind.range();
        BackEndEntry {
            name: kind.name().to_string(),
            label: kind.label().to_string(),
            symbol: if kind.parameter().is_some() {
                p.symbol.to_string()
            } else {
                String::new()
            },
            unit: p.unit.symbol().to_string(),
            min: p.min,
            max: p.max,
            step: p.step,
            default: p.default,
        }
    }
}
