// The page's one wasm instance, shared by every figure, and the message the
// panic hook hands over just before a trap (guard.js reports it).

import init, * as springs from '../pkg/springs_wasm.js';

export { springs };

/** The wasm module springs.js started compiling before the modules arrived, if any. */
let early = null;
/** springs.js hands over its early compile of the .wasm (a promise of a WebAssembly.Module). */
export function provideWasm(module) {
  early ??= module;
}

/** One wasm instance per page; resolves to its exports (memory). */
let wasm = null;
export function loadWasm() {
  wasm ??= init(early ? { module_or_path: early } : undefined).then((exports) => {
    springs.on_panic?.((message) => { lastPanic = message; });
    return exports;
  });
  return wasm;
}

/** The message of a panic whose trap no figure has reported yet. */
let lastPanic = null;
/** That message, once: the figure that reports the trap takes it. */
export function takePanic() {
  const message = lastPanic;
  lastPanic = null;
  return message;
}
