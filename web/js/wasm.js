// The page's wasm instances, one per module, and the message a panic hook
// hands over just before a trap (guard.js reports it). Two modules: the
// chapter's four figures (pkg/springs_wasm*, fetched by springs.js at once)
// and the incremental figure beyond the chapter (pkg/springs_incremental*,
// js/wasm-incremental.js, fetched only when a <springs-incremental> asks), so
// a page of the chapter's figures does not download iSAM2.

import init, * as springs from '../pkg/springs_wasm.js';

export { springs };

/** The chapter module springs.js started compiling before the modules arrived, if any. */
let early = null;
/** springs.js hands over its early compile of the .wasm (a promise of a WebAssembly.Module). */
export function provideWasm(module) {
  early ??= module;
}

/** The message of a panic whose trap no figure has reported yet (from any module). */
let lastPanic = null;

/** One wasm-bindgen module: `load()` makes its one instance and resolves to its exports (memory). */
export class WasmModule {
  #init;
  #bindings;
  #early;
  #loaded = null;

  /** `init` and the bindings (`* as`) of a wasm-bindgen `--target web` module; `early()` its early compile, if any. */
  constructor(init, bindings, early = () => null) {
    this.#init = init;
    this.#bindings = bindings;
    this.#early = early;
  }

  /** The bindings: the module's classes and functions. */
  get bindings() {
    return this.#bindings;
  }

  load() {
    const module = this.#early();
    this.#loaded ??= this.#init(module ? { module_or_path: module } : undefined).then((exports) => {
      this.#bindings.on_panic?.((message) => { lastPanic = message; });
      return exports;
    });
    return this.#loaded;
  }
}

/** The chapter's figures. */
export const chapterWasm = new WasmModule(init, springs, () => early);

/** The chapter module's instance; resolves to its exports (memory). */
export function loadWasm() {
  return chapterWasm.load();
}

/** That message, once: the figure that reports the trap takes it. */
export function takePanic() {
  const message = lastPanic;
  lastPanic = null;
  return message;
}
