// Springs: the live figures of chapter 15, as custom elements.
//
//   <script type="module" src="springs.js"></script>
//   <springs-smoother seed="42" kernel="huber" inject></springs-smoother>
//
// The element's children (a fallback PNG, a caption) show until the script
// runs and stay in the DOM for readers without JavaScript. Rust owns the
// numbers and the pixels (web/pkg, built by scripts/build-wasm.sh); this file
// owns the DOM, the events and the animation loop, and does no arithmetic on
// the figure beyond sizing its canvas.
//
// DOM contract (tests rely on it): the element gets `data-ready` once its
// first frame is drawn and its controls are live; controls and readouts
// carry `data-testid`; every readout has role="status" and `data-value` with
// the raw number. What `data-ready` does not wait for: w15.1's second row of
// tiles (the same graph solved from the bad start; nothing drawn depends on
// it). That row reads "solving…" (`data-state="solving"`, `aria-busy`) and
// is solved in a task of its own once the first frame is on screen; then
// `data-state="solved"`. A control used before then solves both rows.
//
// Start-up: this file has no static imports, so it runs the moment it
// arrives: it asks for the .wasm at once and for every module at once (one
// round trip, not one per level of imports), and the download of the wasm
// overlaps the modules'. The wasm is compiled as it streams in, here, not
// once the modules are in and a figure asks for it: by then the bytes have
// usually arrived, and the compile (20–30 ms) would wait for the module
// graph. A page can start both even earlier with
// <link rel="modulepreload"> and <link rel="preload" as="fetch" crossorigin>
// (web/index.html does). Figures then start one at a time, the one on
// screen first (js/startup.js). Every element extends one base class,
// js/figure.js.

// The same URL and request mode as the wasm-bindgen loader's own fetch, so
// a page's <link rel="preload" as="fetch" crossorigin> serves it.
const wasm = fetch(new URL('pkg/springs_wasm_bg.wasm', import.meta.url)).then((response) => {
  if (!response.ok) throw new Error(`failed to fetch Wasm: ${response.status} ${response.statusText} fetching '${response.url}'`);
  // Streaming needs the application/wasm MIME type; a server without it gets the slower path.
  const streams = typeof WebAssembly.compileStreaming === 'function' && response.headers.get('content-type')?.split(';')[0].trim() === 'application/wasm';
  return streams ? WebAssembly.compileStreaming(response) : response.arrayBuffer().then((bytes) => WebAssembly.compile(bytes));
});
wasm.catch(() => {}); // a failed download is reported by the figures, not as an unhandled rejection

// Each element is defined as soon as its own module (and the shared ones)
// are here: w15.1 does not wait for the other figures' code. The shared
// modules are asked for now too, not a level of imports later.
const shared = import('./js/wasm.js').then((w) => {
  w.provideWasm(wasm);
  return w;
});
import('./pkg/springs_wasm.js').catch(() => {}); // wasm.js imports it (and reports a failure)
// Every module under js/ but the elements' and the worker: w15.1's first.
for (const path of ['./js/figure.js', './js/startup.js', './js/guard.js', './js/canvas.js', './js/dom.js', './js/input.js',
  './js/style.js', './js/theme.js', './js/announce.js', './js/graph-file.js', './js/presets.js', './js/visible.js',
  './js/wasm-incremental.js']) {
  import(path).catch(() => {}); // a failure is reported by the element modules that import it
}
for (const [tag, path, name] of [
  ['springs-smoother', './js/smoother.js', 'SpringsSmoother'],
  ['springs-sparsity', './js/sparsity.js', 'SpringsSparsity'],
  ['springs-orderings', './js/orderings.js', 'SpringsOrderings'],
  ['springs-kernels', './js/kernels.js', 'SpringsKernels'],
  ['springs-incremental', './js/incremental.js', 'SpringsIncremental'],
]) {
  Promise.all([import(path), shared]).then(([module]) => {
    if (!customElements.get(tag)) customElements.define(tag, module[name]);
  }, (e) => console.error(`<${tag}> could not load: ${e.message ?? e}`));
}
