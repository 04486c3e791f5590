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
// first frame is drawn; controls and readouts carry `data-testid`; every
// readout has role="status" and `data-value` with the raw number.
//
// Start-up: this file has no static imports, so it runs the moment it
// arrives: it asks for the .wasm at once and for every module at once (one
// round trip, not one per level of imports), and the download of the wasm
// overlaps the modules'. A page can start both even earlier with
// <link rel="modulepreload"> and <link rel="preload" as="fetch" crossorigin>
// (web/index.html does). Figures then start one at a time, the one on
// screen first (common.js, startTurn).

// The same URL and request mode as the wasm-bindgen loader's own fetch, so
// a page's <link rel="preload" as="fetch" crossorigin> serves it.
const wasm = fetch(new URL('pkg/springs_wasm_bg.wasm', import.meta.url));
wasm.catch(() => {}); // a failed download is reported by the figures, not as an unhandled rejection

const [common, smoother, sparsity, orderings, kernels] = await Promise.all([
  import('./js/common.js'),
  import('./js/smoother.js'),
  import('./js/sparsity.js'),
  import('./js/orderings.js'),
  import('./js/kernels.js'),
  import('./pkg/springs_wasm.js'),
]);
common.provideWasm(wasm);

for (const [tag, cls] of [
  ['springs-smoother', smoother.SpringsSmoother],
  ['springs-sparsity', sparsity.SpringsSparsity],
  ['springs-orderings', orderings.SpringsOrderings],
  ['springs-kernels', kernels.SpringsKernels],
]) {
  if (!customElements.get(tag)) customElements.define(tag, cls);
}
