// w15.1 the loop-closure smoother: <springs-smoother>.

import { bootFigure, springs, STYLE, h, scientific, guarded, CanvasSize, paint, markReady, afterPaint } from './common.js';

const APARTMENT_LABEL = 'The Apartment loop as springs: the estimate, dead reckoning, ground truth, landmarks and every factor coloured by its residual. Focus and use the arrow keys to name springs, tensest first.';

/** Larger files are refused before reading (the reader caps a line at 1 MiB). */
const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** The file controls' own styles, beside the shared ones. */
const FILE_STYLE = `
.stage.dropping { outline: 3px dashed var(--accent); outline-offset: -6px; }
/* One line of constant height whatever it shows, so progress never shifts
   the page (a shift can resize the other figures' device-pixel boxes and
   make them redraw on the main thread). */
.filebar { display: flex; flex-wrap: nowrap; gap: 8px 14px; align-items: center; padding: 0 14px;
  height: 50px; border-top: 1px solid var(--line); font-size: 13.5px; color: #555; contain: strict; }
.filebar > * { flex: none; }
.filebar input[type=file] { font-size: 13px; max-width: 15em; }
.filebar progress { width: 10em; height: 0.9em; accent-color: var(--accent); }
.filebar [hidden] { display: none; }
.file-status { margin: 0; flex: 1 1 0 !important; min-width: 0; white-space: nowrap; overflow: hidden;
  text-overflow: ellipsis; font-variant-numeric: tabular-nums; }
@media (max-width: 640px) {
  .filebar { flex-wrap: wrap; height: auto; min-height: 50px; padding: 8px 14px; contain: layout paint; }
  .file-status { flex-basis: 100% !important; white-space: normal; }
}
.file-error { margin: 0; padding: 7px 14px; border-top: 1px solid var(--line); color: var(--warn);
  font-weight: 600; font-size: 13.5px; background: #fbe9df; }
.file-error[hidden] { display: none; }
`;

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
  #size = null; // CanvasSize of the canvas
  #frame = 0; // pending requestAnimationFrame id
  #running = false;
  #lastStep = 0;
  #hovered = null;
  /** A reader's file: its worker, and once solved the frame it drew. */
  #file = null;

  connectedCallback() {
    if (this.shadowRoot) {
      if (!this.#sm) this.#boot();
      return;
    }
    const root = this.attachShadow({ mode: 'open' });
    root.append(h('style', { text: STYLE }), h('style', { text: FILE_STYLE }), this.#build());
    this.#boot();
  }

  disconnectedCallback() {
    // Moved elements reconnect in the same task; only free a removed one.
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#stop();
      this.#closeFile();
      this.#size?.disconnect();
      this.#size = null;
      this.#sm?.free();
      this.#sm = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (!this.#sm) return;
    if (name === 'scene' || name === 'seed') {
      this.#sm.free();
      this.#sm = null;
      this.#boot();
      return;
    }
    this.#guard(() => this.#applyAttribute(name, value));
  }

  #boot() {
    const ui = this.#ui;
    return bootFigure(this, ui.status, (exports) => {
      // Measured before anything here changes the page, so no layout is forced.
      this.#size ??= new CanvasSize(this.#ui.canvas, () => this.#invalidate());
      this.#memory = exports.memory;
      const seed = Number(this.getAttribute('seed') ?? 42);
      // The bad-start row is solved after the first frame (#solveBadRow).
      this.#sm = guarded(springs.Smoother.deferred(this.getAttribute('scene') ?? 'apartment', seed), ui.status, () => { this.#sm = null; });
      for (const name of ['inject', 'lie', 'kernel', 'kernel-param', 'init', 'ellipses']) {
        if (this.hasAttribute(name)) this.#applyAttribute(name, this.getAttribute(name));
      }
    }, () => {
      ui.controls.disabled = false;
      this.#syncControls();
      this.#drawNow();
      return this.#solveBadRow();
    }, { waitTurn: !this.hasAttribute('data-ready') }); // a new scene or seed does not queue
  }

  /**
   * The bad-start row, solved once the first frame is on screen: nothing
   * drawn depends on it (it is the second row of tiles), and its solve is
   * about three quarters of the construction's (18 LM trials against 6), so
   * the reader gets the figure first. Until then its tiles read "solving…";
   * a setting change meanwhile solves both rows itself. Resolves once done:
   * the next figure's turn waits for it.
   */
  #solveBadRow() {
    if (!this.#sm?.bad_pending) return null;
    return afterPaint().then(() => {
      if (this.#sm?.bad_pending) this.#guard(() => this.#sm.solve_bad_row());
    });
  }

  /** The first frame: drawn now, at the size measured now, not a frame later. */
  #drawNow() {
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#draw(performance.now());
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
      'aria-label': APARTMENT_LABEL,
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
    ui.badName = h('div', { class: 'rowname', text: 'from the bad start' });
    ui.badRow = row('alt', ui.badName, ui.bad, 'bad-', ', from the bad start');
    const tiles = h('div', { class: 'tiles' }, row('main', ui.rowName, ui.values, '', ''), ui.badRow);
    ui.status = h('p', { class: 'status', 'aria-live': 'polite' });

    // A reader's own g2o / TORO file: picked here or dropped on the map.
    ui.file = h('input', { type: 'file', accept: '.g2o,.graph,.txt', 'data-testid': 'file', id: 'file',
      'aria-label': 'Open a g2o or TORO pose-graph file' });
    ui.progress = h('progress', { 'data-testid': 'progress', max: '1', hidden: true, 'aria-label': 'Solving the file' });
    ui.cancel = h('button', { type: 'button', 'data-testid': 'cancel', hidden: true, text: 'Cancel' });
    ui.back = h('button', { type: 'button', 'data-testid': 'apartment', hidden: true, text: 'Back to the Apartment' });
    ui.fileStatus = h('p', { class: 'file-status', role: 'status', 'data-testid': 'file-status', 'data-state': '',
      text: 'Or drop a .g2o or TORO .graph file on the map: it is solved in the background.' });
    ui.fileError = h('p', { class: 'file-error', role: 'alert', 'data-testid': 'file-error', hidden: true });
    const filebar = h('div', { class: 'filebar' },
      h('label', { for: 'file', text: 'Your pose graph' }), ui.file, ui.progress, ui.cancel, ui.back, ui.fileStatus);

    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    ui.stage = h('div', { class: 'stage' }, ui.canvas, ui.fallback);
    this.#wire();
    ui.controls = controls;
    return h('div', { class: 'figure' }, ui.stage, ui.hint, controls, filebar, ui.fileError, tiles, ui.status);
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
      this.#leaveFileView();
      this.#stop();
      if (this.#sm.is_done) this.#sm.reset();
      this.#sm.step();
      this.#invalidate();
    }));
    ui.reset.addEventListener('click', () => this.#guard(() => {
      this.#leaveFileView();
      this.#stop();
      this.#sm.reset();
      this.#invalidate();
    }));
    ui.run.addEventListener('click', () => this.#guard(() => {
      if (this.#running) return this.#stop();
      this.#leaveFileView();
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

    ui.file.addEventListener('change', () => {
      const [file] = ui.file.files;
      if (file) this.#openFile(file);
      ui.file.value = ''; // the same file again is a new change
    });
    ui.cancel.addEventListener('click', () => {
      const name = this.#file?.name;
      this.#closeFile();
      this.#fileState('cancelled', name ? `Cancelled: ${name} was not solved.` : 'Cancelled.');
    });
    ui.back.addEventListener('click', () => this.#closeFile());
    ui.stage.addEventListener('dragover', (e) => {
      if (![...(e.dataTransfer?.types ?? [])].includes('Files')) return;
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
      ui.stage.classList.add('dropping');
    });
    ui.stage.addEventListener('dragleave', () => ui.stage.classList.remove('dropping'));
    ui.stage.addEventListener('drop', (e) => {
      ui.stage.classList.remove('dropping');
      const file = e.dataTransfer?.files?.[0];
      if (!file) return;
      e.preventDefault();
      if (this.#sm) this.#openFile(file);
    });

    const c = ui.canvas;
    c.addEventListener('pointermove', (e) => {
      if (!this.#sm || this.#file?.frame) return;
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
      if (!this.#sm || this.#file?.frame || !c.matches(':focus-visible')) return;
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
      if (!this.#sm || this.#file?.frame) return;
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
      this.#leaveFileView();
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

  /**
   * Solves a reader's file in a worker (web/js/worker.js): progress and a
   * cancel button while it runs, then its drawing replaces the Apartment's
   * until any control, or "Back to the Apartment", brings the figure back.
   */
  #openFile(file) {
    const ui = this.#ui;
    this.#closeFile();
    this.#stop();
    ui.fileError.hidden = true;
    if (file.size > MAX_FILE_BYTES) {
      this.#fileFailed(`${file.name} is ${(file.size / 1048576).toFixed(0)} MB; files up to ${MAX_FILE_BYTES / 1048576} MB are read.`);
      return;
    }
    let worker;
    try {
      worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    } catch (e) {
      this.#fileFailed(`Could not start the file solver: ${e.message ?? e}`);
      return;
    }
    this.#file = { worker, name: file.name, summary: file.name, frame: null, requested: null };
    worker.onmessage = ({ data }) => this.#onWorker(worker, data);
    worker.onerror = (e) => {
      e.preventDefault();
      if (this.#file?.worker === worker) this.#fileFailed(`${file.name}: ${e.message || 'the file solver stopped'}`);
    };
    ui.progress.hidden = false;
    ui.progress.removeAttribute('value'); // indeterminate while reading
    ui.progress.dataset.value = '0';
    ui.cancel.hidden = false;
    this.#fileState('reading', `Reading ${file.name}…`);
    const { w, h: hh, dpr } = this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
    this.#file.requested = `${w}×${hh}@${dpr}`;
    worker.postMessage({ type: 'solve', file, width: Math.max(w, 1), height: Math.max(hh, 1), dpr });
  }

  #onWorker(worker, msg) {
    const f = this.#file;
    const ui = this.#ui;
    if (!f || f.worker !== worker) return; // a closed file's late message
    switch (msg.type) {
      case 'phase':
        this.#fileState(msg.state, msg.text);
        break;
      case 'parsed':
        f.summary = msg.summary;
        ui.progress.value = 0;
        this.#fileState('solving', `${msg.summary} · ${msg.status}`);
        break;
      case 'progress':
      case 'solved':
        ui.progress.value = msg.progress;
        ui.progress.dataset.value = String(msg.progress);
        ui.fileStatus.dataset.iterations = String(msg.iterations);
        ui.fileStatus.dataset.cost = String(msg.cost);
        if (msg.type === 'solved') {
          ui.cancel.hidden = true;
          this.#fileState('drawing', `${f.summary} · ${msg.status} · drawing…`);
          f.status = msg.status;
        } else {
          this.#fileState('solving', `${f.summary} · ${msg.status}`);
        }
        break;
      case 'frame':
        f.frame?.close?.();
        f.frame = msg.bitmap;
        ui.canvas.setAttribute('aria-label', `${f.summary}, solved: the estimate with every factor as a spring coloured by its residual, and J per LM trial.`);
        ui.back.hidden = false;
        this.#hint(null);
        this.#fileState('drawn', `${f.summary} · ${f.status ?? ''}`);
        this.#invalidate();
        break;
      case 'error':
        this.#fileFailed(msg.message);
        break;
    }
  }

  #fileState(state, text) {
    const el = this.#ui.fileStatus;
    el.dataset.state = state;
    el.textContent = text;
    el.title = text; // the line may be cut short with an ellipsis
  }

  /** The reader's message (with its line number) in the alert, and the Apartment back. */
  #fileFailed(message) {
    this.#closeFile();
    this.#ui.fileError.textContent = message;
    this.#ui.fileError.hidden = false;
    this.#fileState('error', 'The file was not solved: see the message below.');
  }

  /** Stops the worker (cancelling a solve) and shows the Apartment again. */
  #closeFile() {
    const f = this.#file;
    if (!f) return;
    f.worker.terminate();
    f.frame?.close?.();
    this.#file = null;
    const ui = this.#ui;
    if (f.frame) ui.canvas.setAttribute('aria-label', APARTMENT_LABEL);
    ui.progress.hidden = true;
    ui.cancel.hidden = true;
    ui.back.hidden = true;
    delete ui.fileStatus.dataset.iterations;
    delete ui.fileStatus.dataset.cost;
    this.#fileState('', 'Or drop a .g2o or TORO .graph file on the map: it is solved in the background.');
    this.#invalidate();
  }

  /** A control was used: a shown file gives way to the Apartment. */
  #leaveFileView() {
    if (this.#file?.frame) this.#closeFile();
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

  #invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame((t) => this.#draw(t));
  }

  #draw(now) {
    this.#frame = 0;
    const sm = this.#sm;
    if (!sm) return;
    const { w, h: hh, dpr } = this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
    if (w < 1 || hh < 1) {
      this.#showReadouts(); // hidden: nothing to draw, the numbers still show
      return;
    }
    const file = this.#file?.frame ? this.#file : null;
    if (file) {
      // The worker draws; here only its pixels are put. A new size asks it again.
      const size = `${w}×${hh}@${dpr}`;
      if (file.requested !== size && (file.frame.width !== w || file.frame.height !== hh)) {
        file.requested = size;
        file.worker.postMessage({ type: 'render', width: w, height: hh, dpr });
      }
      const c = this.#ui.canvas;
      if (c.width !== file.frame.width || c.height !== file.frame.height) {
        c.width = file.frame.width;
        c.height = file.frame.height;
      }
      const ctx = c.getContext('2d');
      ctx.clearRect(0, 0, c.width, c.height);
      ctx.drawImage(file.frame, 0, 0);
      this.#showReadouts();
      return;
    }
    try {
      if (this.#running && now - this.#lastStep >= RUN_PACE_MS) {
        this.#lastStep = now;
        if (!sm.step()) this.#stop();
      }
      paint(this.#ui.canvas, sm, this.#memory, w, hh, dpr);
    } catch (e) {
      this.#stop();
      this.#ui.error = e.message ?? String(e);
    }
    this.#showReadouts();
    if (this.#running) this.#invalidate();
    markReady(this, this.#ui.fallback);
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
    // A deferred bad-start row (#solveBadRow) shows that it is on its way.
    const pending = sm.bad_pending;
    for (const [id, , unit, getter, fmt] of READOUTS) {
      fill(ui.values[id], sm[getter], fmt, unit);
      if (pending) {
        ui.bad[id].dataset.value = '';
        ui.bad[id].textContent = '…';
      } else {
        fill(ui.bad[id], sm[`bad_${getter}`], fmt, unit);
      }
    }
    if (pending !== (ui.badRow.dataset.state === 'solving')) {
      ui.badRow.dataset.state = pending ? 'solving' : 'solved';
      ui.badRow.setAttribute('aria-busy', String(pending));
      ui.badName.textContent = pending ? 'from the bad start: solving…' : 'from the bad start';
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
