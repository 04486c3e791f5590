// w15.2 the Sparsity Scope: <springs-sparsity>.
//
//   <springs-sparsity preset="loop" ordering="landmarks-first"></springs-sparsity>
//
// Attributes: preset (loop | hub | apartment | chain), ordering (min-degree |
// chronological | poses-first | landmarks-first | amd | custom:<ids>), step
// (0…n: how far the elimination game is played). Rust owns the numbers, the
// sentences and the pixels; this file owns the DOM, the events and the play loop.

import { bootFigure, springs, STYLE, h, guarded, CanvasSize, paint, markReady } from './common.js';

const PRESETS = [
  ['loop', 'Loop graph'],
  ['hub', 'One landmark, seen by all'],
  ['apartment', 'The Apartment'],
  ['chain', 'Chain'],
];
const ORDERINGS = [
  ['min-degree', 'minimum degree'],
  ['chronological', 'chronological'],
  ['poses-first', 'poses first'],
  ['landmarks-first', 'landmarks first'],
  ['amd', 'AMD'],
  ['custom', 'custom (move variables)'],
];
/** The readouts: test id, tile name, getter of the raw value. */
const READOUTS = [
  ['nnz-omega', 'nnz(Ω)', 'nnz_omega'],
  ['nnz-l', 'nnz(L)', 'nnz_l'],
  ['density', 'L, % of dense', 'density'],
  ['fill', 'Fill edges', 'fill_edges'],
  ['flops', 'Flops', 'flops'],
  ['eliminated', 'Eliminated', 'step'],
  ['written', 'nnz(L) written', 'nnz_l_written'],
  ['fill-so-far', 'Fill so far', 'fill_so_far'],
];
/** Playing the whole game takes about this long, one step at least this. */
const PLAY_TOTAL_MS = 12_000;
const PLAY_MIN_STEP_MS = 140;
const PLAY_MAX_STEP_MS = 700;

const EXTRA_STYLE = `
.stage { aspect-ratio: 960 / 420; }
.readouts { display: grid; grid-template-columns: repeat(auto-fit, minmax(7.5em, 1fr));
  border-top: 1px solid var(--line); font-variant-numeric: tabular-nums; }
.readouts .tile { padding: 8px 10px; }
.readouts [role=status] { font-size: 18px; font-weight: 650; white-space: nowrap; }
.readouts .game [role=status] { font-size: 15px; font-weight: 500; color: #444; }
@media (max-width: 640px) { .stage { aspect-ratio: 420 / 640; } }
`;

export class SpringsSparsity extends HTMLElement {
  static observedAttributes = ['preset', 'ordering', 'step'];

  #sp = null; // the wasm Sparsity
  #memory = null;
  #ui = {};
  #size = null; // CanvasSize of the canvas
  #frame = 0;
  #playing = false;
  #lastStep = 0;
  #hovered = null;

  connectedCallback() {
    if (this.shadowRoot) {
      if (!this.#sp) this.#boot();
      return;
    }
    const root = this.attachShadow({ mode: 'open' });
    root.append(h('style', { text: STYLE + EXTRA_STYLE }), this.#build());
    this.#boot();
  }

  disconnectedCallback() {
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.#stop();
      this.#size?.disconnect();
      this.#size = null;
      this.#sp?.free();
      this.#sp = null;
    });
  }

