//! A panic in wasm would otherwise surface as a bare "unreachable" trap.
//! This hook writes the panic's message and location to `console.error`
//! first (about ten lines instead of the `console_error_panic_hook` crate).
//! Nothing in the facade panics on input; this is for our own bugs.

#[cfg(target_arch = "wasm32")]
mod imp {
    use wasm_bindgen::prelude::wasm_bindgen;

    #[wasm_bindgen]
    extern "C" {
        #[wasm_bindgen(js_namespace = console, js_name = error)]
        fn console_error(message: &str);
    }

    pub fn install() {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| {
            std::panic::set_hook(Box::new(|info| {
                console_error(&format!("springs-wasm panicked: {info}"));
            }));
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    /// Natively the default hook already prints to stderr.
    pub fn install() {}
}

pub(crate) use imp::install;
