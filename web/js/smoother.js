// w15.1 the loop-closure smoother: <springs-smoother>.

import { loadWasm, springs, STYLE, h, scientific } from './common.js';

/** Milliseconds per LM trial while "run" animates: slow enough to read. */
const RUN_PACE_MS = 450;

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

/** The back ends on the loop closures, in the facade's menu order. */
const KERNEL_NAMES = {
  l2: 'L2 (least squares)',
  huber: 'Huber',
  cauchy: 'Cauchy',
  gm: 'Geman–McClure',
  dcs: 'Dynamic covariance scaling',
  'gnc-gm': 'GNC → Geman–McClure',
};
/** Each back end's parameter: its name and unit (DCS's Φ is in σ²). */
const KERNEL_PARAM = {
  l2: ['scale', 'σ'], huber: ['k', 'σ'], cauchy: ['c', 'σ'], gm: ['c', 'σ'], dcs: ['Φ', 'σ²'], 'gnc-gm': ['c', 'σ'],
};

export class SpringsSmoother extends HTMLElement {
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
      this.#sm = new springs.Smoother(this.getAttribute('scene') ?? 'apartment', seed);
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
    const [param, unit] = KERNEL_PARAM[sm.kernel] ?? ['scale', 'σ'];
    ui.paramOut.textContent = robust ? `${sm.kernel_param.toFixed(1)} ${unit}` : '—';
    ui.paramName.textContent = robust ? `Kernel ${param}` : 'Kernel scale';
    ui.param.setAttribute('aria-label', `Kernel parameter ${param} in ${unit === 'σ²' ? 'sigmas squared' : 'sigmas'}`);
    // Graduated non-convexity steps one stage of its μ schedule at a time.
    ui.step.title = sm.kernel === 'gnc-gm' ? 'One GNC stage: an LM solve at the next μ' : 'One LM trial';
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