  attributeChangedCallback(name, _old, value) {
    if (!this.#sp) return;
    this.#guard(() => {
      this.#stop();
      this.#applyAttribute(name, value);
    });
  }

  #boot() {
    return bootFigure(this, this.#ui.status, (exports) => {
      this.#memory = exports.memory;
      // Always start from a good preset, so a bad attribute is a message, not a dead figure.
      this.#sp = guarded(new springs.Sparsity('hub'), this.#ui.status, () => { this.#sp = null; });
    }, () => {
      this.#guard(() => {
        for (const name of ['preset', 'ordering', 'step']) {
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
    const sp = this.#sp;
    switch (name) {
      case 'preset': sp.set_preset(value); break;
      case 'ordering': sp.set_ordering(value); break;
      case 'step': sp.set_step(Number(value)); break;
    }
  }

  #build() {
    const ui = this.#ui;
    ui.canvas = h('canvas', {
      tabindex: '0',
      role: 'img',
      'aria-label': 'The factor graph, the block pattern of Ω and the pattern of its Cholesky factor L under the chosen ordering. Focus and use the arrow keys to pick a variable in elimination order; F moves it first, L moves it last.',
    });
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.#hint(null);

    const select = (id, options) => h('select', { 'data-testid': id, id },
      ...options.map(([v, t]) => h('option', { value: v, text: t })));
    ui.preset = select('preset', PRESETS);
    ui.ordering = select('ordering', ORDERINGS);
    const button = (id, text, cls) => h('button', { type: 'button', 'data-testid': id, class: cls, text });
    ui.back = button('back', '◀ Back');
    ui.step = button('step', 'Step ▶');
    ui.play = button('play', 'Play', 'primary');
    ui.reset = button('reset', 'Reset');
    ui.first = button('move-first', 'Move first');
    ui.last = button('move-last', 'Move last');
    ui.selected = h('output', { 'data-testid': 'selected', text: '—' });

    const controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      h('div', { class: 'group' }, h('label', { for: 'preset', text: 'Graph' }), ui.preset),
      h('div', { class: 'group' }, h('label', { for: 'ordering', text: 'Ordering' }), ui.ordering),
      h('div', { class: 'group' }, h('span', { text: 'Elimination game' }),
        h('div', { class: 'row' }, ui.back, ui.step, ui.play, ui.reset)),
      h('div', { class: 'group' }, h('span', { text: 'Selected variable' }),
        h('div', { class: 'row' }, ui.selected, ui.first, ui.last)),
    );

    ui.values = {};
    const tiles = h('div', { class: 'readouts', role: 'group', 'aria-label': 'Readouts' });
    for (const [id, name] of READOUTS) {
      const v = h('span', { role: 'status', 'data-testid': id, 'data-value': '', 'aria-label': name });
      ui.values[id] = v;
      const game = ['eliminated', 'written', 'fill-so-far'].includes(id);
      tiles.append(h('div', { class: game ? 'tile game' : 'tile' }, h('span', { class: 'tile-name', text: name }), v));
    }
    ui.status = h('p', { class: 'status', 'aria-live': 'polite' });

    this.#wire();
    ui.controls = controls;
    ui.fallback = h('div', { class: 'fallback', 'aria-hidden': 'true' }, h('slot'));
    return h('div', { class: 'figure' }, h('div', { class: 'stage' }, ui.canvas, ui.fallback), ui.hint, controls, tiles, ui.status);
  }

  #wire() {
    const ui = this.#ui;
    const act = (f) => () => this.#guard(() => { this.#stop(); f(this.#sp); });
    ui.preset.addEventListener('change', act((sp) => sp.set_preset(ui.preset.value)));
    ui.ordering.addEventListener('change', act((sp) => sp.set_ordering(ui.ordering.value)));
    ui.step.addEventListener('click', act((sp) => {
      if (sp.is_done) sp.reset();
      sp.step_forward();
    }));
    ui.back.addEventListener('click', act((sp) => sp.step_back()));
    ui.reset.addEventListener('click', act((sp) => sp.reset()));
    ui.first.addEventListener('click', act((sp) => sp.move_first()));
    ui.last.addEventListener('click', act((sp) => sp.move_last()));
    ui.play.addEventListener('click', () => this.#guard(() => {
      if (this.#playing) return this.#stop();
      const sp = this.#sp;
      if (sp.is_done) sp.reset();
      if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
        sp.set_step(sp.steps);
        return;
      }
      this.#playing = true;
      this.#lastStep = performance.now();
      ui.play.textContent = 'Pause';
      ui.play.setAttribute('aria-label', 'Pause the game');
    }));

    const c = ui.canvas;
    c.addEventListener('pointermove', (e) => {
      if (!this.#sp) return;
      const named = this.#sp.hover(e.offsetX, e.offsetY) ?? null;
      if (named === this.#hovered) return;
      this.#hovered = named;
      this.#hint(named);
      this.#invalidate();
    });
    c.addEventListener('pointerleave', () => {
      if (!this.#sp) return;
      this.#hovered = null;
      this.#sp.clear_hover();
      this.#hint(null);
      this.#invalidate();
    });
    c.addEventListener('click', (e) => this.#guard(() => {
      const named = this.#sp.click(e.offsetX, e.offsetY);
      if (named) this.#hint(named, 'Selected: ');
    }));
    c.addEventListener('keydown', (e) => {
      if (!this.#sp) return;
      const moves = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1, PageDown: 10, PageUp: -10 };
      const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
      if (key in moves) {
        this.#hint(this.#sp.focus_variable(moves[key]), 'Selected: ');
      } else if (key === 'f' || key === 'l') {
        this.#guard(() => {
          this.#stop();
          if (this.#sp.selected === undefined) this.#sp.focus_variable(1);
          if (key === 'f') this.#sp.move_first(); else this.#sp.move_last();
          this.#hint(`${this.#sp.selected_name} moved ${key === 'f' ? 'first' : 'last'}: ${this.#sp.status()}`, 'Custom order: ');
        });
      } else if (key === 'Escape') {
        this.#sp.clear_selection();
        this.#hint(null);
      } else {
        return;
      }
      e.preventDefault();
      this.#hovered = null;
      this.#syncControls();
      this.#invalidate();
    });
  }

  /** Runs `f`; a refused input shows its message (the figure keeps working). */
  #guard(f) {
    if (!this.#sp) return;
    try {
      f();
      this.#ui.error = null;
    } catch (e) {
      this.#ui.error = e.message ?? String(e);
    }
    this.#syncControls();
    this.#invalidate();
  }

  #stop() {
    if (!this.#playing) return;
    this.#playing = false;
    this.#ui.play.textContent = 'Play';
    this.#ui.play.removeAttribute('aria-label');
  }

  #hint(text, label = '') {
    const hint = this.#ui.hint;
    if (text) {
      hint.replaceChildren(...(label ? [h('b', { text: label })] : []), text);
    } else {
      hint.textContent = 'Hover a block of Ω or L to see what made it. Click a variable (or focus the figure and use the arrow keys) to select it; F or “Move first” eliminates it first, L or “Move last” last.';
    }
  }

  /** Controls and readouts show the facade's state. */
  #syncControls() {
    const ui = this.#ui;
    const sp = this.#sp;
    if (!sp) return;
    ui.preset.value = sp.preset;
    ui.ordering.value = sp.ordering;
    ui.back.disabled = sp.step === 0;
    const name = sp.selected_name;
    ui.selected.textContent = name ?? '—';
    ui.first.disabled = name === undefined;
    ui.last.disabled = name === undefined;
    for (const [id, , getter] of READOUTS) {
      const el = ui.values[id];
      el.dataset.value = String(sp[getter]);
      const text = sp.readout_text(id) ?? '—';
      if (el.textContent !== text) el.textContent = text;
    }
    const status = sp.status();
    if (ui.error) {
      ui.status.replaceChildren(h('span', { class: 'error', text: ui.error }), ` · ${status}`);
    } else if (ui.status.textContent !== status) {
      ui.status.textContent = status;
    }
  }

  #invalidate() {
    if (!this.#frame) this.#frame = requestAnimationFrame((t) => this.#draw(t));
  }

  #playPace() {
    const steps = Math.max(1, this.#sp.steps);
    return Math.min(PLAY_MAX_STEP_MS, Math.max(PLAY_MIN_STEP_MS, PLAY_TOTAL_MS / steps));
  }

  #draw(now) {
    this.#frame = 0;
    const sp = this.#sp;
    if (!sp) return;
    const { w, h: hh, dpr } = this.#size?.backing() ?? { w: 0, h: 0, dpr: 1 };
    if (w < 1 || hh < 1) return;
    try {
      if (this.#playing && now - this.#lastStep >= this.#playPace()) {
        this.#lastStep = now;
        if (!sp.step_forward() || sp.is_done) this.#stop();
        this.#syncControls();
      }
      paint(this.#ui.canvas, sp, this.#memory, w, hh, dpr);
    } catch (e) {
      this.#stop();
      this.#ui.error = e.message ?? String(e);
      this.#syncControls();
    }
    if (this.#playing) this.#invalidate();
    markReady(this, this.#ui.fallback);
  }
}
