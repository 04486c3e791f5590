// w15.4 the kernel influence plot: <springs-kernels>.
//
//   <springs-kernels param="1" e="30" outlier="12" start="9" axis="linear"
//                    kernels="l2 huber cauchy gm"></springs-kernels>
//
// Every number (readouts, the estimate, GNC's frames, where a press lands,
// how far a key moves the marker) comes from the wasm Kernels facade; this
// file owns the controls, the readouts and GNC's animation pace (figure.js
// the rest).

import { SpringsFigure, springs } from './figure.js';
import { onKeys } from './input.js';
import { h, setText, readout, showNumber, group, caption, row } from './dom.js';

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

const STYLE = `
.stage { aspect-ratio: 880 / 440; }
/* The marker drags sideways; a vertical swipe still scrolls the page. */
canvas { touch-action: pan-y; }
@media (max-width: 640px) { .stage { aspect-ratio: 360 / 580; } }
.hint .live { display: block; min-height: 1.45em; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; color: var(--ink-soft); }
.hint .how { display: block; }
.toggles { display: flex; flex-wrap: wrap; gap: 6px; }
.readouts { border-top: 1px solid var(--line); overflow-x: auto; }
@media (max-width: 400px) { .readouts th, .readouts td { padding-left: 4px; padding-right: 4px; } }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; font-size: 14px; }
caption { text-align: left; padding: 8px 14px 2px; font-size: 13px; color: var(--muted); }
/* Symbols (k, c, e, σ) must keep their case. */
.group > span, .group > label { font-size: 12.5px; }
th, td { padding: 5px 14px; text-align: right; border-bottom: 1px solid var(--line); white-space: nowrap; }
th { font-weight: 500; color: var(--muted); font-size: 13px; }
th[scope=row], thead th:first-child { text-align: left; color: var(--ink); }
tr.off td, tr.off th { color: var(--faded); } /* 5.3:1 on white, 5.4:1 on the dark paper */
@media (max-width: 640px) {
  th, td { padding: 5px 6px; font-size: 13px; }
  th[scope=row], thead th:first-child, caption { padding-left: 14px; }
}
.estimate { display: flex; gap: 10px; align-items: baseline; padding: 8px 14px; border-bottom: 1px solid var(--line); }
.estimate [role=status] { font-size: 18px; font-weight: 650; font-variant-numeric: tabular-nums; }
.estimate .unit { font-size: 12px; color: var(--muted); margin-left: 2px; }
`;

/** The facade's way of writing a number (σ units are added here). */
const f = (v) => springs.Kernels.format(v);

export class SpringsKernels extends SpringsFigure {
  static observedAttributes = ['param', 'e', 'outlier', 'start', 'axis', 'kernels'];
  static style = STYLE;
  static label = 'Robust kernels: the cost ρ, the influence ρ′ and the weight w against the residual e, with a marker, and below them the total cost of a one-dimensional location problem with five inliers and one outlier. Focus and use the left and right arrow keys to move the marker, up and down to move the initial guess.';

  #animating = false;
  #timer = 0; // the pending GNC frame's setTimeout id
  #dragging = null; // pointerId of a press that grabbed something
  #moved = null; // what the hint names in bold: 'e', 'start', 'outlier' or null

  create() {
    return new springs.Kernels();
  }

  /** Attributes pick defaults; they go through the same validation as the controls. */
  apply(name, value) {
    const k = this.figure;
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
  }

