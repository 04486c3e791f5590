// w15.3 the ordering comparer: <springs-orderings>.
//
//   <springs-orderings preset="apartment"></springs-orderings>
//   <springs-orderings preset="synthetic" size="2000"></springs-orderings>
//
// Attributes: preset (loop | hub | apartment | chain | synthetic |
// synthetic:<poses>), size (50–5,000 poses: the synthetic loop compared).
// Rust owns the counts, the solves, the sentences and the pixels; this file
// owns the controls, the table, and the one thing Rust cannot own in wasm:
// the clock. It times Rust's numeric factorizations with performance.now()
// and hands the elapsed time back (figure.js does the rest).

import { SpringsFigure, springs } from './figure.js';
import { walkKeys, namePointed, onKeys } from './input.js';
import { whenVisible } from './visible.js';
import { h, setText, readout, select, group, row, setHint } from './dom.js';
import { PRESETS } from './presets.js';

/** w15.2's presets, and a synthetic loop of the size below. */
const PROBLEMS = [...PRESETS, ['synthetic', 'Synthetic loop (size below)']];
/** Per ordering: test-id prefix, column name, getter of the raw value. */
const METRICS = [
  ['nnz-l', 'nnz(L)', 'nnz_l'],
  ['fill', 'Fill edges', 'fill_edges'],
  ['flops', 'Flops', 'flops'],
  ['ms', 'Factorization', 'ms'],
];
/** The bars' colours (Okabe–Ito, as the canvas draws them: blue is lifted on the dark palette). */
const SWATCH = { 'min-degree': 'light-dark(#0072b2, #3d9be0)', chronological: '#e69f00', 'poses-first': '#cc79a7', 'landmarks-first': '#009e73' };

const IDLE_HINT = 'Hover a row of bars or the log–log plot, or focus the figure and use the arrow keys, to read it out.';

const STYLE = `
.stage { aspect-ratio: 960 / 420; }
table { width: 100%; border-collapse: collapse; border-top: 1px solid var(--line);
  font-variant-numeric: tabular-nums; font-size: 14px; }
th, td { padding: 6px 10px; text-align: right; border-bottom: 1px solid var(--line); white-space: nowrap; }
th { font-size: 12.5px; font-weight: 500; color: var(--muted); }
thead th:first-child { text-align: left; }
th[scope=row] { text-align: left; font-size: 13.5px; color: var(--ink-soft); letter-spacing: 0; }
.swatch { display: inline-block; width: .7em; height: .7em; border-radius: 50%; margin-right: 6px; }
.agree { display: flex; flex-wrap: wrap; gap: 4px 14px; padding: 8px 14px; font-variant-numeric: tabular-nums; }
.agree [role=status] { font-weight: 650; }
@media (max-width: 640px) {
  .stage { aspect-ratio: 420 / 640; }
  th, td { padding: 5px 6px; font-size: 13px; }
}
/* A phone: each ordering's row becomes a card of name–value pairs, so every
   column (the factorization time and the exponent too) shows without
   scrolling sideways. */
@media (max-width: 560px) {
  table, tbody, tr, th, td { display: block; }
  thead { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); }
  tbody tr { display: grid; grid-template-columns: 1fr 1fr; border-bottom: 1px solid var(--line); padding: 4px 0; }
  th[scope=row] { grid-column: 1 / -1; border: 0; padding: 6px 10px 2px; }
  td { display: flex; justify-content: space-between; gap: 6px; border: 0; padding: 3px 10px; text-align: right; }
  td::before { content: attr(data-label); color: var(--muted); font-size: 12.5px; text-align: left; }
}
`;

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

export class SpringsOrderings extends SpringsFigure {
  // Size first: it switches to the synthetic loop, which a preset attribute then overrides.
  static observedAttributes = ['size', 'preset'];
  static style = STYLE;
  static label = 'nnz(L), fill edges, flops and the measured factorization time of four orderings as bars, and nnz(L) against graph size on log–log axes. Focus and use the arrow keys to read each ordering.';

  #measuring = -1; // the generation being measured
  #sweeping = false;

  /** Start from a good preset, so a bad attribute is a message, not a dead figure. */
  create() {
    return new springs.Orderings('hub');
  }

  apply(name, value) {
    if (value === null) return;
    if (name === 'preset') this.figure.set_preset(value);
    if (name === 'size') this.figure.set_size(Number(value));
    this.#background();
  }

  /** The slow work starts once the first frame is up. */
  started() {
    this.#background();
  }

  build() {
    const ui = this.ui;
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.hint(null);

    ui.preset = select('preset', PROBLEMS);
    ui.size = h('input', {
      type: 'range', min: '50', max: '5000', step: '50', value: '500', id: 'size',
      'data-testid': 'size', 'aria-label': 'Synthetic loop size in poses',
    });
    ui.sizeOut = h('output', { for: 'size' });
    ui.controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      group('Problem', ui.preset),
      group(h('label', { for: 'size', text: 'Synthetic loop size' }), row(ui.size, ui.sizeOut)),
    );

