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

import { SpringsSmoother } from './js/smoother.js';
import { SpringsSparsity } from './js/sparsity.js';
import { SpringsOrderings } from './js/orderings.js';
import { SpringsKernels } from './js/kernels.js';

for (const [tag, cls] of [
  ['springs-smoother', SpringsSmoother],
  ['springs-sparsity', SpringsSparsity],
  ['springs-orderings', SpringsOrderings],
  ['springs-kernels', SpringsKernels],
]) {
  if (!customElements.get(tag)) customElements.define(tag, cls);
}