  build() {
    const ui = this.ui;
    ui.canvas.dataset.testid = 'canvas';
    ui.live = h('span', { class: 'live', 'aria-live': 'polite' });
    ui.hint = h('p', { class: 'hint' }, ui.live, h('span', { class: 'how',
      text: 'Drag in ρ, ρ′ or w to move the marker; in the lower plot to place the initial guess, or the ◆ to move the outlier; click a legend entry to toggle its kernel. Focused: ←/→ marker, ↑/↓ initial guess (Shift ×10).' }));

    ui.kernels = {};
    const toggles = h('div', { class: 'toggles', role: 'group', 'aria-label': 'Kernels shown' });
    for (const name of KERNELS) {
      ui.kernels[name] = h('button', { type: 'button', 'data-testid': `kernel-${name}`, 'aria-pressed': 'false', text: LABELS[name] });
      toggles.append(ui.kernels[name]);
    }
    ui.sliders = {};
    ui.outputs = {};
    const sliders = SLIDERS.map(([id, label, min, max, step]) => {
      ui.sliders[id] = h('input', { type: 'range', min, max, step, id, 'data-testid': id, 'aria-label': `${label} in sigmas` });
      ui.outputs[id] = h('output', { for: id });
      return group(h('label', { for: id, text: label }), row(ui.sliders[id], ui.outputs[id]));
    });
    ui.axis = h('button', { type: 'button', 'data-testid': 'axis', 'aria-pressed': 'false', text: 'Log–log axes' });
    ui.gnc = h('button', { type: 'button', 'data-testid': 'gnc', class: 'primary', 'aria-pressed': 'false', 'data-state': 'off', text: 'Run GNC' });

    // Disabled until the figure starts.
    ui.controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      group(caption('Kernels'), toggles),
      sliders[0], sliders[1],
      group(caption('Axes'), ui.axis),
      sliders[2], sliders[3],
      group(caption('Graduated non-convexity'), ui.gnc),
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
        ui.values[`${q}-${name}`] = readout(`${q}-${name}`, `${q === 'rho' ? 'ρ' : q} of ${label}`);
        return h('td', {}, ui.values[`${q}-${name}`]);
      });
      ui.rows[name] = h('tr', {}, h('th', { scope: 'row', text: label }), ...cells);
      body.append(ui.rows[name]);
    }
    table.append(body);
    ui.estimate = readout('estimate', 'Estimate x̂');
    ui.estimateName = h('span', { class: 'tile-name' });
    const readouts = h('div', { class: 'readouts' }, table,
      h('div', { class: 'estimate' }, ui.estimateName, ui.estimate));
    return [ui.hint, ui.controls, readouts];
  }

  wire() {
    const ui = this.ui;
    for (const name of KERNELS) {
      ui.kernels[name].addEventListener('click', () => this.#change((k) => k.set_kernel(name, !k.is_shown(name))));
    }
    for (const [id, , , , , setter] of SLIDERS) {
      ui.sliders[id].addEventListener('input', () => this.#change((k) =>
        this.#stopGnc(() => k[setter](Number(ui.sliders[id].value)))));
    }
    ui.axis.addEventListener('click', () => this.#change((k) => k.set_axis(k.axis === 'log' ? 'linear' : 'log')));
    ui.gnc.addEventListener('click', () => this.#change((k) => {
      if (k.gnc_frame !== undefined) {
        // On (running or landed): back to plain IRLS.
        this.stop();
        k.gnc_off();
      } else if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
        k.gnc_finish();
      } else {
        k.gnc_step();
        this.#animating = true;
        this.#nextGncFrame();
      }
    }));

    const c = ui.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      this.#change((k) => {
        const took = this.#stopGnc(() => k.press(e.offsetX, e.offsetY));
        const grabbed = took && !took.startsWith('kernel-');
        if (grabbed) {
          this.#dragging = e.pointerId;
          c.setPointerCapture(e.pointerId);
        }
        this.hint(grabbed ? took : null);
      });
    });
    c.addEventListener('pointermove', (e) => {
      if (!this.figure) return;
      if (this.#dragging === e.pointerId) {
        this.guard((k) => {
          if (k.drag(e.offsetX)) this.invalidate();
        });
        return;
      }
      const over = this.figure.hover(e.offsetX, e.offsetY);
      c.style.cursor = !over ? '' : over.startsWith('kernel-') ? 'pointer' : 'ew-resize';
    });
    const release = (e) => {
      if (this.#dragging !== e.pointerId) return;
      this.#dragging = null;
      this.figure?.release();
    };
    c.addEventListener('pointerup', release);
    c.addEventListener('pointercancel', release);
    c.addEventListener('focus', () => {
      if (this.figure && c.matches(':focus-visible')) this.hint('e');
    });
    c.addEventListener('blur', () => this.hint(null));
    /** A key moves the marker or (through GNC, which it turns off) the initial guess; Shift ×10. */
    const nudge = (what, by) => (_k, e) => this.#change((k) => {
      const delta = typeof by === 'function' ? by(e) : by;
      if (what === 'start') this.#stopGnc(() => k.nudge(what, delta));
      else k.nudge(what, delta);
      this.hint(what);
    });
    const big = (sign) => (e) => sign * (e.shiftKey ? 10 : 1);
    onKeys(this, {
      ArrowRight: nudge('e', big(1)), ArrowLeft: nudge('e', big(-1)), PageUp: nudge('e', 10), PageDown: nudge('e', -10),
      Home: nudge('e', -1000), End: nudge('e', 1000), ArrowUp: nudge('start', big(1)), ArrowDown: nudge('start', big(-1)),
    });
  }

  /** Runs a change that may turn GNC off (the facade does); stops the animation with it. */
  #stopGnc(change) {
    const out = change();
    if (this.figure.gnc_frame === undefined) this.stop();
    return out;
  }

  /** GNC's animation: one frame every GNC_PACE_MS; the canvas redraws only when one lands. */
  #nextGncFrame() {
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.guard((k) => {
      if (!this.#animating) return;
      if (k.gnc_step()) this.#nextGncFrame();
      else this.#animating = false;
      this.invalidate();
    }), GNC_PACE_MS);
  }

  stop() {
    super.stop();
    this.#animating = false;
    clearTimeout(this.#timer);
    this.#timer = 0;
  }

  /** A settings change: apply, then readouts and controls at once, pixels on the next frame. */
  #change(apply) {
    this.guard((k) => {
      apply(k);
      this.invalidate();
    });
  }

  /**
   * The hint's first line follows the marker, the initial guess and the
   * outlier (the one just moved in bold); its second line, the how-to,
   * never changes, so the controls below never jump under the pointer.
   */
  hint(what) {
    this.#moved = what;
    this.#showLive();
  }

  #showLive() {
    const k = this.figure;
    const live = this.ui.live;
    if (!k) return;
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

  statusText() {
    return this.figure.describe();
  }

  /** Controls show the facade's settings (attributes, presses and keys may have set them); the table its numbers. */
  sync() {
    const ui = this.ui;
    const k = this.figure;
    for (const name of KERNELS) {
      const on = k.is_shown(name);
      ui.kernels[name].setAttribute('aria-pressed', String(on));
      ui.rows[name].classList.toggle('off', !on);
    }
    for (const [id] of SLIDERS) {
      const v = k[id];
      ui.sliders[id].value = String(v);
      setText(ui.outputs[id], `${f(v)} σ`);
    }
    ui.axis.setAttribute('aria-pressed', String(k.axis === 'log'));
    const frame = k.gnc_frame;
    const state = frame === undefined ? 'off' : this.#animating ? 'running' : 'done';
    ui.gnc.dataset.state = state;
    ui.gnc.setAttribute('aria-pressed', String(frame !== undefined));
    setText(ui.gnc, { off: 'Run GNC', running: 'Stop GNC', done: 'GNC off' }[state]);

    this.#showLive();
    setText(ui.eHead, `e = ${f(k.e)}σ, k = c = ${f(k.param)}σ`);
    for (const name of KERNELS) {
      showNumber(ui.values[`rho-${name}`], k.rho(name), f);
      showNumber(ui.values[`influence-${name}`], k.influence(name), f);
      showNumber(ui.values[`weight-${name}`], k.weight(name), f);
    }
    setText(ui.estimateName, frame === undefined
      ? `Estimate x̂ (IRLS from x₀ = ${f(k.start)}σ)`
      : `Estimate x̂ (GNC, frame ${frame + 1} of ${k.gnc_frames})`);
    showNumber(ui.estimate, k.estimate, f, 'σ');
  }
}
