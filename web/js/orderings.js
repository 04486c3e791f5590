// w15.3 the ordering comparer: <springs-orderings>.
//
//   <springs-orderings preset="apartment"></springs-orderings>
//   <springs-orderings preset="synthetic" size="2000"></springs-orderings>
//
// Attributes: preset (loop | hub | apartment | chain | synthetic |
// synthetic:<poses>), size (50–5,000 poses: the synthetic loop compared).
// Rust owns the counts, the solves, the sentences and the pixels; this file
// owns the DOM, the events, and the one thing Rust cannot own in wasm: the
// clock. It times Rust's numeric factorizations with performance.now() and
// hands the elapsed time back.

import { bootFigure, whenVisible, springs, STYLE, h, guarded, CanvasSize, paint, markReady } from './common.js';

const PRESETS = [
  ['loop', 'Loop graph'],
  ['hub', 'One landmark, seen by all'],
  ['apartment', 'The Apartment'],
  ['chain', 'Chain'],
  ['synthetic', 'Synthetic loop (size below)'],
];
/** Per ordering: test-id prefix, column name. */
const METRICS = [
  ['nnz-l', 'nnz(L)', 'nnz_l'],
  ['fill', 'Fill edges', 'fill_edges'],
  ['flops', 'Flops', 'flops'],
  ['ms', 'Factorization', 'ms'],
];

const EXTRA_STYLE = `
.stage { aspect-ratio: 960 / 420; }
table { width: 100%; border-collapse: collapse; border-top: 1px solid var(--line);
  font-variant-numeric: tabular-nums; font-size: 14px; }
th, td { padding: 6px 10px; text-align: right; border-bottom: 1px solid var(--line); white-space: nowrap; }
th { font-size: 12px; font-weight: 500; letter-spacing: .02em; text-transform: uppercase; color: #666; }
thead th:first-child { text-align: left; }
th[scope=row] { text-align: left; text-transform: none; font-size: 13.5px; color: #333; letter-spacing: 0; }
.swatch { display: inline-block; width: .7em; height: .7em; border-radius: 50%; margin-right: 6px; }
.agree { display: flex; flex-wrap: wrap; gap: 4px 14px; padding: 8px 14px; font-variant-numeric: tabular-nums; }
.agree [role=status] { font-weight: 650; }
@media (max-width: 640px) {
  .stage { aspect-ratio: 420 / 640; }
  th, td { padding: 5px 6px; font-size: 13px; }
  .table { overflow-x: auto; }
}
`;
/** The bars' colours (Okabe–Ito, as the canvas draws them). */
const SWATCH = { 'min-degree': '#0072b2', chronological: '#e69f00', 'poses-first': '#cc79a7', 'landmarks-first': '#009e73' };

const nextTask = () => new Promise((ok) => setTimeout(ok, 0));
/**
 * The next piece of background work runs a task later, and only while the
 * figure is on screen: timing batches a reader cannot see would only
 * compete with the figure they are using (and be disturbed by it).
 */
const nextSlice = async (el) => {
  await nextTask();
  await whenVisible(el);
};

export class SpringsOrderings extends HTMLElement {
  static observedAttributes = ['preset', 'size'];

  #o = null; // the wasm Orderings
  #memory = null;
  #ui = {};
  #size = null; // CanvasSize of the canvas
  #frame = 0;
  #hovered = null;
  #measuring = -1; // the generation being measured
  #sweeping = false;