    ui.cells = {};
    ui.names = [];
    const head = h('tr', {}, h('th', { scope: 'col', text: 'Ordering' }),
      ...METRICS.map(([, name]) => h('th', { scope: 'col', text: name })),
      h('th', { scope: 'col', text: 'nnz(L) ∝ nᵖ' }));
    ui.body = h('tbody');
    const table = h('div', { class: 'table' }, h('table', {}, h('thead', {}, head), ui.body));
    ui.maxDiff = readout('max-diff', 'Largest difference between the solutions');
    const agree = h('div', { class: 'agree' },
      h('span', { class: 'tile-name', text: 'Largest difference between the solutions' }), ui.maxDiff);
    return [ui.hint, ui.controls, table, agree];
  }

  /** One table row per ordering, named by the facade. */
  #buildRows() {
    const o = this.figure;
    const ui = this.ui;
    const names = Array.from({ length: o.count }, (_, k) => o.ordering_name(k));
    if (names.join() === ui.names.join()) return;
    ui.names = names;
    ui.cells = {};
    ui.body.replaceChildren(...names.map((name) => {
      const cell = (id, label, column = label) => {
        ui.cells[`${id}-${name}`] = readout(`${id}-${name}`, `${label}, ${name}`);
        return h('td', { 'data-label': column }, ui.cells[`${id}-${name}`]);
      };
      return h('tr', {}, h('th', { scope: 'row' }, h('span', { class: 'swatch', style: `background:${SWATCH[name] ?? 'var(--faded)'}` }), name),
        ...METRICS.map(([id, metric]) => cell(id, metric)), cell('exponent', 'fitted exponent', 'nnz(L) ∝ nᵖ'));
    }));
  }

  wire() {
    const ui = this.ui;
    const act = (f) => () => this.guard((o) => {
      f(o);
      this.invalidate();
      this.#background();
    });
    ui.preset.addEventListener('change', act((o) => o.set_preset(ui.preset.value)));
    ui.size.addEventListener('input', () => { ui.sizeOut.textContent = `${ui.size.value} poses`; });
    ui.size.addEventListener('change', act((o) => o.set_size(Number(ui.size.value))));

    // Hovering names a row; the picture does not mark it.
    namePointed(this, { hover: (o, x, y) => o.hover(x, y), leave: (o) => o.clear_focus(), redraws: false });
    onKeys(this, {
      ...walkKeys((o, delta) => this.hint(o.focus_row(delta)), { pages: false }),
      Escape: (o) => {
        o.clear_focus();
        this.hint(null);
      },
    }, { redraws: false });
  }

  /**
   * Timing and the size sweep of the problem shown: each piece a task
   * later (so never before the first frame) and only while on screen.
   */
  #background() {
    this.#measure();
    this.#sweep();
  }

  hint(text) {
    setHint(this.ui.hint, text, 'Reading: ', IDLE_HINT);
  }

  statusText() {
    return this.figure.status();
  }

  sync() {
    const o = this.figure;
    const ui = this.ui;
    this.#buildRows();
    ui.preset.value = o.preset;
    ui.size.value = String(o.size);
    // The size is the synthetic loop's: elsewhere the slider is off, so no
    // arrow press switches the problem to a synthetic loop unasked.
    ui.size.disabled = o.preset !== 'synthetic';
    setText(ui.sizeOut, ui.size.disabled ? `${o.size} poses (synthetic loop only)` : `${o.size} poses`);
    ui.names.forEach((name, k) => {
      for (const [id, , getter] of METRICS) {
        const el = ui.cells[`${id}-${name}`];
        const value = o[getter](k);
        el.dataset.value = value === undefined ? '' : String(value);
        let text = o.readout_text(id, k);
        if (text === undefined) text = id === 'ms' && !o.timeable(k) ? 'too big to time' : '…';
        setText(el, text);
      }
      const p = o.exponent(k);
      const el = ui.cells[`exponent-${name}`];
      el.dataset.value = p === undefined ? '' : String(p);
      setText(el, o.readout_text('exponent', k) ?? '…');
    });
    const d = o.max_diff;
    ui.maxDiff.dataset.value = d === undefined ? '' : String(d);
    setText(ui.maxDiff, o.readout_text('max-diff', 0) ?? 'solving…');
  }

  /** The DOM and the picture follow a piece of background work. */
  #progress() {
    this.refresh();
    this.invalidate();
  }

  /**
   * Times each ordering's numeric factorization, then solves in every
   * ordering for the agreement — one piece per task, so the page stays
   * responsive; a change of problem (a new generation) abandons the rest.
   */
  async #measure() {
    const o = this.figure;
    if (!o || this.#measuring === o.generation) return;
    const generation = o.generation;
    this.#measuring = generation;
    const live = () => this.figure === o && o.generation === generation;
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
        this.#progress();
        await nextSlice(this);
      }
      if (!live()) return; // a new problem: its own loop owns the timers now
      for (const { k } of timed) o.release(k);
      // One solve per task: a large loop takes a second per ordering.
      while (live() && o.advance_agreement()) await nextSlice(this);
    } catch (e) {
      if (live()) this.error = e.message ?? String(e);
    }
    if (this.figure === o) this.#progress();
  }

  /** The size sweep of the log–log plot, one size per task, once per figure. */
  async #sweep() {
    const o = this.figure;
    if (!o || this.#sweeping || o.series_complete) return;
    this.#sweeping = true;
    try {
      while (this.figure === o && !o.series_complete) {
        await nextSlice(this);
        if (this.figure !== o) break;
        o.advance_series();
        this.#progress();
      }
    } catch (e) {
      if (this.figure === o) this.error = e.message ?? String(e);
    }
    this.#sweeping = false;
  }
}
