// w15.1 the loop-closure smoother: <springs-smoother>.
//
//   <springs-smoother scene="apartment" seed="42" kernel="huber" inject></springs-smoother>
//
// Attributes: scene and seed (the wasm figure is made from them: a change
// makes a new one; seed="random" draws one from getrandom, shows it in the
// status line and writes it back into the attribute, so the world can be
// made again), inject, lie, kernel, kernel-param, init, ellipses. Rust
// owns the solves, the sentences and the pixels; this file owns the
// controls, the two rows of tiles and the run loop's pace (figure.js the
// rest). A reader's own file is graph-file.js's.

import { SpringsFigure, springs } from './figure.js';
import { walkKeys, namePointed, onKeys } from './input.js';
import { afterPaint } from './startup.js';
import { h, setText, readout, showNumber, select, group, caption, row, setHint } from './dom.js';
import { GraphFileView, FILE_STYLE } from './graph-file.js';

const APARTMENT_LABEL = 'The Apartment loop as springs: the estimate, dead reckoning, ground truth, landmarks and every factor coloured by its residual. Focus and use the arrow keys to name springs, tensest first.';
const IDLE_HINT = 'Hover a spring, or focus the figure and use the arrow keys, to name it and its residual e in σ.';

const CERTIFICATE_PENDING = 'Certificate of global optimality: once the solve has stopped.';

/** Milliseconds per LM trial while "run" animates: slow enough to read. */
const RUN_PACE_MS = 450;

/** The w15.1 readouts: test id, tile name, unit, field of readouts().row (Rust writes the text: row.text[id]). */
const READOUTS = [
  ['rmse', 'Trajectory RMSE', 'm', 'rmse'],
  ['landmark-rmse', 'Landmark RMSE', 'm', 'landmarkRmse'],
  ['drift', 'Final drift', 'm', 'drift'],
  ['cost', 'J', '', 'cost'],
  ['iterations', 'LM trials', '', 'iterations'],
  ['switched-off', 'Springs switched off', '', 'switchedOff'],
  ['false-weight', 'False closure weight', '', 'falseWeight'],
  ['false-sigma', 'False closure e', 'σ', 'falseSigma'],
];

/** The downloads: format, values, button text, accessible name. */
const DOWNLOADS = [
  ['g2o', 'start', 'g2o', 'Download the graph and its start as g2o'],
  ['json', 'start', 'JSON', 'Download the graph and its start as JSON'],
  ['g2o', 'estimate', 'g2o, solved', 'Download the graph with its estimate as g2o, solved'],
  ['json', 'estimate', 'JSON, solved', 'Download the graph with its estimate as JSON, solved'],
];

