// SpringsFigure: the one element base class of every figure
// (<springs-smoother>, <springs-sparsity>, <springs-orderings>,
// <springs-kernels>). It owns what is the same for all of them — the shadow
// root and its shell, the start (the page's wasm instance and the figure's
// turn), attributes, the guard around every action, invalidation and
// drawing, and the hand-off after the first frame — so an element declares
// only its attributes, controls and readouts:
//
//   class SpringsX extends SpringsFigure {
//     static observedAttributes = ['preset'];
//     static style = '.stage { aspect-ratio: 960 / 420; }';
//     static label = 'The graph and its pattern. Focus and use the arrow keys to …';
//     build() { /* this.ui.hint, .controls, …; returns what goes between stage and status */ }
//     wire() { this.ui.preset.addEventListener('change', () => this.guard((x) => { x.set_preset(…); this.invalidate(); })); }
//     create() { return new springs.X('hub'); }
//     apply(name, value) { if (value !== null) this.figure.set_preset(value); }
//     sync() { /* controls and readouts from this.figure */ }
//     statusText() { return this.figure.status(); }
//   }
//
// The rules, written once here:
// - Every action goes through `guard`. A refusal (a JsError naming a bad
//   input) becomes the error line and the figure keeps its state; a trap
//   stops the figure (guard.js). Either way the controls, readouts and
//   status line are then re-synced: a refused action can have changed part
//   of the state, and the error line has to appear or go, so the DOM is
//   always brought back to the figure's state — which is cheap (`setText`
//   writes only what changed). The pixels are not: a frame of w15.1 costs
//   13–22 ms, so an action asks for one (`invalidate`) when it changed the
//   picture; a refusal always does.
// - A refused attribute leaves the figure as it was, its message in the
//   error line, until a valid value (or any accepted action) clears it. At
//   start-up, when the wasm figure cannot be made at all (w15.1's `scene`
//   and `seed`, the attributes it is made from), there is nothing to leave:
//   the figure waits, controls disabled and readouts empty, its status
//   saying what it waits for, and starts once a valid value arrives.
// - The theme (theme.js: a `theme` attribute on the element or an
//   ancestor, else prefers-color-scheme) is the figure's like any
//   attribute: set before the first frame, and on every change, with a
//   redraw; `data-theme` on the element picks the CSS colours (style.js)
//   from the moment it connects, before the wasm is there.
// - The first frame is drawn in the task that made the figure, at the size
//   measured then (`#drawNow`); then `data-ready` is set, `springs-ready`
//   fires, and the next figure gets its turn once `started()` has settled.

import { springs, chapterWasm } from './wasm.js';
import { startFigure } from './startup.js';
import { guarded, wasmFailure } from './guard.js';
import { CanvasSize, paint } from './canvas.js';
import { h, setText } from './dom.js';
import { SHARED_STYLE } from './style.js';
import { ThemeFollower } from './theme.js';
import { announceSoon } from './announce.js';

export { springs };

const messageOf = (e) => e?.message ?? String(e);


export class SpringsFigure extends HTMLElement {
  /** The wasm module the figure is made from (wasm.js): the chapter's, unless the element names its own. */
  static wasm = chapterWasm;
  /** The attributes the wasm figure is made from: a change makes a new one (w15.1: scene, seed). */
  static madeFrom = [];
  /** The element's own CSS, after the shared rules. */
  static style = '';
  /** The canvas's aria-label: what it shows, and how to operate it from the keyboard. */
  static label = '';

  /** The wasm figure (guarded), or null before the start, after a stop or after removal. */
  figure = null;
  /** The element's DOM: `canvas`, `hint`, `controls`, `status`, `stage`, `fallback`, and its own. */
  ui = {};
  /** The last refusal, shown in the status line until an action succeeds. */
  error = null;
  /** What the pointer names now (input.js), so a move within one thing changes nothing. */
  hovered = null;

