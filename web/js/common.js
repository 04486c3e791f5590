// Shared by every figure element: the one wasm instance, the base styles,
// a tiny DOM builder and number formatting. No figure arithmetic here.

import init, * as springs from '../pkg/springs_wasm.js';

export { springs };

/** The wasm module springs.js started compiling before the modules arrived, if any. */
let early = null;
/** springs.js hands over its early compile of the .wasm (a promise of a WebAssembly.Module). */
export function provideWasm(module) {
  early ??= module;
}

/** One wasm instance per page, shared by every figure; resolves to its exports (memory). */
let wasm = null;
export function loadWasm() {
  wasm ??= init(early ? { module_or_path: early } : undefined).then((exports) => {
    // The panic hook hands its message over just before the trap.
    springs.on_panic?.((message) => { lastPanic = message; });
    return exports;
  });
  return wasm;
}

/**
 * A figure's start: the page's one wasm instance, and the figure's turn.
 * Figures start one at a time, so the one in front of the reader is
 * interactive first and the others do not compete with it for the main
 * thread: a figure on screen (or within half a screen of it) starts as soon
 * as the one before it has its first frame on screen, the first in the page
 * first; one further away waits until the page is idle. Resolves to
 * `{ exports, done }`: call `done()` once the first frame is drawn (or there
 * was nothing to draw: a hidden figure), and the next figure starts. If the
 * wasm failed to load, the turn is given back and the failure thrown.
 */
export async function startFigure(el) {
  const [loaded, done] = await Promise.all([
    loadWasm().then((exports) => {
      measureUnreported();
      return { exports };
    }, (error) => ({ error })),
    startTurn(el),
  ]);
  if (loaded.error) {
    done();
    throw loaded.error;
  }
  return { exports: loaded.exports, done };
}

/** Elements whose start is under way. */
const booting = new WeakSet();

/**
 * A figure element's start, the same for every figure: the wasm and the
 * figure's turn ([`startFigure`]; `{ waitTurn: false }` for a restart that
 * must not queue), nothing if the element was removed meanwhile, then
 * `make(exports)` — a failure there reads "This figure could not start: …"
 * in `status` — and `ready()`, which draws the first frame; the next figure's
 * turn comes after it, or after the promise it may return settles (work the
 * first frame does not need, done once that frame is on screen: w15.1's
 * second row). A second call while one is under way (the element was moved)
 * leaves that start to carry on.
 */
export async function bootFigure(el, status, make, ready, { waitTurn = true } = {}) {
  if (booting.has(el)) return;
  booting.add(el);
  let done = () => {};
  let after = null;
  try {
    try {
      let exports;
      if (waitTurn) ({ exports, done } = await startFigure(el));
      else exports = await loadWasm();
      if (!el.isConnected) return; // removed while it waited
      make(exports);
    } catch (e) {
      status.replaceChildren(h('span', { class: 'error', text: `This figure could not start: ${e.message ?? e}` }));
      console.error(e);
      return;
    }
    after = ready();
  } finally {
    booting.delete(el);
    if (typeof after?.then === 'function') after.then(done, done);
    else done();
  }
}

/** Figures waiting for their turn: element → { near, resolve, promise }. */
const waiting = new Map();
/** Whether a figure is starting now. */
let starting = false;
let idleAsked = false;
let pendingAsked = false;
let nearObserver = null;

function startTurn(el) {
  let entry = waiting.get(el);
  if (!entry) {
    let resolve;
    const promise = new Promise((ok) => { resolve = ok; });
    entry = { near: false, known: false, resolve, promise };
    waiting.set(el, entry);
    nearObserver ??= new IntersectionObserver((entries) => {
      for (const e of entries) {
        const w = waiting.get(e.target);
        if (w) {
          w.near = e.isIntersecting;
          w.known = true;
        }
      }
      nextStart();
    }, { rootMargin: `${NEAR * 100}% 0px` });
    nearObserver.observe(el); // its first report (after layout) calls nextStart
  }
  return entry.promise;
}

/** "Near" the screen: within this fraction of its height above or below. */
const NEAR = 0.5;

/**
 * Once the wasm is ready, the figures the observer has not reported on yet
 * are measured now: its first report comes with the next frame (after a
 * layout and a task of its own), and a figure on screen should not wait for
 * it to learn that it is. One forced layout, which the first figure needs
 * anyway (it measures its canvas); the same test as the observer's.
 */
function measureUnreported() {
  let measured = false;
  for (const [el, entry] of waiting) {
    if (entry.known || !el.isConnected) continue;
    entry.near = isNear(el);
    entry.known = true;
    measured = true;
  }
  if (measured) nextStart();
}