/** Offers `text` as a file named `name` (a Blob behind a link clicked once). */
function download(name, text) {
  const url = URL.createObjectURL(new Blob([text], { type: name.endsWith('.json') ? 'application/json' : 'text/plain' }));
  const a = h('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 0);
}

/** The back-end menu, from Rust (names, labels, parameter symbols, units, ranges); read once the wasm is in. */
let backEnds = null;
function menu() {
  backEnds ??= new Map(springs.Smoother.back_ends().map((b) => {
    const entry = { name: b.name, label: b.label, symbol: b.symbol, unit: b.unit, min: b.min, max: b.max, step: b.step };
    b.free();
    return [entry.name, entry];
  }));
  return backEnds;
}

/** w15.1's own rules: the stage's shape, the inject toggle, two rows of tiles; then the file bar's. */
const STYLE = `
.stage { aspect-ratio: 880 / 420; }
button[data-testid="inject"][aria-pressed="true"] { background: var(--warn-wash); border-color: var(--warn-edge); color: var(--warn); }
button[data-testid="inject"][aria-pressed="true"]::before { content: "✓ "; }
.certificate { margin: 0; padding: 8px 14px; border-top: 1px solid var(--line); font-size: 13.5px; color: var(--ink-soft); }
.tiles { border-top: 1px solid var(--line); font-variant-numeric: tabular-nums; }
.tilerow { display: grid; grid-template-columns: 8.5em repeat(7, minmax(0, 1fr)); align-items: end;
  border-bottom: 1px solid var(--line); }
.tilerow > * { padding: 8px 10px; min-width: 0; }
.alt .tile-name { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); }
.rowname { font-size: 13px; line-height: 1.3; color: var(--muted); align-self: center; }
.tiles [role=status] { font-size: 18px; font-weight: 650; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }
.alt { background: var(--wash); }
.alt [role=status] { font-size: 14.5px; font-weight: 500; color: var(--ink-soft); }
.tiles .unit { font-size: 12px; font-weight: 400; color: var(--muted); margin-left: 2px; }
@media (max-width: 640px) {
  .stage { aspect-ratio: 360 / 440; }
  .tilerow { grid-template-columns: repeat(4, minmax(0, 1fr)); }
  .rowname { grid-column: 1 / -1; padding-bottom: 0; font-weight: 600; }
  .alt .tile-name { position: static; width: auto; height: auto; clip-path: none; }
  .tiles [role=status] { font-size: 16px; }
}
@media (max-width: 400px) {
  .tilerow { grid-template-columns: repeat(3, minmax(0, 1fr)); }
}
${FILE_STYLE}`;

export class SpringsSmoother extends SpringsFigure {
  static announced = ['rmse', 'cost'];
  static observedAttributes = ['scene', 'seed', 'inject', 'lie', 'kernel', 'kernel-param', 'init', 'ellipses'];
  static madeFrom = ['scene', 'seed'];
  static style = STYLE;
  static label = APARTMENT_LABEL;

  /** A reader's file, solved in a worker and shown in place of the Apartment. */
  #file = null;

  /** The certificate worker, the settings it was last asked about, and that request's id. */
  #certificate = { worker: null, key: null, id: 0 };

  /** The seed the figure was made from. */
  #seed = 42;

  /** The seed drawn for seed="random" (null when the page gave one). */
  #drawn = null;
  /** True while create() writes a drawn seed back: not a new seed to remake from. */
  #reflecting = false;

  attributeChangedCallback(name, old, value) {
    if (!this.#reflecting) super.attributeChangedCallback(name, old, value);
  }

  create() {
    let seed = Number(this.getAttribute('seed') ?? 42);
    this.#drawn = null;
    if (this.getAttribute('seed') === 'random') {
      // The one draw from the platform's randomness; from here on the figure
      // is a pure function of the seed, which the attribute now holds.
      seed = springs.drawSeed();
      this.#drawn = seed;
      this.#reflecting = true;
      try {
        this.setAttribute('seed', String(seed));
      } finally {
        this.#reflecting = false;
      }
    }
    this.#seed = seed;
    // The bad-start row is solved after the first frame (started()).
    return springs.Smoother.deferred(this.getAttribute('scene') ?? 'apartment', seed);
  }

  /** Attributes pick defaults; they go through the same validation as the controls. */
  apply(name, value) {
    const sm = this.figure;
    switch (name) {
      case 'inject': sm.set_inject(value !== null && value !== 'false'); break;
      case 'lie': if (value !== null) sm.set_lie(Number(value)); break;
      case 'kernel': if (value !== null) sm.set_kernel(value); break;
      case 'kernel-param': if (value !== null) sm.set_kernel_param(Number(value)); break;
      case 'init': if (value !== null) sm.set_init(value); break;
      case 'ellipses': sm.set_ellipses(value !== null && value !== 'false'); break;
    }
  }

  /**
   * The bad-start row, solved once the first frame is on screen: nothing
   * drawn depends on it (it is the second row of tiles), and it is about
   * half of the construction's solving (7 LM trials of 14 at first; with the
   * lie, Geman–McClure takes 37 and 25, GNC-GM 174 and 174), so the reader gets
   * the figure first. Until then its tiles read "solving…";
   * a setting change meanwhile solves both rows itself. Resolves once done:
   * the next figure's turn waits for it.
   */
  started() {
    if (!this.figure?.bad_pending) return null;
    return afterPaint().then(() => {
      if (this.figure?.bad_pending) this.guard((sm) => sm.solve_bad_row(), { own: true });
    });
  }

  build() {
    const ui = this.ui;
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.hint(null);

    const button = (id, text, attrs = {}) => h('button', { type: 'button', 'data-testid': id, text, ...attrs });
    ui.inject = button('inject', 'False loop closure', { 'aria-pressed': 'false' });
    ui.lie = h('input', {
      type: 'range', min: '0', max: '5', step: '0.1', value: '1.6', 'data-testid': 'lie',
      'aria-label': 'False closure error in metres', id: 'lie',
    });
    ui.lieOut = h('output', { for: 'lie' });
    ui.kernel = select('kernel', []); // filled from Rust's menu once the wasm is in (sync)
    ui.param = h('input', {
      type: 'range', value: '1', 'data-testid': 'kernel-param',
      id: 'kernel-param', 'aria-label': 'Kernel parameter in sigmas',
    });
    ui.paramOut = h('output', { for: 'kernel-param' });
    ui.paramName = h('label', { for: 'kernel-param', text: 'Kernel scale' });
    ui.init = select('init', [['odometry', 'dead reckoning'], ['bad', 'bad start (believed the lie)']]);
    ui.ellipses = button('ellipses', 'Ellipses', { 'aria-pressed': 'false' });
    ui.step = button('step', 'Step');
    ui.run = button('run', 'Run', { class: 'primary' });
    ui.reset = button('reset', 'Reset');
    // Take the graph home: Rust writes the file, the page only makes the link.
    ui.downloads = DOWNLOADS.map(([format, values, text, label]) =>
      button(`download-${format}-${values}`, text, { 'aria-label': label, 'data-format': format, 'data-values': values }));

    // Disabled until the figure starts.
    ui.controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      group(caption('Inject'), ui.inject),
      group(h('label', { for: 'lie', text: 'Its error' }), row(ui.lie, ui.lieOut)),
      group('Kernel on every factor', ui.kernel),
      group(ui.paramName, row(ui.param, ui.paramOut)),
      group('Start from', ui.init),
      group(caption('Levenberg–Marquardt'), row(ui.step, ui.run, ui.reset)),
      group(caption('Marginals'), ui.ellipses),
      group(caption('Take the graph home'), row(...ui.downloads)),
    );

    ui.values = {};
    ui.bad = {};
    const tiles = (cls, rowName, ids, prefix, suffix) => {
      const r = h('div', { class: `tilerow ${cls}`, role: 'group', 'aria-label': rowName.textContent }, rowName);
      for (const [id, name] of READOUTS) {
        ids[id] = readout(`${prefix}${id}`, `${name}${suffix}`);
        r.append(h('div', { class: 'tile' }, h('span', { class: 'tile-name', text: name }), ids[id]));
      }
      return r;
    };
    ui.rowName = h('div', { class: 'rowname', text: 'from dead reckoning' });
    ui.badName = h('div', { class: 'rowname', text: 'from the bad start' });
    ui.badRow = tiles('alt', ui.badName, ui.bad, 'bad-', ', from the bad start');

    this.#file = new GraphFileView({
      canvas: ui.canvas,
      label: APARTMENT_LABEL,
      backing: () => this.backing(),
      onOpen: () => this.stop(),
      onChange: (shown) => {
        if (shown) {
          this.stop(); // a run started while the file was solving would step unseen
          this.hint(null);
        }
        this.invalidate();
      },
    });
    // The certificate of global optimality (Rust's verdict and words).
    ui.certificate = h('p', { class: 'certificate', 'data-testid': 'certificate', 'data-value': '', text: CERTIFICATE_PENDING });
    return [ui.hint, ui.controls, ...this.#file.parts,
      h('div', { class: 'tiles' }, tiles('main', ui.rowName, ui.values, '', ''), ui.badRow), ui.certificate];
  }

  /** The file worker draws the reader's graph in the same palette. */
  applyTheme(name) {
    super.applyTheme(name);
    this.#file.theme = name;
  }

  wire() {
    const ui = this.ui;
    ui.inject.addEventListener('click', () => this.#change((sm) => sm.set_inject(!sm.inject)));
    ui.lie.addEventListener('input', () => this.#change((sm) => sm.set_lie(Number(ui.lie.value))));
    ui.kernel.addEventListener('change', () => this.#change((sm) => sm.set_kernel(ui.kernel.value)));
    ui.param.addEventListener('input', () => this.#change((sm) => sm.set_kernel_param(Number(ui.param.value))));
    ui.init.addEventListener('change', () => this.#change((sm) => sm.set_init(ui.init.value)));
    ui.ellipses.addEventListener('click', () => this.#change((sm) => sm.set_ellipses(!sm.ellipses)));
    ui.step.addEventListener('click', () => this.#change((sm) => {
      if (sm.is_done) sm.reset();
      sm.step();
    }));
    ui.reset.addEventListener('click', () => this.#change((sm) => sm.reset()));
    for (const b of ui.downloads) {
      b.addEventListener('click', () => this.guard((sm) => {
        download(`apartment-${b.dataset.values}.${b.dataset.format}`, sm.export(b.dataset.format, b.dataset.values));
      }));
    }
    ui.run.addEventListener('click', () => this.guard((sm) => {
      if (this.running) return this.stop();
      if (this.#file.leave()) return; // a run behind the reader's graph would step unseen
      sm.reset();
      this.runPaced({
        button: ui.run,
        label: 'Pause the run',
        step: () => this.figure.step(),
        pace: () => RUN_PACE_MS,
        finish: () => sm.run_to_end(),
      });
    }));
    this.#file.acceptDrops(ui.stage, () => this.figure !== null);

    const c = ui.canvas;
    const fileShown = () => this.#file.shown;
    namePointed(this, { hover: (sm, x, y) => sm.hover(x, y), leave: (sm) => sm.clear_focus(), ignore: fileShown });
    c.addEventListener('focus', () => {
      if (!this.figure || fileShown() || !c.matches(':focus-visible')) return;
      this.hint(this.figure.focus_spring(1));
      this.invalidate();
    });
    c.addEventListener('blur', () => {
      if (!this.figure) return;
      this.figure.clear_focus();
      this.hint(null);
      this.invalidate();
    });
    const from = (sm, delta) => {
      sm.clear_focus();
      this.hint(sm.focus_spring(delta));
    };
    onKeys(this, {
      ...walkKeys((sm, delta) => this.hint(sm.focus_spring(delta))),
      Home: (sm) => from(sm, 1),
      End: (sm) => from(sm, -1),
      Escape: (sm) => {
        sm.clear_focus();
        this.hint(null);
      },
    }, { ignore: fileShown });
  }

  /** A control was used: any run stops, the change applies (it re-solves); a shown file stays and says so. */
  #change(apply) {
    this.guard((sm) => {
      this.#file.leave();
      this.stop();
      apply(sm);
      this.invalidate();
    });
  }

  paint(size) {
    if (!this.#file.draw(size)) super.paint(size);
  }

  teardown() {
    this.#file.close();
    this.#certificate.worker?.terminate();
    this.#certificate = { worker: null, key: null, id: 0 };
  }

  hint(text) {
    setHint(this.ui.hint, text, 'Spring: ', IDLE_HINT);
  }

  statusText() {
    const drawn = this.#drawn === null ? '' : `seed ${this.#drawn} (drawn) · `;
    return `${drawn}${this.figure.status()} · ${this.figure.worst()}`;
  }

  /** Controls show the facade's settings (attributes may have set them); the tiles its readouts. */
  sync() {
    const ui = this.ui;
    const sm = this.figure;
    const inject = sm.inject;
    ui.inject.setAttribute('aria-pressed', String(inject));
    ui.lie.disabled = !inject;
    ui.lie.value = String(sm.lie);
    setText(ui.lieOut, `${sm.lie.toFixed(1)} m`);
    if (ui.kernel.options.length === 0) {
      for (const b of menu().values()) ui.kernel.add(new Option(b.label, b.name));
    }
    ui.kernel.value = sm.kernel;
    const b = menu().get(sm.kernel);
    const robust = b.symbol !== '';
    Object.assign(ui.param, { min: String(b.min), max: String(b.max), step: String(b.step) });
    ui.param.disabled = !robust;
    ui.param.value = String(sm.kernel_param);
    setText(ui.paramOut, robust ? `${sm.kernel_param.toFixed(1)} ${b.unit}` : '—');
    setText(ui.paramName, robust ? `Kernel ${b.symbol}` : 'Kernel scale');
    ui.param.setAttribute('aria-label', `Kernel parameter ${robust ? b.symbol : 'scale'} in ${b.unit === 'σ²' ? 'sigmas squared' : 'sigmas'}`);
    // Graduated non-convexity steps one stage of its μ schedule at a time.
    ui.step.title = sm.kernel === 'gnc-gm' ? 'One GNC stage: an LM solve at the next μ' : 'One LM trial';
    ui.init.value = sm.init;
    ui.ellipses.setAttribute('aria-pressed', String(sm.ellipses));

    // A deferred bad-start row (started()) shows that it is on its way.
    // Every readout of the frame in one object (Rust's), not a call per tile.
    const { row, bad } = sm.readouts();
    const pending = !bad;
    for (const [id, , unit, field] of READOUTS) {
      showNumber(ui.values[id], row[field], () => row.text[id], unit);
      if (pending) {
        ui.bad[id].dataset.value = '';
        ui.bad[id].textContent = '…';
      } else {
        showNumber(ui.bad[id], bad[field], () => bad.text[id], unit);
      }
    }
    if (pending !== (ui.badRow.dataset.state === 'solving')) {
      ui.badRow.dataset.state = pending ? 'solving' : 'solved';
      ui.badRow.setAttribute('aria-busy', String(pending));
      ui.badName.textContent = pending ? 'from the bad start: solving…' : 'from the bad start';
    }
    setText(ui.rowName, sm.init === 'bad' ? 'from the bad start' : 'from dead reckoning');
    this.#certify(sm);
  }

  /**
   * Asks the certificate worker about the settled map (once per settings);
   * the line says "certifying…" until the newest answer arrives.
   */
  #certify(sm) {
    const ui = this.ui;
    if (!sm.is_done) {
      this.#certificate.key = null;
      ui.certificate.dataset.value = '';
      setText(ui.certificate, CERTIFICATE_PENDING);
      return;
    }
    const ask = { seed: this.#seed, inject: sm.inject, lie: sm.lie, kernel: sm.kernel, kernelParam: sm.kernel_param, init: sm.init };
    const key = JSON.stringify(ask);
    const c = this.#certificate;
    if (c.key === key) return;
    c.key = key;
    c.id += 1;
    ui.certificate.dataset.value = '';
    setText(ui.certificate, 'Certificate of global optimality: certifying…');
    if (!c.worker) {
      c.worker = new Worker(new URL('./certify-worker.js', import.meta.url), { type: 'module' });
      c.worker.onmessage = ({ data }) => {
        if (data.dead) {
          c.worker?.terminate();
          c.worker = null;
        }
        if (data.id !== c.id) return; // a stale answer: the settings moved on
        ui.certificate.dataset.value = data.kind;
        setText(ui.certificate, `Certificate of global optimality: ${data.text}.`);
      };
    }
    c.worker.postMessage({ id: c.id, ...ask });
  }
}
