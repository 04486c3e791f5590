//! What the skin itself refuses: JavaScript values that are not the type an
//! exported method takes (a number for a string, 1.5 for an index). The
//! figures' own refusals (ranges, names, canvases) are springs-widgets'.

use std::fmt;

use wasm_bindgen::prelude::*;

/// A JavaScript value of the wrong type. Its `Display` is the message of
/// the exception the page sees.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ArgumentError(String);

impl fmt::Display for ArgumentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ArgumentError {}

/// A refusal of any floor below, or of the skin, as the exception
/// JavaScript sees: its message is the refusal's `Display`. Only for the
/// `#[wasm_bindgen]` methods: building a `JsError` calls into JavaScript,
/// which native code cannot do.
pub(crate) fn js(e: impl fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

#[wasm_bindgen]
extern "C" {
    /// A string argument from JavaScript, as the exported methods take it:
    /// any value, typed `string` in the .d.ts, and checked by [`js_string`].
    /// wasm-bindgen's glue for `&str` trusts its argument, and a number or
    /// an object there traps inside wasm ("memory access out of bounds")
    /// instead of throwing a message.
    #[wasm_bindgen(typescript_type = "string")]
    pub type Text;
}

/// The string a [`Text`] argument holds, or "preset must be a string, got
/// the number 5".
pub(crate) fn js_string(what: &str, value: &JsValue) -> Result<String, ArgumentError> {
    value.as_string().ok_or_else(|| {
        let got = if value.is_undefined() {
            "undefined".to_string()
        } else if value.is_null() {
            "null".to_string()
        } else if let Some(n) = value.as_f64() {
            format!("the number {n}")
        } else if let Some(b) = value.as_bool() {
            b.to_string()
        } else {
            "an object".to_string()
        };
        ArgumentError(format!("{what} must be a string, got {got}"))
    })
}

/// A canvas side from JavaScript, for the `u32` the renderers take. The
/// exported `render`s take `f64`: a `u32` parameter would be wrapped modulo
/// 2³² by wasm-bindgen, silently (2³² + 10 → 10, −1 → 4294967295, 1.5 → 1).
pub(crate) fn side(what: &str, value: f64) -> Result<u32, ArgumentError> {
    if value.is_finite() && value.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&value) {
        Ok(value as u32)
    } else {
        Err(ArgumentError(format!(
            "canvas {what} must be a whole number of device pixels, got {value}"
        )))
    }
}

/// A count or an index from JavaScript: a whole number that fits a `u32`.
/// wasm-bindgen would wrap a `u32` parameter modulo 2³² (2³² + 1 → 1) and
/// truncate 1.5 to 1, so the facade takes `f64` and checks.
pub(crate) fn whole(what: &str, value: f64) -> Result<u32, ArgumentError> {
    if value.is_finite() && value.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&value) {
        Ok(value as u32)
    } else {
        Err(ArgumentError(format!(
            "{what} must be a whole number from 0 to {}, got {value}",
            u32::MAX
        )))
    }
}

/// The string a [`Text`] argument holds, or the exception naming `what`.
pub(crate) fn text(what: &str, value: &Text) -> Result<String, JsError> {
    js_string(what, value).map_err(js)
}

/// An index or a count from JavaScript, or the exception naming `what`.
pub(crate) fn index(what: &str, value: f64) -> Result<u32, JsError> {
    whole(what, value).map_err(js)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_index_is_a_whole_number_not_a_wrapped_one() {
        assert_eq!(whole("ordering index", 3.0).ok(), Some(3));
        for bad in [4294967296.0, -1.0, 1.5, f64::NAN, f64::INFINITY] {
            let e = whole("ordering index", bad).err().map(|e| e.to_string());
            assert!(e.is_some_and(|e| e.starts_with("ordering index must be a whole number")));
        }
    }

    #[test]
    fn a_side_is_a_whole_number_not_a_wrapped_one() {
        assert_eq!(side("width", 640.0), Ok(640));
        assert_eq!(side("width", 0.0), Ok(0), "the renderer names the range");
        for bad in [-1.0, 1.5, f64::NAN, f64::INFINITY, 4294967306.0] {
            assert!(side("width", bad).is_err(), "{bad}");
        }
        assert_eq!(
            side("height", 4294967306.0).unwrap_err().to_string(),
            "canvas height must be a whole number of device pixels, got 4294967306"
        );
    }
}