/** The observer's test, measured now: rendered, and within NEAR screens of the viewport. */
function isNear(el) {
  const r = el.getBoundingClientRect();
  const margin = NEAR * innerHeight;
  return el.getClientRects().length > 0 && r.bottom >= -margin && r.top <= innerHeight + margin
    && r.right >= 0 && r.left <= innerWidth;
}

/** How long after navigation a figure waits for an earlier one's module (a module that fails to load must not hold the others). */
const PENDING_WAIT_MS = 3000;

/**
 * A figure element before `el` in the page, near the screen, whose module
 * has not arrived yet (not defined): `el` waits for it, so the first figure
 * in the page starts first whichever module the network delivers first.
 */
function earlierPending(el) {
  if (performance.now() > PENDING_WAIT_MS) return null;
  for (const p of document.querySelectorAll(':not(:defined)')) {
    if (p.localName.startsWith('springs-') && (p.compareDocumentPosition(el) & Node.DOCUMENT_POSITION_FOLLOWING) && isNear(p)) {
      return p;
    }
  }
  return null;
}

/** The waiting figures in page order (a removed one gives up its place). */
function inPageOrder() {
  for (const [el, entry] of waiting) {
    if (!el.isConnected) {
      waiting.delete(el);
      nearObserver.unobserve(el);
      entry.resolve(() => {});
    }
  }
  return [...waiting.keys()].sort((a, b) =>
    (a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
}

/** Starts the next figure, if none is starting: a near one now, else one when idle. */
function nextStart() {
  if (starting) return;
  const order = inPageOrder();
  const at = order.findIndex((el) => waiting.get(el).near);
  const next = order[at];
  // A waiting figure before it that is not measured yet may be nearer the
  // top: the measurement (or the observer's report) calls back here.
  if (next && order.slice(0, at).some((el) => !waiting.get(el).known)) return;
  const candidate = next ?? order[0];
  const pending = candidate && earlierPending(candidate);
  if (pending) {
    if (!pendingAsked) {
      pendingAsked = true;
      const wait = Math.max(0, PENDING_WAIT_MS - performance.now());
      Promise.race([customElements.whenDefined(pending.localName), new Promise((ok) => setTimeout(ok, wait))])
        .then(() => {
          pendingAsked = false;
          nextStart();
        });
    }
  } else if (next) {
    grant(next);
  } else if (order.length && !idleAsked) {
    idleAsked = true;
    const later = () => {
      idleAsked = false;
      if (starting) return;
      const [first] = inPageOrder();
      if (first) grant(first);
    };
    if (typeof requestIdleCallback === 'function') requestIdleCallback(later, { timeout: 1000 });
    else setTimeout(later, 200); // Safari before 18: no requestIdleCallback
  }
}

/** Resolves in the first task after the next frame reaches the screen (and any input queued behind it). */
export const afterPaint = () => new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));

function grant(el) {
  const entry = waiting.get(el);
  waiting.delete(el);
  nearObserver.unobserve(el);
  starting = true;
  let released = false;
  entry.resolve(() => {
    if (released) return;
    released = true;
    starting = false;
    // The next start waits for this figure's frame to reach the screen
    // (and for any input waiting behind it), not just for its data-ready.
    afterPaint().then(nextStart);
  });
}

/**
 * Resolves once `el` is on screen (at once if it is): work a reader only
 * sees there (w15.3's timing batches and size sweep) waits for it, and
 * pauses while the figure is scrolled away.
 */
export function whenVisible(el) {
  let entry = visibility.get(el);
  if (!entry) {
    entry = { visible: false, known: false, waiters: [] };
    visibility.set(el, entry);
    visibleObserver ??= new IntersectionObserver((entries) => {
      for (const e of entries) {
        const v = visibility.get(e.target);
        if (!v) continue;
        v.known = true;
        v.visible = e.isIntersecting;
        if (v.visible) for (const ok of v.waiters.splice(0)) ok();
      }
    });
    visibleObserver.observe(el);
  }
  if (entry.known && entry.visible) return Promise.resolve();
  return new Promise((ok) => entry.waiters.push(ok));
}

const visibility = new WeakMap();
let visibleObserver = null;

/** The message of a panic whose trap no figure has reported yet. */
let lastPanic = null;

/** wasm-bindgen's own refusals once an object is dead (freed, or trapped mid-call). */
const BROKEN = /null pointer passed to rust|recursive use of an object detected|attempted to take ownership of Rust value while it was borrowed/;

/**
 * Why a wasm call left its figure unusable — a trap (a Rust panic, with the
 * hook's message; or "unreachable", "memory access out of bounds") or a dead
 * object — or null for an ordinary refusal (a JsError naming a bad input),
 * which the figure shows and survives.
 */
export function wasmFailure(e) {
  if (e instanceof WebAssembly.RuntimeError) {
    const message = lastPanic ?? e.message;
    lastPanic = null;
    return message;
  }
  if (e instanceof Error && BROKEN.test(e.message)) return e.message;
  return null;
}