  #memory = null;
  #size = null; // CanvasSize of the canvas
  #frame = 0; // pending requestAnimationFrame id
  #booting = false;
  #hadTurn = false;
  /** Why the figure could not be made, while it waits for a valid attribute. */
  #refused = null;
  /** A paced animation: { step, pace, last, button, text }. */
  #run = null;
  /** The theme name last handed to the wasm figure (accepted or not), and the stop of the theme watch. */
  #theme = new ThemeFollower(this, () => Boolean(this.figure), (name) => this.guard(() => {
    this.applyTheme(name);
    this.invalidate();
  }));

  // ---- What an element declares (defaults for the optional ones) ----

  /** Fills `this.ui` (hint, controls, …); returns the parts between the stage and the status line. */
  build() { throw new Error(`${this.localName}: build() missing`); }
  /** Adds the event listeners, once, after build(). */
  wire() {}
  /** A new wasm figure (unguarded), from the `madeFrom` attributes; throws a refusal. */
  create() { throw new Error(`${this.localName}: create() missing`); }
  /** Applies one attribute (not one of `madeFrom`); `value` is null when it was removed. */
  apply(_name, _value) {}
  /** Controls and readouts show `this.figure`. */
  sync() {}
  /** The status line's text (the error line goes before it). */
  statusText() { return ''; }
  /** After the first frame; a promise it returns holds the next figure's turn until it settles. */
  started() { return null; }
  /** Puts one frame of `size` into the canvas. */
  paint({ w, h: hh, dpr }) {
    paint(this.ui.canvas, this.figure, this.#memory, w, hh, dpr);
  }
  /** Stops every animation; an element with its own extends it. */
  stop() {
    const run = this.#run;
    if (!run) return;
    this.#run = null;
    run.button.textContent = run.text;
    run.button.removeAttribute('aria-label');
  }
  /** On removal, after stop(): anything else the element holds (w15.1's file worker). */
  teardown() {}
  /** The hint line names `text` (null: the how-to). */
  hint(_text) {}
  /** Hands the theme's name to the wasm figure (throws a refusal); w15.1 also tells its file worker. */
  applyTheme(name) {
    this.figure.set_theme(name);
  }

  // ---- The lifecycle ----

  connectedCallback() {
    if (!this.shadowRoot) {
      const root = this.attachShadow({ mode: 'open' });
      root.append(h('style', { text: SHARED_STYLE + this.constructor.style }), this.#shell());
    }
    this.#theme.connect();
    if (!this.figure) this.#start();
  }

  disconnectedCallback() {
    // Moved elements reconnect in the same task; only free a removed one.
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.stop();
      this.teardown();
      this.#theme.disconnect();
      this.#size?.disconnect();
      this.#size = null;
      this.figure?.free();
      this.figure = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (this.#booting) return; // the start under way reads every attribute when it gets there
    if (!this.figure) {
      if (this.#refused !== null) this.#start();
      return;
    }
    if (this.constructor.madeFrom.includes(name)) this.#remake();
    else this.guard(() => { this.apply(name, value); this.invalidate(); });
  }

  /** The stage (canvas and fallback), the element's parts, the status line. */
  #shell() {
    const ui = this.ui;
    ui.status = h('p', { class: 'status' });
    // The figure's one live region: a summary after each settled change.
    ui.announce = h('p', { class: 'announce', role: 'status', 'aria-live': 'polite', 'data-testid': 'announce' });
    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    ui.canvas = h('canvas', { tabindex: '0', role: 'img', 'aria-label': this.constructor.label });
    const parts = this.build();
    ui.stage = h('div', { class: 'stage' }, ui.canvas, ui.fallback);
    this.wire();
    return h('div', { class: 'figure' }, ui.stage, ...parts, ui.status, ui.announce);
  }

  /**
   * The start: the wasm and the figure's turn (startup.js; a figure that had
   * its turn does not queue again), nothing if the element was removed
   * meanwhile, then the figure is made and its first frame drawn. A second
   * call while one is under way (the element was moved) leaves that start
   * to carry on.
   */
  async #start() {
    if (this.#booting) return;
    this.#booting = true;
    let done = () => {};
    let after = null;
    try {
      let exports;
      try {
        if (this.#hadTurn) exports = await this.constructor.wasm.load();
        else ({ exports, done } = await startFigure(this));
        this.#hadTurn = true;
      } catch (e) {
        this.#cannotStart(e);
        return;
      }
      if (!this.isConnected) return; // removed while it waited
      this.#memory = exports.memory;
      // Measured before anything here changes the page, so no layout is forced.
      this.#size ??= new CanvasSize(this.ui.canvas, () => this.invalidate());
      after = this.#make();
    } finally {
      this.#booting = false;
      if (typeof after?.then === 'function') after.then(done, done);
      else done();
    }
  }

  /** Makes the wasm figure and starts it; a refusal makes it wait. Returns started()'s promise, if any. */
  #make() {
    let made;
    try {
      made = this.create();
    } catch (e) {
      if (wasmFailure(e) !== null) this.#cannotStart(e);
      else this.#wait(messageOf(e));
      return null;
    }
    this.#refused = null;
    this.figure = guarded(made, this.ui.status, () => { this.figure = null; });
    return this.#begin();
  }

  /** A new value of a `madeFrom` attribute: a new wasm figure, or the old one kept if it is refused. */
  #remake() {
    let made;
    try {
      made = this.create();
    } catch (e) {
      this.error = messageOf(e);
      this.refresh();
      return;
    }
    this.stop();
    this.figure.free();
    this.figure = guarded(made, this.ui.status, () => { this.figure = null; });
    this.#begin();
  }

  /**
   * The other attributes, one at a time (a refused one is named, the rest
   * apply), live controls, the DOM and the first frame, drawn now.
   */
  #begin() {
    const refused = [];
    const { observedAttributes, madeFrom } = this.constructor;
    for (const name of observedAttributes) {
      if (madeFrom.includes(name) || !this.hasAttribute(name)) continue;
      try {
        this.apply(name, this.getAttribute(name));
      } catch (e) {
        refused.push(messageOf(e));
      }
    }
    try {
      this.applyTheme(this.#theme.take());
    } catch (e) {
      refused.push(messageOf(e));
    }
    this.error = refused.length ? refused.join(' · ') : null;
    this.ui.controls.disabled = false;
    this.refresh();
    if (this.#frame) cancelAnimationFrame(this.#frame);
    this.#draw(performance.now());
    return this.started();
  }

  /** The wasm did not load, or making the figure trapped: the figure cannot start. */
  #cannotStart(e) {
    this.ui.status.replaceChildren(h('span', { class: 'error', text: `This figure could not start: ${messageOf(e)}` }));
    console.error(e);
  }

  /** The figure could not be made from its attributes: it waits for valid ones. */
  #wait(message) {
    this.#refused = message;
    const ui = this.ui;
    ui.controls.disabled = true;
    for (const el of this.shadowRoot.querySelectorAll('[role=status][data-value]')) {
      el.dataset.value = '';
      el.textContent = '—';
    }
    const { madeFrom } = this.constructor;
    const awaited = madeFrom.length ? `a valid ${madeFrom.join(' or ')} attribute` : 'valid attributes';
    ui.status.replaceChildren(h('span', { class: 'error', text: `This figure could not start: ${message}` }),
      ` · waiting for ${awaited}`);
  }

  // ---- What the elements call ----

  /**
   * Runs an action on the figure (`action(this.figure)`): a refusal is
   * shown and the figure carries on; the DOM follows at once, whatever
   * happened (see the rules above). `own`: the figure's own work, not the
   * reader's (w15.1's deferred row), which leaves a shown refusal shown.
   */
  guard(action, { own = false } = {}) {
    if (!this.figure) return;
    try {
      action(this.figure);
      if (!own) this.error = null;
    } catch (e) {
      this.error = messageOf(e);
      this.invalidate();
    }
    this.refresh();
  }

  /** The controls, readouts and status line show the figure's state (and the error line, if any). */
  refresh() {
    if (!this.figure) return;
    this.sync();
    const text = this.statusText();
    const status = this.ui.status;
    if (this.error) status.replaceChildren(h('span', { class: 'error', text: this.error }), ` · ${text}`);
    else setText(status, text);
    announceSoon(this, () => this.figure && this.constructor.announced);
  }

  /** The test ids of the readouts a settled change announces (the figure's first three by default: announce.js). */
  static announced = [];

  /** A frame is drawn on the next animation frame (one, however many ask). */
  invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame((t) => this.#draw(t));
  }

  /** The canvas's backing size now, in device pixels (0 × 0 before the start). */
  backing() {
    return this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
  }

  /**
   * A paced animation (w15.1's run, w15.2's play): `step()` every `pace()`
   * ms, on animation frames, until it returns false or `stop()`; `button`
   * reads "Pause" meanwhile. Under prefers-reduced-motion, `finish()` at once.
   */
  runPaced({ button, label, step, pace, finish }) {
    if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
      finish();
      this.invalidate();
      return;
    }
    this.#run = { step, pace, last: performance.now(), button, text: button.textContent };
    button.textContent = 'Pause';
    button.setAttribute('aria-label', label);
    this.invalidate();
  }

  /** Whether a paced animation runs. */
  get running() {
    return this.#run !== null;
  }

  #draw(now) {
    this.#frame = 0;
    if (!this.figure) return;
    const size = this.backing();
    if (size.w < 1 || size.h < 1) return; // hidden: nothing to draw
    let moved = false;
    try {
      const run = this.#run;
      if (run && now - run.last >= run.pace()) {
        run.last = now;
        moved = true;
        if (!run.step()) this.stop();
      }
      this.paint(size);
    } catch (e) {
      this.stop();
      this.error = messageOf(e);
      moved = true;
    }
    if (moved) this.refresh();
    if (this.#run) this.invalidate();
    this.#markReady();
  }

  /**
   * After the first frame, once: the no-JS fallback goes, `data-ready` is
   * set (not an observed attribute, so no attributeChangedCallback) and
   * `springs-ready` fires.
   */
  #markReady() {
    if (this.hasAttribute('data-ready')) return;
    this.ui.fallback.remove();
    this.setAttribute('data-ready', '');
    this.dispatchEvent(new CustomEvent('springs-ready', { bubbles: true }));
  }
}