  connectedCallback() {
    if (this.shadowRoot) {
      if (!this.#o) this.#boot();
      return;
    }
    const root = this.attachShadow({ mode: 'open' });
    root.append(h('style', { text: STYLE + EXTRA_STYLE }), this.#build());
    this.#boot();
  }

  disconnectedCallback() {
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#size?.disconnect();
      this.#size = null;
      this.#o?.free();
      this.#o = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (!this.#o) return;
    this.#guard(() => this.#applyAttribute(name, value));
  }

  #boot() {
    return bootFigure(this, this.#ui.status, (exports) => {
      this.#memory = exports.memory;
      // Start from a good preset, so a bad attribute is a message, not a dead figure.
      this.#o = guarded(new springs.Orderings('hub'), this.#ui.status, () => { this.#o = null; });
    }, () => {
      // Size first: it switches to the synthetic loop, which a preset attribute then overrides.
      this.#guard(() => {
        for (const name of ['size', 'preset']) {
          if (this.hasAttribute(name)) this.#applyAttribute(name, this.getAttribute(name));
        }
      });
      this.#ui.controls.disabled = false;
      this.#syncControls();
      this.#size ??= new CanvasSize(this.#ui.canvas, () => this.#invalidate());
      this.#drawNow();
    });
  }

  /** The first frame: drawn now, at the size measured now, not a frame later. */
  #drawNow() {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#draw(performance.now());
  }

  #applyAttribute(name, value) {
    if (value === null) return;
    if (name === 'preset') this.#o.set_preset(value);
    if (name === 'size') this.#o.set_size(Number(value));
  }

  #build() {
    const ui = this.#ui;
    ui.canvas = h('canvas', {
      tabindex: '0',
      role: 'img',
      'aria-label': 'nnz(L), fill edges, flops and the measured factorization time of four orderings as bars, and nnz(L) against graph size on log–log axes. Focus and use the arrow keys to read each ordering.',
    });
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.#hint(null);

    ui.preset = h('select', { 'data-testid': 'preset', id: 'preset' },
      ...PRESETS.map(([v, t]) => h('option', { value: v, text: t })));
    ui.size = h('input', {
      type: 'range', min: '50', max: '5000', step: '50', value: '500', id: 'size',
      'data-testid': 'size', 'aria-label': 'Synthetic loop size in poses',
    });
    ui.sizeOut = h('output', { for: 'size' });
    const controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      h('div', { class: 'group' }, h('label', { for: 'preset', text: 'Problem' }), ui.preset),
      h('div', { class: 'group' }, h('label', { for: 'size', text: 'Synthetic loop size' }),
        h('div', { class: 'row' }, ui.size, ui.sizeOut)),
    );

    ui.cells = {};
    ui.names = [];
    const head = h('tr', {}, h('th', { scope: 'col', text: 'Ordering' }),
      ...METRICS.map(([, name]) => h('th', { scope: 'col', text: name })),
      h('th', { scope: 'col', text: 'nnz(L) ∝ nᵖ' }));
    ui.body = h('tbody');
    ui.table = h('div', { class: 'table' }, h('table', {}, h('thead', {}, head), ui.body));
    ui.maxDiff = h('span', { role: 'status', 'data-testid': 'max-diff', 'data-value': '', 'aria-label': 'Largest difference between the solutions' });
    const agree = h('div', { class: 'agree' },
      h('span', { class: 'tile-name', text: 'Largest difference between the solutions' }), ui.maxDiff);
    ui.status = h('p', { class: 'status', 'aria-live': 'polite' });

    this.#wire();
    ui.controls = controls;
    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    return h('div', { class: 'figure' }, h('div', { class: 'stage' }, ui.canvas, ui.fallback), ui.hint, controls, ui.table, agree, ui.status);
  }

  /** One table row per ordering, named by the facade. */
  #buildRows() {
    const o = this.#o;
    const ui = this.#ui;
    const names = Array.from({ length: o.count }, (_, k) => o.ordering_name(k));
    if (names.join() === ui.names.join()) return;
    ui.names = names;
    ui.cells = {};
    ui.body.replaceChildren(...names.map((name) => {
      const cells = METRICS.map(([id, metric]) => {
        const el = h('span', { role: 'status', 'data-testid': `${id}-${name}`, 'data-value': '', 'aria-label': `${metric}, ${name}` });
        ui.cells[`${id}-${name}`] = el;
        return h('td', {}, el);
      });
      const p = h('span', { role: 'status', 'data-testid': `exponent-${name}`, 'data-value': '', 'aria-label': `fitted exponent, ${name}` });
      ui.cells[`exponent-${name}`] = p;
      return h('tr', {}, h('th', { scope: 'row' }, h('span', { class: 'swatch', style: `background:${SWATCH[name] ?? '#999'}` }), name),
        ...cells, h('td', {}, p));
    }));
  }

  #wire() {
    const ui = this.#ui;
    ui.preset.addEventListener('change', () => this.#guard(() => this.#o.set_preset(ui.preset.value)));
    ui.size.addEventListener('input', () => { ui.sizeOut.textContent = `${ui.size.value} poses`; });
    ui.size.addEventListener('change', () => this.#guard(() => this.#o.set_size(Number(ui.size.value))));

    const c = ui.canvas;
    c.addEventListener('pointermove', (e) => {
      if (!this.#o) return;
      const named = this.#o.hover(e.offsetX, e.offsetY) ?? null;
      if (named === this.#hovered) return;
      this.#hovered = named;
      this.#hint(named);
    });
    c.addEventListener('pointerleave', () => {
      if (!this.#o) return;
      this.#hovered = null;
      this.#o.clear_focus();
      this.#hint(null);
    });
    c.addEventListener('keydown', (e) => {
      if (!this.#o) return;
      const moves = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 };
      if (e.key in moves) {
        this.#hint(this.#o.focus_row(moves[e.key]));
      } else if (e.key === 'Escape') {
        this.#o.clear_focus();
        this.#hint(null);
      } else {
        return;
      }
      e.preventDefault();
      this.#hovered = null;
    });
  }

  /** Runs `f`; a refused input shows its message (the figure keeps working). */
  #guard(f) {
    if (!this.#o) return;
    try {
      f();
      this.#ui.error = null;
    } catch (e) {
      this.#ui.error = e.message ?? String(e);
    }
    this.#syncControls();
    this.#invalidate();
    if (this.hasAttribute('data-ready')) this.#background();
  }

  /** The slow work starts once the first frame is up. */
  #background() {
    this.#measure();
    this.#sweep();
  }

  #hint(text) {
    const hint = this.#ui.hint;
    if (text) hint.replaceChildren(h('b', { text: 'Reading: ' }), text);
    else hint.textContent = 'Hover a row of bars or the log–log plot, or focus the figure and use the arrow keys, to read it out.';
  }

  #syncControls() {
    const o = this.#o;
    const ui = this.#ui;
    if (!o) return;
    this.#buildRows();
    ui.preset.value = o.preset;
    ui.size.value = String(o.size);
    ui.sizeOut.textContent = `${o.size} poses`;
    ui.names.forEach((name, k) => {
      for (const [id, , getter] of METRICS) {
        const el = ui.cells[`${id}-${name}`];
        const value = o[getter](k);
        el.dataset.value = value === undefined ? '' : String(value);
        let text = o.readout_text(id, k);
        if (text === undefined) text = id === 'ms' && !o.timeable(k) ? 'too big to time' : '…';
        if (el.textContent !== text) el.textContent = text;
      }
      const p = o.exponent(k);
      const el = ui.cells[`exponent-${name}`];
      el.dataset.value = p === undefined ? '' : String(p);
      el.textContent = p === undefined ? '…' : p.toFixed(2);
    });
    const d = o.max_diff;
    ui.maxDiff.dataset.value = d === undefined ? '' : String(d);
    ui.maxDiff.textContent = o.readout_text('max-diff', 0) ?? 'solving…';
    const status = o.status();
    if (ui.error) {
      ui.status.replaceChildren(h('span', { class: 'error', text: ui.error }), ` · ${status}`);
    } else if (ui.status.textContent !== status) {
      ui.status.textContent = status;
    }
  }

  /**
   * Times each ordering's numeric factorization, then solves in every
   * ordering for the agreement — one piece per task, so the page stays
   * responsive; a change of problem (a new generation) abandons the rest.
   */
  async #measure() {
    const o = this.#o;
    if (!o || this.#measuring === o.generation) return;
    const generation = o.generation;
    this.#measuring = generation;
    const live = () => this.#o === o && o.generation === generation;
    try {
      await nextSlice(this);
      // Prepare and warm up every ordering, then time them round-robin, so
      // a burst of load elsewhere on the machine hits them all alike.
      const timed = [];
      for (let k = 0; k < o.count && live(); k++) {
        if (!o.prepare(k)) continue;
        const n = o.timing_repeats(k);
        o.factorize(k, n); // untimed: lets the engine tier the code up
        timed.push({ k, n, batches: o.timing_batches(k) });
        await nextSlice(this);
      }
      for (let b = 0; live() && timed.some((t) => b < t.batches); b++) {
        for (const { k, n, batches } of timed) {
          if (b >= batches || !live()) continue;
          const t0 = performance.now();
          o.factorize(k, n);
          o.record_time(k, performance.now() - t0, n);
        }
        this.#syncControls();
        this.#invalidate();
        await nextSlice(this);
      }
      if (!live()) return; // a new problem: its own loop owns the timers now
      for (const { k } of timed) o.release(k);
      // One solve per task: a large loop takes a second per ordering.
      while (live() && o.advance_agreement()) await nextSlice(this);
    } catch (e) {
      if (live()) this.#ui.error = e.message ?? String(e);
    }
    if (this.#o === o) {
      this.#syncControls();
      this.#invalidate();
    }
  }

  /** The size sweep of the log–log plot, one size per task, once per figure. */
  async #sweep() {
    const o = this.#o;
    if (!o || this.#sweeping || o.series_complete) return;
    this.#sweeping = true;
    try {
      while (this.#o === o && !o.series_complete) {
        await nextSlice(this);
        if (this.#o !== o) break;
        o.advance_series();
        this.#syncControls();
        this.#invalidate();
      }
    } catch (e) {
      if (this.#o === o) this.#ui.error = e.message ?? String(e);
    }
    this.#sweeping = false;
  }

  #invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame(() => this.#draw());
  }

  #draw() {
    this.#frame = 0;
    const o = this.#o;
    if (!o) return;
    const { w, h: hh, dpr } = this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
    if (w < 1 || hh < 1) return;
    try {
      paint(this.#ui.canvas, o, this.#memory, w, hh, dpr);
    } catch (e) {
      this.#ui.error = e.message ?? String(e);
      this.#syncControls();
    }
    if (markReady(this, this.#ui.fallback)) this.#background();
  }
}