/**
 * Every element's wasm figure goes through this: `guarded(new springs.X(…),
 * ui.status, () => { this.#x = null; })`. Calls and getters pass through;
 * refusals are rethrown as they are. The first trap or dead-object error
 * stops the figure: "This figure stopped: <message>" replaces its status
 * line (role=alert), the canvas dims, the controls are disabled, `onStop`
 * runs (drop the handle), and every later use throws that same error.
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

export const STYLE = `
:host { display: block; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  color: #222; --accent: #0072b2; --line: #d9d7d0; --wash: #f6f5f1; --warn: #9c2a00; }
:host([hidden]) { display: none; }
* { box-sizing: border-box; }
.figure { border: 1px solid var(--line); border-radius: 10px; background: #fff; overflow: hidden; }
.stage { position: relative; width: 100%; aspect-ratio: 880 / 420; min-height: 260px; background: #fff; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; cursor: crosshair; }
/* Until the first frame, the element's own fallback (a PNG) shows in place. */
.fallback { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; background: #fff; }
::slotted(img) { display: block !important; width: 100% !important; height: 100% !important; object-fit: contain; border: 0 !important; border-radius: 0 !important; }
::slotted(:not(img)) { display: none; }
canvas:focus-visible { outline: 3px solid var(--accent); outline-offset: -3px; }
.hint { margin: 0; padding: 6px 14px; min-height: 2.2em; font-size: 13.5px; color: #555;
  border-top: 1px solid var(--line); background: var(--wash); }
.hint b { color: #222; font-weight: 600; }
.controls { display: flex; flex-wrap: wrap; gap: 10px 18px; align-items: end; padding: 12px 14px;
  margin: 0; min-width: 0; border: 0; border-top: 1px solid var(--line); }
.group { display: flex; flex-direction: column; gap: 3px; min-width: 0; }
.group > span, .group > label { font-size: 12px; letter-spacing: .02em; text-transform: uppercase; color: #666; }
.row { display: flex; gap: 6px; align-items: center; }
button, select, input { font: inherit; font-size: 14px; }
button { border: 1px solid #b9b6ad; background: #fff; color: #222; border-radius: 7px; padding: 6px 12px;
  cursor: pointer; min-height: 34px; }
button:hover { background: var(--wash); }
button:focus-visible, select:focus-visible, input:focus-visible { outline: 3px solid var(--accent); outline-offset: 1px; }
button[aria-pressed="true"] { background: #e7f0f7; border-color: var(--accent); color: #00507d; font-weight: 600; }
button[data-testid="inject"][aria-pressed="true"] { background: #fbe9df; border-color: #d55e00; color: var(--warn); }
button[data-testid="inject"][aria-pressed="true"]::before { content: "✓ "; }
button.primary { background: var(--accent); border-color: var(--accent); color: #fff; }
button.primary:hover { background: #005f94; }
button:disabled, select:disabled, input:disabled { opacity: .45; cursor: not-allowed; }
select { border: 1px solid #b9b6ad; border-radius: 7px; padding: 5px 8px; background: #fff; min-height: 34px; }
input[type=range] { width: 150px; accent-color: var(--accent); }
output { font-variant-numeric: tabular-nums; min-width: 3.6em; font-size: 14px; }
.tiles { border-top: 1px solid var(--line); font-variant-numeric: tabular-nums; }
.tilerow { display: grid; grid-template-columns: 8.5em repeat(7, minmax(0, 1fr)); align-items: end;
  border-bottom: 1px solid var(--line); }
.tilerow > * { padding: 8px 10px; min-width: 0; }
.tile { display: flex; flex-direction: column; gap: 1px; }
.tile-name { font-size: 12px; line-height: 1.25; color: #666; }
.alt .tile-name { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); }
.rowname { font-size: 13px; line-height: 1.3; color: #555; align-self: center; }
.tiles [role=status] { font-size: 18px; font-weight: 650; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }
.alt { background: var(--wash); }
.alt [role=status] { font-size: 14.5px; font-weight: 500; color: #444; }
.tiles .unit { font-size: 12px; font-weight: 400; color: #777; margin-left: 2px; }
.status { margin: 0; padding: 7px 14px 9px; font-size: 13px; color: #555; }
.error { color: var(--warn); font-weight: 600; }
.stopped.status { color: var(--warn); font-weight: 600; background: #fbe9df; border-top: 1px solid var(--line); }
.figure.stopped canvas { opacity: .35; }
@media (max-width: 640px) {
  .stage { aspect-ratio: 360 / 440; }
  .controls { gap: 10px 14px; }
  .tilerow { grid-template-columns: repeat(4, minmax(0, 1fr)); }
  .rowname { grid-column: 1 / -1; padding-bottom: 0; font-weight: 600; }
  .alt .tile-name { position: static; width: auto; height: auto; clip-path: none; }
  .tiles [role=status] { font-size: 16px; }
}
@media (max-width: 400px) {
  .tilerow { grid-template-columns: repeat(3, minmax(0, 1fr)); }
}
.still { background: #fff; min-height: 80px; }
.soon { margin: 0; padding: 9px 14px; font-size: 13.5px; color: #555; background: var(--wash);
  border-top: 1px solid var(--line); }
.soon strong { color: #222; font-weight: 600; }
`;

export const h = (tag, attrs = {}, ...children) => {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v == null) continue;
    if (k === 'text') el.textContent = v;
    else el.setAttribute(k, v === true ? '' : v);
  }
  el.append(...children);
  return el;
};

/** 8.7×10⁻⁷, as the figure writes small numbers. */
const SUPERSCRIPT = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };
export const scientific = (v) => {
  const [m, e] = v.toExponential(1).split('e');
  return `${m}×10${[...e.replace('+', '')].map((c) => SUPERSCRIPT[c]).join('')}`;
};

/**
 * A canvas's size in CSS and device pixels, kept current by a
 * ResizeObserver and a devicePixelRatio watch; `onChange` runs whenever the
 * backing size moves (resizing, zooming, moving to another screen). The size
 * is known at once (measured on construction), so a figure can draw its
 * first frame without waiting for the observer; the observer's first report
 * then redraws only if it disagrees.
 */
export class CanvasSize {
  /** CSS pixels of the canvas's content box. */
  css = { w: 0, h: 0 };
  #device = null;
  #observer;
  /** The backing size last handed out: what the canvas was drawn at. */
  #last = null;

  constructor(canvas, onChange) {
    const box = canvas.getBoundingClientRect();
    this.css = { w: box.width, h: box.height };
    const changed = () => {
      const before = this.#last;
      const now = this.#compute();
      if (!before || now.w !== before.w || now.h !== before.h || now.dpr !== before.dpr) onChange();
    };
    this.#observer = new ResizeObserver(([entry]) => {
      const css = entry.contentBoxSize?.[0];
      this.css = css ? { w: css.inlineSize, h: css.blockSize } : { w: canvas.clientWidth, h: canvas.clientHeight };
      this.#device = entry.devicePixelContentBoxSize?.[0] ?? null;
      changed();
    });
    try {
      this.#observer.observe(canvas, { box: 'device-pixel-content-box' });
    } catch {
      this.#observer.observe(canvas); // Safari: no device-pixel-content-box
    }
    const watchDpr = () => {
      matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
        if (!this.#observer) return;
        watchDpr();
        onChange();
      }, { once: true });
    };
    watchDpr();
  }

  /**
   * The canvas's backing size in device pixels. The browser's own
   * device-pixel box is exact (it knows how the CSS box snaps to pixels),
   * but it is only trusted when it agrees with CSS size × devicePixelRatio:
   * emulated pixel ratios (headless, devtools) report it unscaled.
   */
  backing() {
    this.#last = this.#compute();
    return this.#last;
  }

  #compute() {
    const dpr = window.devicePixelRatio || 1;
    const { w, h } = this.css;
    let bw = Math.round(w * dpr);
    let bh = Math.round(h * dpr);
    const d = this.#device;
    if (d && Math.abs(d.inlineSize - w * dpr) < 1.5 && Math.abs(d.blockSize - h * dpr) < 1.5) {
      bw = d.inlineSize;
      bh = d.blockSize;
    }
    return { w: Math.min(bw, 4096), h: Math.min(bh, 4096), dpr };
  }

  disconnect() {
    this.#observer?.disconnect();
    this.#observer = null;
  }
}

/**
 * Draws `figure` (a wasm facade with render / pixels_ptr / pixels_len) into
 * `canvas` at `w × h` device pixels: Rust renders into wasm memory, the
 * canvas's backing store follows the size, and the straight-alpha pixels
 * are put. The view over wasm memory is made fresh each time: growing
 * memory detaches old ones. Throws what `render` throws.
 */
export function paint(canvas, figure, memory, w, h, dpr) {
  figure.render(w, h, dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const pixels = new Uint8ClampedArray(memory.buffer, figure.pixels_ptr(), figure.pixels_len());
  canvas.getContext('2d').putImageData(new ImageData(pixels, w, h), 0, 0);
}

/**
 * After a figure's first frame, once: its no-JS fallback goes, `data-ready`
 * is set (not an observed attribute, so no attributeChangedCallback) and
 * `springs-ready` fires. Returns whether this call did it.
 */
export function markReady(el, fallback) {
  if (el.hasAttribute('data-ready')) return false;
  fallback.remove();
  el.setAttribute('data-ready', '');
  el.dispatchEvent(new CustomEvent('springs-ready', { bubbles: true }));
  return true;
}
