// w15.4 the kernel influence plot: <springs-kernels>.
//
//   <springs-kernels param="1" e="30" outlier="12" start="9" axis="linear"
//                    kernels="l2 huber cauchy gm"></springs-kernels>
//
// Every number (readouts, the estimate, GNC's frames, where a press lands,
// how far a key moves the marker) comes from the wasm Kernels facade; this
// file owns the DOM, the events and the animation loop.

import { bootFigure, springs, STYLE, h, guarded, CanvasSize, paint, markReady } from './common.js';

/** Milliseconds per GNC frame while it animates: slow enough to watch μ fall. */
const GNC_PACE_MS = 260;

/** The toggles and readout rows, in the figure's order. */
const KERNELS = ['l2', 'huber', 'cauchy', 'gm', 'dcs', 'tls'];
/** Their names on the page (the DOM is built before the wasm has loaded). */
const LABELS = { l2: 'L2', huber: 'Huber', cauchy: 'Cauchy', gm: 'Geman–McClure', dcs: 'DCS', tls: 'TLS' };

/** Sliders: test id, label, min, max, step, setter. Ranges are the facade's. */
const SLIDERS = [
  ['param', 'Kernel k = c', '0.1', '10', '0.1', 'set_param'],
  ['e', 'Marker e', '0', '40', '0.1', 'set_e'],
  ['outlier', 'Outlier at', '2', '38', '0.1', 'set_outlier'],
  ['start', 'Initial guess', '-6', '42', '0.1', 'set_start'],
];

const EXTRA_STYLE = `
.stage { aspect-ratio: 880 / 440; }
@media (max-width: 640px) { .stage { aspect-ratio: 360 / 580; } }
.hint .live { display: block; min-height: 1.45em; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; color: #333; }
.hint .how { display: block; }
.toggles { display: flex; flex-wrap: wrap; gap: 6px; }
.readouts { border-top: 1px solid var(--line); overflow-x: auto; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; font-size: 14px; }
caption { text-align: left; padding: 8px 14px 2px; font-size: 13px; color: #555; }
/* Symbols (k, c, e, σ) must keep their case. */
.group > span, .group > label { text-transform: none; font-size: 12.5px; letter-spacing: 0; }
th, td { padding: 5px 14px; text-align: right; border-bottom: 1px solid var(--line); white-space: nowrap; }
th { font-weight: 500; color: #555; font-size: 13px; }
th[scope=row], thead th:first-child { text-align: left; color: #222; }
tr.off td, tr.off th { color: #999; }
@media (max-width: 640px) {
  th, td { padding: 5px 6px; font-size: 13px; }
  th[scope=row], thead th:first-child, caption { padding-left: 14px; }
}
.estimate { display: flex; gap: 10px; align-items: baseline; padding: 8px 14px; border-bottom: 1px solid var(--line); }
.estimate [role=status] { font-size: 18px; font-weight: 650; font-variant-numeric: tabular-nums; }
.estimate .unit { font-size: 12px; color: #777; margin-left: 2px; }
`;

const ATTRIBUTES = ['param', 'e', 'outlier', 'start', 'axis', 'kernels'];

export class SpringsKernels extends HTMLElement {
  static observedAttributes = ATTRIBUTES;

  #k = null; // the wasm Kernels
  #memory = null;
  #ui = {};
  #size = null; // CanvasSize of the canvas
  #frame = 0; // pending requestAnimationFrame id
  #animating = false;
  #timer = 0; // the pending GNC frame's setTimeout id
  #dragging = null; // pointerId of a press that grabbed something
  #moved = null; // what the hint names in bold: 'e', 'start', 'outlier' or null

  connectedCallback() {
    if (this.shadowRoot) {
      if (!this.#k) this.#boot();
      return;
    }
    const root = this.attachShadow({ mode: 'open' });
    root.append(h('style', { text: STYLE + EXTRA_STYLE }), this.#build());
    this.#boot();
  }

  disconnectedCallback() {
    // Moved elements reconnect in the same task; only free a removed one.
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#stopAnimation();
      this.#size?.disconnect();
      this.#size = null;
      this.#k?.free();
      this.#k = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (!this.#k) return;
    this.#guard(() => this.#applyAttribute(name, value));
  }

  #boot() {
    const ui = this.#ui;
    return bootFigure(this, ui.status, (exports) => {
      this.#memory = exports.memory;
      this.#k = guarded(new springs.Kernels(), ui.status, () => { this.#k = null; });
    }, () => {
      // A bad attribute shows its message; the others still apply.
      const refused = [];
      for (const name of ATTRIBUTES) {
        if (!this.hasAttribute(name)) continue;
        try {
          this.#applyAttribute(name, this.getAttribute(name));
        } catch (e) {
          refused.push(e.message ?? String(e));
        }
      }
      ui.error = refused.length ? refused.join(' · ') : null;
      ui.controls.disabled = false;
      this.#syncControls();
      this.#showReadouts();
      this.#size ??= new CanvasSize(this.#ui.canvas, () => this.#invalidate());
      this.#drawNow();
    });
  }

  /** The first frame: drawn now, at the size measured now, not a frame later. */
  #drawNow() {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#draw(performance.now());
  }

