// w15.1's file bar: a reader's own g2o / TORO file, picked or dropped on the
// map, solved in a worker (worker.js, the same wasm package) with progress
// and a cancel button; once solved, its drawing replaces the Apartment's
// until "Back to the Apartment" brings the figure back. The Apartment's
// controls never drop the reader's graph silently: they change the
// Apartment behind it and the note line says so (issue 17 item 7). The
// parser's notes (skipped lines, the anchor prior it added) are shown on
// that line too (item 6). The worker draws; here its bitmap is only put
// into the canvas.

import { h } from './dom.js';

/** Larger files are refused before reading (the reader caps a line at 1 MiB). */
const MAX_FILE_BYTES = 64 * 1024 * 1024;

const IDLE = 'Or drop a .g2o or TORO .graph file on the map: it is solved in the background.';

/** The file bar's styles. */
export const FILE_STYLE = `
.stage.dropping { outline: 3px dashed var(--accent); outline-offset: -6px; }
/* One line of constant height whatever it shows, so progress never shifts
   the page (a shift can resize the other figures' device-pixel boxes and
   make them redraw on the main thread). */
.filebar { display: flex; flex-wrap: nowrap; gap: 8px 14px; align-items: center; padding: 0 14px;
  height: 50px; border-top: 1px solid var(--line); font-size: 13.5px; color: var(--muted); contain: strict; }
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
  font-weight: 600; font-size: 13.5px; background: var(--warn-wash); }
.file-error[hidden] { display: none; }
/* Over the bottom of the map, not below it: a line appearing would shift
   the page (see .filebar). */
.file-note { position: absolute; left: 0; right: 0; bottom: 0; margin: 0; padding: 6px 14px;
  border-top: 1px solid var(--line); font-size: 13.5px; color: var(--ink-soft); background: color-mix(in srgb, var(--wash) 94%, transparent);
  white-space: pre-line; max-height: 50%; overflow: auto; }
.file-note[hidden] { display: none; }
.file-note .kept { color: var(--warn); font-weight: 600; }
`;

export class GraphFileView {
  /** The file bar and its error line, for the figure to place. */
  parts;
  #ui = {};
  #canvas;
  #backing;
  #onOpen;
  #onChange;
  #label;
  /** The file being solved or shown: its worker, and once solved the frame it drew. */
  #file = null;
  /** The palette the worker draws in (the figure's theme, already accepted by it). */
  #theme = 'light';

  /**
   * `canvas` is the figure's (its aria-label names the shown file, then
   * `label` again); `backing()` its size in device pixels; `onOpen()` runs
   * as a file is opened, `onChange(shown)` when the canvas must be redrawn
   * (`shown`: a solved file's drawing arrived).
   */
  constructor({ canvas, label, backing, onOpen, onChange }) {
    this.#canvas = canvas;
    this.#label = label;
    this.#backing = backing;
    this.#onOpen = onOpen;
    this.#onChange = onChange;
    const ui = this.#ui;
    ui.file = h('input', { type: 'file', accept: '.g2o,.graph,.txt', 'data-testid': 'file', id: 'file',
      'aria-label': 'Open a g2o or TORO pose-graph file' });
    ui.progress = h('progress', { 'data-testid': 'progress', max: '1', hidden: true, 'aria-label': 'Solving the file' });
    ui.cancel = h('button', { type: 'button', 'data-testid': 'cancel', hidden: true, text: 'Cancel' });
    ui.back = h('button', { type: 'button', 'data-testid': 'apartment', hidden: true, text: 'Back to the Apartment' });
    ui.status = h('p', { class: 'file-status', role: 'status', 'data-testid': 'file-status', 'data-state': '', text: IDLE });
    ui.error = h('p', { class: 'file-error', role: 'alert', 'data-testid': 'file-error', hidden: true });
    // The parser's notes on the shown file, then (once a control is used
    // while it is shown) what happened to the Apartment behind it.
    ui.notes = h('span', { 'data-testid': 'file-notes' });
    ui.kept = h('span', { class: 'kept', 'data-testid': 'file-kept' });
    ui.note = h('p', { class: 'file-note', 'data-testid': 'file-note', hidden: true }, ui.notes, ui.kept);
    const bar = h('div', { class: 'filebar' },
      h('label', { for: 'file', text: 'Your pose graph' }), ui.file, ui.progress, ui.cancel, ui.back, ui.status);
    this.parts = [bar, ui.error];

    ui.file.addEventListener('change', () => {
      const [file] = ui.file.files;
      if (file) this.open(file);
      ui.file.value = ''; // the same file again is a new change
    });
    ui.cancel.addEventListener('click', () => {
      const name = this.#file?.name;
      this.close();
      this.#state('cancelled', name ? `Cancelled: ${name} was not solved.` : 'Cancelled.');
    });
    ui.back.addEventListener('click', () => this.close());
  }

