// The trap guard: a wasm figure whose call trapped (a Rust panic,
// "unreachable", "memory access out of bounds") or whose object is dead is
// stopped, and says so inside itself, instead of going blank or throwing on
// every later event. An ordinary refusal (a JsError naming a bad input)
// passes through: the figure shows it and carries on (figure.js, guard()).

import { h } from './dom.js';
import { takePanic } from './wasm.js';

/** wasm-bindgen's own refusals once an object is dead (freed, or trapped mid-call). */
const BROKEN = /null pointer passed to rust|recursive use of an object detected|attempted to take ownership of Rust value while it was borrowed/;

/**
 * Why a wasm call left its figure unusable — a trap (with the panic hook's
 * message when there is one) or a dead object — or null for an ordinary
 * refusal, which the figure shows and survives.
 */
export function wasmFailure(e) {
  if (e instanceof WebAssembly.RuntimeError) return takePanic() ?? e.message;
  if (e instanceof Error && BROKEN.test(e.message)) return e.message;
  return null;
}

/**
 * Every element's wasm figure goes through this (figure.js does it):
 * calls and getters pass through; refusals are rethrown as they are. The
 * first trap or dead-object error stops the figure: "This figure stopped:
 * <message>" replaces its status line (role=alert), the canvas dims, the
 * controls are disabled, `onStop` runs (drop the handle), and every later
 * use throws that same error.
 */
export function guarded(figure, status, onStop = () => {}) {
  let stopped = null;
  const fail = (e) => {
    const message = wasmFailure(e);
    if (message === null) return e;
    if (!stopped) {
      stopped = new Error(`This figure stopped: ${message}`);
      console.error(stopped.message, e);
      showStopped(status, stopped.message);
      onStop();
    }
    return stopped;
  };
  const wrappers = new Map(); // method → its guarded twin
  return new Proxy(figure, {
    get(target, prop) {
      if (stopped) {
        if (prop === 'free') return () => {}; // a trapped object cannot be freed safely
        throw stopped;
      }
      let value;
      try {
        value = Reflect.get(target, prop, target);
      } catch (e) {
        throw fail(e);
      }
      if (typeof value !== 'function') return value;
      let wrapper = wrappers.get(value);
      if (!wrapper) {
        wrapper = (...args) => {
          if (stopped) throw stopped;
          try {
            return value.apply(target, args);
          } catch (e) {
            throw fail(e);
          }
        };
        wrappers.set(value, wrapper);
      }
      return wrapper;
    },
  });
}

/** The stopped figure's alert, in place of its status line. */
function showStopped(status, text) {
  if (!status) return;
  const alert = h('p', { class: 'status stopped', role: 'alert', 'data-testid': 'stopped', text });
  status.hidden = true;
  status.after(alert);
  const root = status.getRootNode();
  status.closest('.figure')?.classList.add('stopped');
  for (const el of root.querySelectorAll?.('fieldset, button, select, input') ?? []) el.disabled = true;
  root.querySelector?.('canvas')?.setAttribute('aria-label', text);
}
