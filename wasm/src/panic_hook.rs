//! A panic in wasm would otherwise surface as a bare "unreachable" trap,
//! and the instance is poisoned after it (the figure that trapped is dead).
//! This hook turns the panic into words before the trap: it records the
//! message (and where), writes it to `console.error`, and hands it to the
//! page's listener (`on_panic`, registered once by web/js/common.js), so the
//! figure can say `This figure stopped: <message>` instead of going blank.
//! Nothing in the facade panics on input; this is for our own bugs.

use std::any::Any;
use std::panic::Location;
use std::sync::Mutex;

/// The last panic's message, as [`describe`] writes it.
static LAST: Mutex<Option<String>> = Mutex::new(None);

/// "index out of bounds: the len is 3 but the index is 7 (widgets/src/x.rs:12:5)":
/// the panic's message, then where it happened.
pub fn describe(payload: &(dyn Any + Send), location: Option<&Location<'_>>) -> String {
    let message = if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    };
    match location {
        Some(at) => format!("{message} ({}:{}:{})", at.file(), at.line(), at.column()),
        None => message,
    }
}

/// The message of the last panic since the page loaded, if any (also
/// `last_panic()` in JavaScript: reading a static is safe after a trap).
#[cfg_attr(target_arch = "wasm32", wasm_bindgen::prelude::wasm_bindgen)]
pub fn last_panic() -> Option<String> {
    LAST.lock().unwrap_or_else(|e| e.into_inner()).clone()
}

fn record(info: &std::panic::PanicHookInfo<'_>) -> String {
    let message = describe(info.payload(), info.location());
    *LAST.lock().unwrap_or_else(|e| e.into_inner()) = Some(message.clone());
    message
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use std::cell::RefCell;

    use wasm_bindgen::prelude::*;

    #[wasm_bindgen]
    extern "C" {
        #[wasm_bindgen(js_namespace = console, js_name = error)]
        fn console_error(message: &str);

        /// A JavaScript function of one string.
        #[wasm_bindgen(typescript_type = "(message: string) => void")]
        pub type PanicListener;

        #[wasm_bindgen(method, catch, js_name = call)]
        fn call(
            this: &PanicListener,
            this_arg: &JsValue,
            message: &str,
        ) -> Result<JsValue, JsValue>;
    }

    thread_local! {
        static LISTENER: RefCell<Option<PanicListener>> = const { RefCell::new(None) };
    }

    /// `on_panic((message) => …)`: called with the panic's message just
    /// before the trap. One listener per instance; a second replaces it.
    #[wasm_bindgen]
    pub fn on_panic(listener: PanicListener) {
        super::install();
        LISTENER.with(|l| *l.borrow_mut() = Some(listener));
    }

    pub fn install() {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| {
            std::panic::set_hook(Box::new(|info| {
                let message = super::record(info);
                console_error(&format!("springs-wasm panicked: {message}"));
                let _ = LISTENER.try_with(|l| {
                    if let Ok(l) = l.try_borrow() {
                        if let Some(f) = l.as_ref() {
                            // A throwing listener must not turn the trap into something else.
                            let _ = f.call(&JsValue::NULL, &message);
                        }
                    }
                });
            }));
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    /// Natively: record the message, then the default hook prints to stderr.
    pub fn install() {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| {
            let default = std::panic::take_hook();
            std::panic::set_hook(Box::new(move |info| {
                super::record(info);
                default(info);
            }));
        });
    }
}

pub(crate) use imp::install;

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn describes_the_message_and_where() {
        let here = Location::caller();
        let at = format!("({}:{}:{})", here.file(), here.line(), here.column());
        assert_eq!(describe(&"boom", Some(here)), format!("boom {at}"));
        assert_eq!(describe(&String::from("owned"), None), "owned");
        assert_eq!(describe(&42_u8, None), "a panic without a message");
    }

    #[test]
    fn the_hook_records_a_real_panic() {
        install();
        let empty: Vec<u8> = Vec::new();
        let i = std::hint::black_box(3);
        let caught = std::panic::catch_unwind(|| empty[i]);
        assert!(caught.is_err());
        let m = last_panic().expect("the hook recorded the panic");
        assert!(
            m.starts_with("index out of bounds: the len is 0 but the index is 3 (")
                && m.contains("panic_hook.rs:"),
            "{m}"
        );
    }
}