  /** Files dropped on `stage` are opened when `live()`; the note line is laid over it. */
  acceptDrops(stage, live) {
    stage.append(this.#ui.note);
    stage.addEventListener('dragover', (e) => {
      if (![...(e.dataTransfer?.types ?? [])].includes('Files')) return;
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
      stage.classList.add('dropping');
    });
    stage.addEventListener('dragleave', () => stage.classList.remove('dropping'));
    stage.addEventListener('drop', (e) => {
      stage.classList.remove('dropping');
      const file = e.dataTransfer?.files?.[0];
      if (!file) return;
      e.preventDefault();
      if (live()) this.open(file);
    });
  }

  /** The figure's theme changed: a shown file is drawn again in it (on the next draw). */
  set theme(name) {
    this.#theme = name;
    if (this.shown) this.#onChange(false);
  }

  /** Whether a solved file is shown in place of the Apartment. */
  get shown() {
    return Boolean(this.#file?.frame);
  }

  /**
   * A control was used. A shown file stays (the reader's graph is never
   * dropped silently): the note line says the control changed the
   * Apartment behind it, and points at "Back to the Apartment". Returns
   * whether a file is shown.
   */
  leave() {
    if (!this.shown) return false;
    const ui = this.#ui;
    ui.kept.textContent = `${ui.notes.textContent ? '\n' : ''}Your graph ${this.#file.name} stays shown: that control changed the Apartment behind it. Press “Back to the Apartment” to see it.`;
    ui.note.hidden = false;
    ui.back.focus({ preventScroll: true });
    return true;
  }

  /** The parser's notes (one per line), or none. */
  #setNotes(notes) {
    const ui = this.#ui;
    ui.notes.textContent = notes ? `Notes on the file: ${notes.trim().split('\n').join('; ')}.` : '';
    ui.kept.textContent = '';
    ui.note.hidden = !ui.notes.textContent;
  }

  /** Solves `file` in a worker: progress and a cancel button while it runs. */
  open(file) {
    const ui = this.#ui;
    this.close();
    this.#onOpen();
    ui.error.hidden = true;
    if (file.size > MAX_FILE_BYTES) {
      this.#failed(`${file.name} is ${(file.size / 1048576).toFixed(0)} MB; files up to ${MAX_FILE_BYTES / 1048576} MB are read.`);
      return;
    }
    let worker;
    try {
      worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    } catch (e) {
      this.#failed(`Could not start the file solver: ${e.message ?? e}`);
      return;
    }
    this.#file = { worker, name: file.name, summary: file.name, frame: null, requested: null };
    worker.onmessage = ({ data }) => this.#onWorker(worker, data);
    worker.onerror = (e) => {
      e.preventDefault();
      if (this.#file?.worker === worker) this.#failed(`${file.name}: ${e.message || 'the file solver stopped'}`);
    };
    ui.progress.hidden = false;
    ui.progress.removeAttribute('value'); // indeterminate while reading
    ui.progress.dataset.value = '0';
    ui.cancel.hidden = false;
    this.#state('reading', `Reading ${file.name}…`);
    const { w, h: hh, dpr } = this.#backing();
    this.#file.requested = `${w}×${hh}@${dpr} ${this.#theme}`;
    worker.postMessage({ type: 'solve', file, width: Math.max(w, 1), height: Math.max(hh, 1), dpr, theme: this.#theme });
  }

  #onWorker(worker, msg) {
    const f = this.#file;
    const ui = this.#ui;
    if (!f || f.worker !== worker) return; // a closed file's late message
    switch (msg.type) {
      case 'phase':
        this.#state(msg.state, msg.text);
        break;
      case 'parsed':
        f.summary = msg.summary;
        f.notes = msg.notes; // shown with the drawing: a line appearing mid-solve would shift the page
        ui.progress.value = 0;
        this.#state('solving', `${msg.summary} · ${msg.status}`);
        break;
      case 'progress':
      case 'solved':
        ui.progress.value = msg.progress;
        ui.progress.dataset.value = String(msg.progress);
        ui.status.dataset.iterations = String(msg.iterations);
        ui.status.dataset.cost = String(msg.cost);
        if (msg.type === 'solved') {
          ui.cancel.hidden = true;
          this.#state('drawing', `${f.summary} · ${msg.status} · drawing…`);
          f.status = msg.status;
        } else {
          this.#state('solving', `${f.summary} · ${msg.status}`);
        }
        break;
      case 'certified':
        f.certificate = msg;
        ui.status.dataset.certificate = msg.kind;
        break;
      case 'frame':
        f.frame?.close?.();
        f.frame = msg.bitmap;
        f.frameTheme = msg.theme;
        this.#canvas.setAttribute('aria-label', `${f.summary}, solved: the estimate with every factor as a spring coloured by its residual, and J per LM trial.`);
        ui.back.hidden = false;
        this.#setNotes(f.notes);
        this.#state('drawn', [f.summary, f.status, f.certificate?.text].filter(Boolean).join(' · '));
        this.#onChange(true);
        break;
      case 'error':
        this.#failed(msg.message);
        break;
    }
  }

  /**
   * Puts the shown file's frame into the canvas at `size` (a new size asks
   * the worker for a new drawing). Returns false when no file is shown.
   */
  draw({ w, h: hh, dpr }) {
    const file = this.#file?.frame ? this.#file : null;
    if (!file) return false;
    const size = `${w}×${hh}@${dpr} ${this.#theme}`;
    const stale = file.frame.width !== w || file.frame.height !== hh || file.frameTheme !== this.#theme;
    if (file.requested !== size && stale) {
      file.requested = size;
      file.worker.postMessage({ type: 'render', width: w, height: hh, dpr, theme: this.#theme });
    }
    const c = this.#canvas;
    if (c.width !== file.frame.width || c.height !== file.frame.height) {
      c.width = file.frame.width;
      c.height = file.frame.height;
    }
    const ctx = c.getContext('2d');
    ctx.clearRect(0, 0, c.width, c.height);
    ctx.drawImage(file.frame, 0, 0);
    return true;
  }

  #state(state, text) {
    const el = this.#ui.status;
    el.dataset.state = state;
    el.textContent = text;
    el.title = text; // the line may be cut short with an ellipsis
  }

  /** The reader's message (with its line number) in the alert, and the Apartment back. */
  #failed(message) {
    this.close();
    this.#ui.error.textContent = message;
    this.#ui.error.hidden = false;
    this.#state('error', 'The file was not solved: see the message below.');
  }

  /** Stops the worker (cancelling a solve) and shows the Apartment again. */
  close() {
    const f = this.#file;
    if (!f) return;
    f.worker.terminate();
    f.frame?.close?.();
    this.#file = null;
    const ui = this.#ui;
    if (f.frame) this.#canvas.setAttribute('aria-label', this.#label);
    ui.progress.hidden = true;
    ui.cancel.hidden = true;
    ui.back.hidden = true;
    delete ui.status.dataset.iterations;
    delete ui.status.dataset.cost;
    delete ui.status.dataset.certificate;
    this.#setNotes('');
    this.#state('', IDLE);
    this.#onChange(false);
  }
}
