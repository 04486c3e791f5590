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

import init, { Smoother } from './pkg/springs_wasm.js';

/** One wasm instance per page, shared by every figure. */
let wasm = null;
function loadWasm() {
  wasm ??= init();
  return wasm;
}

/** Milliseconds per LM trial while "run" animates: slow enough to read. */
const RUN_PACE_MS = 450;

const STYLE = `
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

const h = (tag, attrs = {}, ...children) => {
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
const scientific = (v) => {
  const [m, e] = v.toExponential(1).split('e');
  return `${m}×10${[...e.replace('+', '')].map((c) => SUPERSCRIPT[c]).join('')}`;
};

/** The w15.1 readouts: test id, tile name, unit, getter, formatter. */
const READOUTS = [
  ['rmse', 'Trajectory RMSE', 'm', 'rmse', (v) => v.toFixed(3)],
  ['landmark-rmse', 'Landmark RMSE', 'm', 'landmark_rmse', (v) => v.toFixed(3)],
  ['drift', 'Final drift', 'm', 'drift', (v) => v.toFixed(2)],
  ['cost', 'J', '', 'cost', (v) => (v >= 1000 ? v.toFixed(0) : v.toFixed(1))],
  ['iterations', 'LM trials', '', 'iterations', (v) => String(v)],
  ['false-weight', 'False closure weight', '', 'false_weight', (v) => (v >= 0.01 || v === 0 ? v.toFixed(3) : scientific(v))],
  ['false-sigma', 'False closure e', 'σ', 'false_sigma', (v) => (v >= 9.95 ? v.toFixed(0) : v.toFixed(1))],
];

const KERNEL_NAMES = { l2: 'L2 (least squares)', huber: 'Huber', cauchy: 'Cauchy', gm: 'Geman–McClure' };
const KERNEL_PARAM_NAME = { l2: 'scale', huber: 'k', cauchy: 'c', gm: 'c' };

class SpringsSmoother extends HTMLElement {
  static observedAttributes = ['scene', 'seed', 'inject', 'lie', 'kernel', 'kernel-param', 'init', 'ellipses'];

  #sm = null; // the wasm Smoother
  #memory = null;
  #ui = {};
  #css = { w: 0, h: 0 };
  #device = null;
  #frame = 0; // pending requestAnimationFrame id
  #running = false;
  #lastStep = 0;
  #resize = null;
  #syncing = false;
  #hovered = null;

  connectedCallback() {
    if (this.shadowRoot) {
      if (!this.#sm) this.#boot();
      return;
    }
    const root = this.attachShadow({ mode: 'open' });
    root.append(h('style', { text: STYLE }), this.#build());
    this.#boot();
  }

  disconnectedCallback() {
    // Moved elements reconnect in the same task; only free a removed one.
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#stop();
      this.#resize?.disconnect();
      this.#resize = null;
      this.#sm?.free();
      this.#sm = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (!this.#sm || this.#syncing) return;
    if (name === 'scene' || name === 'seed') {
      this.#sm.free();
      this.#sm = null;
      this.#boot();
      return;
    }
    this.#guard(() => this.#applyAttribute(name, value));
  }

  async #boot() {
    const ui = this.#ui;
    try {
      const exports = await loadWasm();
      this.#memory = exports.memory;
      const seed = Number(this.getAttribute('seed') ?? 42);
      this.#sm = new Smoother(this.getAttribute('scene') ?? 'apartment', seed);
      for (const name of ['inject', 'lie', 'kernel', 'kernel-param', 'init', 'ellipses']) {
        if (this.hasAttribute(name)) this.#applyAttribute(name, this.getAttribute(name));
      }
    } catch (e) {
      ui.status.replaceChildren(h('span', { class: 'error', text: `This figure could not start: ${e.message ?? e}` }));
      console.error(e);
      return;
    }
    ui.controls.disabled = false;
    this.#syncControls();
    this.#showReadouts();
    this.#observeSize();
    this.#invalidate();
  }

  /** Attributes pick defaults; they go through the same validation as the controls. */
  #applyAttribute(name, value) {
    const sm = this.#sm;
    switch (name) {
      case 'inject': sm.set_inject(value !== null && value !== 'false'); break;
      case 'lie': if (value !== null) sm.set_lie(Number(value)); break;
      case 'kernel': if (value !== null) sm.set_kernel(value); break;
      case 'kernel-param': if (value !== null) sm.set_kernel_param(Number(value)); break;
      case 'init': if (value !== null) sm.set_init(value); break;
      case 'ellipses': sm.set_ellipses(value !== null && value !== 'false'); break;
    }
    this.#syncControls();
    this.#invalidate();
  }

  #build() {
    const ui = this.#ui;
    ui.canvas = h('canvas', {
      tabindex: '0',
      role: 'img',
      'aria-label': 'The Apartment loop as springs: the estimate, dead reckoning, ground truth, landmarks and every factor coloured by its residual. Focus and use the arrow keys to name springs, tensest first.',
    });
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.#hint(null);

    ui.inject = h('button', { type: 'button', 'data-testid': 'inject', 'aria-pressed': 'false', text: 'False loop closure' });
    ui.lie = h('input', {
      type: 'range', min: '0', max: '5', step: '0.1', value: '1.6', 'data-testid': 'lie',
      'aria-label': 'False closure error in metres', id: 'lie',
    });
    ui.lieOut = h('output', { for: 'lie' });
    ui.kernel = h('select', { 'data-testid': 'kernel', id: 'kernel' },
      ...Object.entries(KERNEL_NAMES).map(([v, t]) => h('option', { value: v, text: t })));
    ui.param = h('input', {
      type: 'range', min: '0.1', max: '5', step: '0.1', value: '1', 'data-testid': 'kernel-param',
      id: 'kernel-param', 'aria-label': 'Kernel parameter in sigmas',
    });
    ui.paramOut = h('output', { for: 'kernel-param' });
    ui.paramName = h('label', { for: 'kernel-param', text: 'Kernel scale' });
    ui.init = h('select', { 'data-testid': 'init', id: 'init' },
      h('option', { value: 'odometry', text: 'dead reckoning' }),
      h('option', { value: 'bad', text: 'bad start (+25 % turns)' }));
    ui.ellipses = h('button', { type: 'button', 'data-testid': 'ellipses', 'aria-pressed': 'false', text: 'Ellipses' });
    ui.step = h('button', { type: 'button', 'data-testid': 'step', text: 'Step' });
    ui.run = h('button', { type: 'button', 'data-testid': 'run', class: 'primary', text: 'Run' });
    ui.reset = h('button', { type: 'button', 'data-testid': 'reset', text: 'Reset' });

    // Disabled until the wasm is ready.
    const controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      h('div', { class: 'group' }, h('span', { text: 'Inject' }), ui.inject),
      h('div', { class: 'group' }, h('label', { for: 'lie', text: 'Its error' }), h('div', { class: 'row' }, ui.lie, ui.lieOut)),
      h('div', { class: 'group' }, h('label', { for: 'kernel', text: 'Kernel on loop closures' }), ui.kernel),
      h('div', { class: 'group' }, ui.paramName, h('div', { class: 'row' }, ui.param, ui.paramOut)),
      h('div', { class: 'group' }, h('label', { for: 'init', text: 'Start from' }), ui.init),
      h('div', { class: 'group' }, h('span', { text: 'Levenberg–Marquardt' }), h('div', { class: 'row' }, ui.step, ui.run, ui.reset)),
      h('div', { class: 'group' }, h('span', { text: 'Marginals' }), ui.ellipses),
    );

    ui.values = {};
    ui.bad = {};
    const row = (cls, rowName, ids, prefix, suffix) => {
      const r = h('div', { class: `tilerow ${cls}`, role: 'group', 'aria-label': rowName.textContent }, rowName);
      for (const [id, name] of READOUTS) {
        const v = h('span', { role: 'status', 'data-testid': `${prefix}${id}`, 'data-value': '', 'aria-label': `${name}${suffix}` });
        ids[id] = v;
        r.append(h('div', { class: 'tile' }, h('span', { class: 'tile-name', text: name }), v));
      }
      return r;
    };
    ui.rowName = h('div', { class: 'rowname', text: 'from dead reckoning' });
    const tiles = h('div', { class: 'tiles' },
      row('main', ui.rowName, ui.values, '', ''),
      row('alt', h('div', { class: 'rowname', text: 'from the bad start' }), ui.bad, 'bad-', ', from the bad start'));
    ui.status = h('p', { class: 'status', 'aria-live': 'polite' });

    this.#wire();
    ui.controls = controls;
    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    return h('div', { class: 'figure' }, h('div', { class: 'stage' }, ui.canvas, ui.fallback), ui.hint, controls, tiles, ui.status);
  }

  #wire() {
    const ui = this.#ui;
    ui.inject.addEventListener('click', () => this.#change(() => this.#sm.set_inject(ui.inject.getAttribute('aria-pressed') !== 'true')));
    ui.lie.addEventListener('input', () => this.#change(() => this.#sm.set_lie(Number(ui.lie.value))));
    ui.kernel.addEventListener('change', () => this.#change(() => this.#sm.set_kernel(ui.kernel.value)));
    ui.param.addEventListener('input', () => this.#change(() => this.#sm.set_kernel_param(Number(ui.param.value))));
    ui.init.addEventListener('change', () => this.#change(() => this.#sm.set_init(ui.init.value)));
    ui.ellipses.addEventListener('click', () => this.#change(() => {
      this.#sm.set_ellipses(ui.ellipses.getAttribute('aria-pressed') !== 'true');
      ui.ellipses.setAttribute('aria-pressed', String(ui.ellipses.getAttribute('aria-pressed') !== 'true'));
    }));
    ui.step.addEventListener('click', () => this.#guard(() => {
      this.#stop();
      if (this.#sm.is_done) this.#sm.reset();
      this.#sm.step();
      this.#invalidate();
    }));
    ui.reset.addEventListener('click', () => this.#guard(() => {
      this.#stop();
      this.#sm.reset();
      this.#invalidate();
    }));
    ui.run.addEventListener('click', () => this.#guard(() => {
      if (this.#running) return this.#stop();
      this.#sm.reset();
      if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
        this.#sm.run_to_end();
        this.#invalidate();
        return;
      }
      this.#running = true;
      this.#lastStep = performance.now();
      ui.run.textContent = 'Pause';
      ui.run.setAttribute('aria-label', 'Pause the run');
      this.#invalidate();
    }));

    const c = ui.canvas;
    c.addEventListener('pointermove', (e) => {
      if (!this.#sm) return;
      const named = this.#sm.hover(e.offsetX, e.offsetY) ?? null;
      if (named === this.#hovered) return; // same spring (or none): nothing to redraw
      this.#hovered = named;
      this.#hint(named);
      this.#invalidate();
    });
    c.addEventListener('pointerleave', () => {
      if (!this.#sm) return;
      this.#hovered = null;
      this.#sm.clear_focus();
      this.#hint(null);
      this.#invalidate();
    });
    c.addEventListener('focus', () => {
      if (!this.#sm || !c.matches(':focus-visible')) return;
      this.#hint(this.#sm.focus_spring(1));
      this.#invalidate();
    });
    c.addEventListener('blur', () => {
      if (!this.#sm) return;
      this.#sm.clear_focus();
      this.#hint(null);
      this.#invalidate();
    });
    c.addEventListener('keydown', (e) => {
      if (!this.#sm) return;
      const moves = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1, PageDown: 10, PageUp: -10 };
      if (e.key in moves) {
        this.#hint(this.#sm.focus_spring(moves[e.key]));
      } else if (e.key === 'Home') {
        this.#sm.clear_focus();
        this.#hint(this.#sm.focus_spring(1));
      } else if (e.key === 'End') {
        this.#sm.clear_focus();
        this.#hint(this.#sm.focus_spring(-1));
      } else if (e.key === 'Escape') {
        this.#sm.clear_focus();
        this.#hint(null);
      } else {
        return;
      }
      e.preventDefault();
      this.#hovered = null;
      this.#invalidate();
    });
  }

  /** A settings change: stop any animation, apply (it re-solves), redraw. */
  #change(apply) {
    this.#guard(() => {
      this.#stop();
      apply();
      this.#syncControls();
      this.#invalidate();
    });
  }

  /**
   * Runs `f`; a refused input shows its message instead of throwing. The
   * readouts follow at once; the pixels follow on the next frame.
   */
  #guard(f) {
    if (!this.#sm) return;
    try {
      f();
      this.#ui.error = null;
    } catch (e) {
      this.#ui.error = e.message ?? String(e);
      this.#syncControls();
      this.#invalidate();
    }
    this.#showReadouts();
  }

  #stop() {
    if (!this.#running) return;
    this.#running = false;
    this.#ui.run.textContent = 'Run';
    this.#ui.run.removeAttribute('aria-label');
  }

  #hint(text) {
    const hint = this.#ui.hint;
    if (text) {
      hint.replaceChildren(h('b', { text: 'Spring: ' }), text);
    } else {
      hint.textContent = 'Hover a spring, or focus the figure and use the arrow keys, to name it and its residual e in σ.';
    }
  }

  /** Controls show the facade's settings (attributes may have set them). */
  #syncControls() {
    const ui = this.#ui;
    const sm = this.#sm;
    if (!sm) return;
    const inject = sm.inject;
    ui.inject.setAttribute('aria-pressed', String(inject));
    ui.lie.disabled = !inject;
    ui.lie.value = String(sm.lie);
    ui.lieOut.textContent = `${sm.lie.toFixed(1)} m`;
    ui.kernel.value = sm.kernel;
    const robust = sm.kernel !== 'l2';
    ui.param.disabled = !robust;
    ui.param.value = String(sm.kernel_param);
    ui.paramOut.textContent = robust ? `${sm.kernel_param.toFixed(1)} σ` : '—';
    ui.paramName.textContent = robust ? `Kernel ${KERNEL_PARAM_NAME[sm.kernel]}` : 'Kernel scale';
    ui.init.value = sm.init;
    ui.ellipses.setAttribute('aria-pressed', String(sm.ellipses));
  }

  #observeSize() {
    if (this.#resize) return;
    const c = this.#ui.canvas;
    this.#resize = new ResizeObserver(([entry]) => {
      const css = entry.contentBoxSize?.[0];
      this.#css = css ? { w: css.inlineSize, h: css.blockSize } : { w: c.clientWidth, h: c.clientHeight };
      this.#device = entry.devicePixelContentBoxSize?.[0] ?? null;
      this.#invalidate();
    });
    try {
      this.#resize.observe(c, { box: 'device-pixel-content-box' });
    } catch {
      this.#resize.observe(c); // Safari: no device-pixel-content-box
    }
    // Zooming or moving to another screen changes devicePixelRatio.
    const watchDpr = () => {
      matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener('change', () => {
        watchDpr();
        this.#invalidate();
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
  #backing() {
    const dpr = window.devicePixelRatio || 1;
    const { w, h } = this.#css;
    let bw = Math.round(w * dpr);
    let bh = Math.round(h * dpr);
    const d = this.#device;
    if (d && Math.abs(d.inlineSize - w * dpr) < 1.5 && Math.abs(d.blockSize - h * dpr) < 1.5) {
      bw = d.inlineSize;
      bh = d.blockSize;
    }
    return { w: Math.min(bw, 4096), h: Math.min(bh, 4096), dpr };
  }

  #invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame((t) => this.#draw(t));
  }

  #draw(now) {
    this.#frame = 0;
    const sm = this.#sm;
    if (!sm) return;
    const { w, h: hh, dpr } = this.#backing();
    if (w < 1 || hh < 1) return;
    try {
      if (this.#running && now - this.#lastStep >= RUN_PACE_MS) {
        this.#lastStep = now;
        if (!sm.step()) this.#stop();
      }
      sm.render(w, hh, dpr);
      const c = this.#ui.canvas;
      if (c.width !== w || c.height !== hh) {
        c.width = w;
        c.height = hh;
      }
      // A fresh view every frame: growing wasm memory detaches old ones.
      const pixels = new Uint8ClampedArray(this.#memory.buffer, sm.pixels_ptr(), sm.pixels_len());
      c.getContext('2d').putImageData(new ImageData(pixels, w, hh), 0, 0);
    } catch (e) {
      this.#stop();
      this.#ui.error = e.message ?? String(e);
    }
    this.#showReadouts();
    if (this.#running) this.#invalidate();
    if (!this.hasAttribute('data-ready')) {
      this.#ui.fallback.remove();
      this.#syncing = true;
      this.setAttribute('data-ready', '');
      this.#syncing = false;
      this.dispatchEvent(new CustomEvent('springs-ready', { bubbles: true }));
    }
  }

  #showReadouts() {
    const sm = this.#sm;
    const ui = this.#ui;
    const fill = (el, value, fmt, unit) => {
      const known = value !== undefined && value !== null && Number.isFinite(value);
      el.dataset.value = known ? String(value) : '';
      el.replaceChildren(known ? fmt(value) : '—');
      if (known && unit) el.append(h('span', { class: 'unit', text: unit }));
    };
    for (const [id, , unit, getter, fmt] of READOUTS) {
      fill(ui.values[id], sm[getter], fmt, unit);
      fill(ui.bad[id], sm[`bad_${getter}`], fmt, unit);
    }
    ui.rowName.textContent = sm.init === 'bad' ? 'from the bad start' : 'from dead reckoning';
    const text = `${sm.status()} · ${sm.worst()}`;
    if (ui.error) {
      ui.status.replaceChildren(h('span', { class: 'error', text: ui.error }), ` · ${text}`);
    } else if (ui.status.textContent !== text) {
      ui.status.textContent = text;
    }
  }
}

/**
 * w15.2–w15.4 until their issues land: the element's still (a PNG rendered
 * by `springs render`), labelled as such.
 */
class ComingSoon extends HTMLElement {
  static figure = '';
  static title = '';
  connectedCallback() {
    if (this.shadowRoot) return;
    const { figure, title } = this.constructor;
    this.attachShadow({ mode: 'open' }).append(
      h('style', { text: STYLE }),
      h('div', { class: 'figure' },
        h('div', { class: 'still' }, h('slot')),
        h('p', { class: 'soon', role: 'note' },
          h('strong', { text: `${figure} · ${title}` }),
          ' — a still of the figure; the live version is coming soon.')),
    );
    this.setAttribute('data-ready', '');
  }
}

class SpringsSparsity extends ComingSoon {
  static figure = 'w15.2';
  static title = 'Sparsity: Ω is a picture of the graph';
}
class SpringsOrderings extends ComingSoon {
  static figure = 'w15.3';
  static title = 'Ordering is the algorithm';
}
class SpringsKernels extends ComingSoon {
  static figure = 'w15.4';
  static title = 'Robust kernels: ρ, influence and weight';
}

for (const [tag, cls] of [
  ['springs-smoother', SpringsSmoother],
  ['springs-sparsity', SpringsSparsity],
  ['springs-orderings', SpringsOrderings],
  ['springs-kernels', SpringsKernels],
]) {
  if (!customElements.get(tag)) customElements.define(tag, cls);
}