  /** Attributes pick defaults; they go through the same validation as the controls. */
  #applyAttribute(name, value) {
    const k = this.#k;
    if (value === null) return;
    switch (name) {
      case 'axis': k.set_axis(value); break;
      case 'kernels': {
        const on = value.split(/[\s,]+/).filter(Boolean);
        for (const n of on) k.is_shown(n); // refuses an unknown name before anything changes
        for (const n of KERNELS) k.set_kernel(n, on.includes(n));
        break;
      }
      default: {
        const slider = SLIDERS.find(([id]) => id === name);
        if (slider) this.#stopGnc(() => k[slider[5]](value.trim() === '' ? NaN : Number(value)));
      }
    }
    this.#syncControls();
    this.#invalidate();
  }

  #build() {
    const ui = this.#ui;
    ui.canvas = h('canvas', {
      tabindex: '0',
      role: 'img',
      'data-testid': 'canvas',
      'aria-label': 'Robust kernels: the cost ρ, the influence ρ′ and the weight w against the residual e, with a marker, and below them the total cost of a one-dimensional location problem with five inliers and one outlier. Focus and use the left and right arrow keys to move the marker, up and down to move the initial guess.',
    });
    ui.live = h('span', { class: 'live', 'aria-live': 'polite' });
    ui.hint = h('p', { class: 'hint' }, ui.live, h('span', { class: 'how',
      text: 'Drag in ρ, ρ′ or w to move the marker; in the lower plot to place the initial guess, or the ◆ to move the outlier; click a legend entry to toggle its kernel. Focused: ←/→ marker, ↑/↓ initial guess (Shift ×10).' }));

    ui.kernels = {};
    const toggles = h('div', { class: 'toggles', role: 'group', 'aria-label': 'Kernels shown' });
    for (const name of KERNELS) {
      const b = h('button', { type: 'button', 'data-testid': `kernel-${name}`, 'aria-pressed': 'false', text: LABELS[name] });
      ui.kernels[name] = b;
      toggles.append(b);
    }
    ui.sliders = {};
    ui.outputs = {};
    const groups = SLIDERS.map(([id, label, min, max, step]) => {
      const input = h('input', { type: 'range', min, max, step, id, 'data-testid': id, 'aria-label': `${label} in sigmas` });
      const out = h('output', { for: id });
      ui.sliders[id] = input;
      ui.outputs[id] = out;
      return h('div', { class: 'group' }, h('label', { for: id, text: label }), h('div', { class: 'row' }, input, out));
    });
    ui.axis = h('button', { type: 'button', 'data-testid': 'axis', 'aria-pressed': 'false', text: 'Log–log axes' });
    ui.gnc = h('button', { type: 'button', 'data-testid': 'gnc', class: 'primary', 'aria-pressed': 'false', 'data-state': 'off', text: 'Run GNC' });

    // Disabled until the wasm is ready.
    const controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      h('div', { class: 'group' }, h('span', { text: 'Kernels' }), toggles),
      groups[0], groups[1],
      h('div', { class: 'group' }, h('span', { text: 'Axes' }), ui.axis),
      groups[2], groups[3],
      h('div', { class: 'group' }, h('span', { text: 'Graduated non-convexity' }), ui.gnc),
    );

    // The readout table: ρ, ρ′, w of every kernel at the marker.
    ui.rows = {};
    ui.values = {};
    ui.eHead = h('span');
    const table = h('table', {},
      h('caption', {}, 'Cost ρ, influence ρ′ and weight w at the marker: ', ui.eHead),
      h('thead', {}, h('tr', {},
        h('th', { scope: 'col', text: 'kernel' }),
        h('th', { scope: 'col', text: 'ρ(e)' }),
        h('th', { scope: 'col', text: 'ρ′(e)', title: 'influence' }),
        h('th', { scope: 'col', text: 'w(e)', title: 'weight ρ′(e)/e' }))));
    const body = h('tbody');
    for (const name of KERNELS) {
      const label = LABELS[name];
      const cells = ['rho', 'influence', 'weight'].map((q) => {
        const v = h('span', { role: 'status', 'data-testid': `${q}-${name}`, 'data-value': '', 'aria-label': `${q === 'rho' ? 'ρ' : q} of ${label}` });
        ui.values[`${q}-${name}`] = v;
        return h('td', {}, v);
      });
      ui.rows[name] = h('tr', {}, h('th', { scope: 'row', text: label }), ...cells);
      body.append(ui.rows[name]);
    }
    table.append(body);
    ui.estimate = h('span', { role: 'status', 'data-testid': 'estimate', 'data-value': '', 'aria-label': 'Estimate x̂' });
    ui.estimateName = h('span', { class: 'tile-name' });
    const readouts = h('div', { class: 'readouts' }, table,
      h('div', { class: 'estimate' }, ui.estimateName, ui.estimate));
    ui.status = h('p', { class: 'status', 'aria-live': 'polite' });

    ui.controls = controls;
    this.#wire();
    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    return h('div', { class: 'figure' }, h('div', { class: 'stage' }, ui.canvas, ui.fallback), ui.hint, controls, readouts, ui.status);
  }

  #wire() {
    const ui = this.#ui;
    for (const name of KERNELS) {
      ui.kernels[name].addEventListener('click', () => this.#change(() =>
        this.#k.set_kernel(name, ui.kernels[name].getAttribute('aria-pressed') !== 'true')));
    }
    for (const [id, , , , , setter] of SLIDERS) {
      ui.sliders[id].addEventListener('input', () => this.#change(() =>
        this.#stopGnc(() => this.#k[setter](Number(ui.sliders[id].value)))));
    }
    ui.axis.addEventListener('click', () => this.#change(() =>
      this.#k.set_axis(this.#k.axis === 'log' ? 'linear' : 'log')));
    ui.gnc.addEventListener('click', () => this.#guard(() => {
      const k = this.#k;
      if (k.gnc_frame !== undefined) {
        // On (running or landed): back to plain IRLS.
        this.#stopAnimation();
        k.gnc_off();
      } else if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
        k.gnc_finish();
      } else {
        k.gnc_step();
        this.#animating = true;
        this.#nextGncFrame();
      }
      this.#syncControls();
      this.#invalidate();
    }));

    const c = ui.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (!this.#k || e.button !== 0) return;
      this.#guard(() => {
        const took = this.#stopGnc(() => this.#k.press(e.offsetX, e.offsetY));
        if (took && !took.startsWith('kernel-')) {
          this.#dragging = e.pointerId;
          c.setPointerCapture(e.pointerId);
        }
        this.#hint(took && !took.startsWith('kernel-') ? took : null);
        this.#syncControls();
        this.#invalidate();
      });
    });
    c.addEventListener('pointermove', (e) => {
      if (!this.#k) return;
      if (this.#dragging === e.pointerId) {
        this.#guard(() => {
          if (this.#k.drag(e.offsetX)) {
            this.#syncControls();
            this.#invalidate();
          }
        });
        return;
      }
      const over = this.#k.hover(e.offsetX, e.offsetY);
      c.style.cursor = !over ? '' : over.startsWith('kernel-') ? 'pointer' : 'ew-resize';
    });
    const release = (e) => {
      if (this.#dragging !== e.pointerId) return;
      this.#dragging = null;
      this.#k?.release();
    };
    c.addEventListener('pointerup', release);
    c.addEventListener('pointercancel', release);
    c.addEventListener('focus', () => {
      if (this.#k && c.matches(':focus-visible')) this.#hint('e');
    });
    c.addEventListener('blur', () => this.#hint(null));
    c.addEventListener('keydown', (e) => {
      if (!this.#k) return;
      const big = e.shiftKey ? 10 : 1;
      const moves = {
        ArrowRight: ['e', big], ArrowLeft: ['e', -big], PageUp: ['e', 10], PageDown: ['e', -10],
        Home: ['e', -1000], End: ['e', 1000], ArrowUp: ['start', big], ArrowDown: ['start', -big],
      };
      const move = moves[e.key];
      if (!move) return;
      e.preventDefault();
      this.#change(() => {
        if (move[0] === 'start') this.#stopGnc(() => this.#k.nudge(...move));
        else this.#k.nudge(...move);
        this.#hint(move[0]);
      });
    });
  }

  /** Runs a change that may turn GNC off (the facade does); stops the animation with it. */
  #stopGnc(f) {
    const out = f();
    if (this.#k.gnc_frame === undefined) this.#stopAnimation();
    return out;
  }

  /** GNC's animation: one frame every GNC_PACE_MS; the canvas redraws only when one lands. */
  #nextGncFrame() {
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.#guard(() => {
      if (!this.#animating) return;
      if (this.#k.gnc_step()) this.#nextGncFrame();
      else this.#animating = false;
      this.#syncControls();
      this.#invalidate();
    }), GNC_PACE_MS);
  }

  #stopAnimation() {
    this.#animating = false;
    clearTimeout(this.#timer);
    this.#timer = 0;
  }

  /** A settings change: apply, then readouts and controls at once, pixels on the next frame. */
  #change(apply) {
    this.#guard(() => {
      apply();
      this.#syncControls();
      this.#invalidate();
    });
  }

  /** Runs `f`; a refused input shows its message instead of throwing. */
  #guard(f) {
    if (!this.#k) return;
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

  /**
   * The hint's first line follows the marker, the initial guess and the
   * outlier (the one just moved in bold); its second line, the how-to,
   * never changes, so the controls below never jump under the pointer.
   */
  #hint(what) {
    this.#moved = what;
    this.#showLive();
  }

  #showLive() {
    const k = this.#k;
    const live = this.#ui.live;
    if (!k) return;
    const f = (v) => springs.Kernels.format(v);
    const parts = [
      ['e', `marker e = ${f(k.e)}σ`],
      ['start', `initial guess x₀ = ${f(k.start)}σ`],
      ['outlier', `outlier at ${f(k.outlier)}σ`],
    ];
    const text = parts.map(([, t]) => t).join(' · ');
    if (live.dataset.text === `${this.#moved}|${text}`) return;
    live.dataset.text = `${this.#moved}|${text}`;
    live.replaceChildren(...parts.flatMap(([id, t], i) => [
      i ? ' · ' : '',
      id === this.#moved ? h('b', { text: t }) : t,
    ]));
  }

  /** Controls show the facade's settings (attributes, presses and keys may have set them). */
  #syncControls() {
    const ui = this.#ui;
    const k = this.#k;
    if (!k) return;
    const f = (v) => springs.Kernels.format(v);
    for (const name of KERNELS) {
      const on = k.is_shown(name);
      ui.kernels[name].setAttribute('aria-pressed', String(on));
      ui.rows[name].classList.toggle('off', !on);
    }
    for (const [id] of SLIDERS) {
      const v = k[id];
      ui.sliders[id].value = String(v);
      ui.outputs[id].textContent = `${f(v)} σ`;
    }
    ui.axis.setAttribute('aria-pressed', String(k.axis === 'log'));
    const frame = k.gnc_frame;
    const state = frame === undefined ? 'off' : this.#animating ? 'running' : 'done';
    ui.gnc.dataset.state = state;
    ui.gnc.setAttribute('aria-pressed', String(frame !== undefined));
    ui.gnc.textContent = { off: 'Run GNC', running: 'Stop GNC', done: 'GNC off' }[state];
  }

  #invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame(() => this.#draw());
  }

  #draw() {
    this.#frame = 0;
    const k = this.#k;
    if (!k) return;
    const { w, h: hh, dpr } = this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
    if (w < 1 || hh < 1) return;
    try {
      paint(this.#ui.canvas, k, this.#memory, w, hh, dpr);
    } catch (e) {
      this.#stopAnimation();
      this.#ui.error = e.message ?? String(e);
    }
    this.#showReadouts();
    markReady(this, this.#ui.fallback);
  }

  #showReadouts() {
    const k = this.#k;
    const ui = this.#ui;
    if (!k) return;
    const f = (v) => springs.Kernels.format(v);
    const fill = (el, value, unit = '') => {
      const known = Number.isFinite(value);
      el.dataset.value = known ? String(value) : '';
      el.replaceChildren(known ? f(value) : '—');
      if (known && unit) el.append(h('span', { class: 'unit', text: unit }));
    };
    this.#showLive();
    ui.eHead.textContent = `e = ${f(k.e)}σ, k = c = ${f(k.param)}σ`;
    for (const name of KERNELS) {
      fill(ui.values[`rho-${name}`], k.rho(name));
      fill(ui.values[`influence-${name}`], k.influence(name));
      fill(ui.values[`weight-${name}`], k.weight(name));
    }
    ui.estimateName.textContent = k.gnc_frame === undefined
      ? `Estimate x̂ (IRLS from x₀ = ${f(k.start)}σ)`
      : `Estimate x̂ (GNC, frame ${k.gnc_frame + 1} of ${k.gnc_frames})`;
    fill(ui.estimate, k.estimate, 'σ');
    const text = k.describe();
    if (ui.error) {
      ui.status.replaceChildren(h('span', { class: 'error', text: ui.error }), ` · ${text}`);
    } else if (ui.status.textContent !== text) {
      ui.status.textContent = text;
    }
  }
}
