// w15.2 the Sparsity Scope: <springs-sparsity>.
//
//   <springs-sparsity preset="loop" ordering="landmarks-first"></springs-sparsity>
//
// Attributes: preset (loop | hub | apartment | chain), ordering (min-degree |
// chronological | poses-first | landmarks-first | amd | custom:<ids>), step
// (0…n: how far the elimination game is played). Rust owns the numbers, the
// sentences and the pixels; this file owns the controls, the readouts and
// the play loop's pace (figure.js the rest).

import { SpringsFigure, springs } from './figure.js';
import { walkKeys, namePointed, onKeys } from './input.js';
import { h, setText, readout, select, group, caption, row, setHint } from './dom.js';
import { PRESETS } from './presets.js';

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
/** The tiles of the game in play (the others describe the whole factorization). */
const GAME = ['eliminated', 'written', 'fill-so-far'];
/** Playing the whole game takes about this long, one step at least this. */
const PLAY_TOTAL_MS = 12_000;
const PLAY_MIN_STEP_MS = 140;
const PLAY_MAX_STEP_MS = 700;

const IDLE_HINT = 'Hover a block of Ω or L to see what made it. Click a variable (or focus the figure and use the arrow keys) to select it; F or “Move first” eliminates it first, L or “Move last” last.';

const STYLE = `
.stage { aspect-ratio: 960 / 420; }
.readouts { display: grid; grid-template-columns: repeat(auto-fit, minmax(7.5em, 1fr));
  border-top: 1px solid var(--line); font-variant-numeric: tabular-nums; }
.readouts .tile { padding: 8px 10px; }
.readouts [role=status] { font-size: 18px; font-weight: 650; white-space: nowrap; }
.readouts .game [role=status] { font-size: 15px; font-weight: 500; color: var(--ink-soft); }
@media (max-width: 640px) { .stage { aspect-ratio: 420 / 640; } }
`;

export class SpringsSparsity extends SpringsFigure {
  static observedAttributes = ['preset', 'ordering', 'step'];
  static style = STYLE;
  static label = 'The factor graph, the block pattern of Ω and the pattern of its Cholesky factor L under the chosen ordering. Focus and use the arrow keys to pick a variable in elimination order; F moves it first, L moves it last.';

  /** Always from a good preset, so a bad attribute is a message, not a dead figure. */
  create() {
    return new springs.Sparsity('loop');
  }

  apply(name, value) {
    this.stop();
    if (value === null) return;
    const sp = this.figure;
    switch (name) {
      case 'preset': sp.set_preset(value); break;
      case 'ordering': sp.set_ordering(value); break;
      case 'step': sp.set_step(Number(value)); break;
    }
  }

  build() {
    const ui = this.ui;
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.hint(null);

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

    ui.controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      group('Graph', ui.preset),
      group('Ordering', ui.ordering),
      group(caption('Elimination game'), row(ui.back, ui.step, ui.play, ui.reset)),
      group(caption('Selected variable'), row(ui.selected, ui.first, ui.last)),
    );

    ui.values = {};
    const tiles = h('div', { class: 'readouts', role: 'group', 'aria-label': 'Readouts' });
    for (const [id, name] of READOUTS) {
      ui.values[id] = readout(id, name);
      tiles.append(h('div', { class: GAME.includes(id) ? 'tile game' : 'tile' },
        h('span', { class: 'tile-name', text: name }), ui.values[id]));
    }
    return [ui.hint, ui.controls, tiles];
  }

  wire() {
    const ui = this.ui;
    /** A control: any play stops, the change applies, the picture follows. */
    const act = (f) => () => this.guard((sp) => {
      this.stop();
      f(sp);
      this.invalidate();
    });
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
    ui.play.addEventListener('click', () => this.guard((sp) => {
      if (this.running) return this.stop();
      if (sp.is_done) sp.reset();
      this.runPaced({
        button: ui.play,
        label: 'Pause the game',
        step: () => this.figure.step_forward() && !this.figure.is_done,
        pace: () => this.#playPace(),
        finish: () => sp.set_step(sp.steps),
      });
    }));

    namePointed(this, { hover: (sp, x, y) => sp.hover(x, y), leave: (sp) => sp.clear_hover() });
    ui.canvas.addEventListener('click', (e) => this.guard((sp) => {
      const named = sp.click(e.offsetX, e.offsetY);
      if (named) this.hint(named, 'Selected: ');
      this.invalidate();
    }));
    /** A key's change of selection shows in the controls too. */
    const selecting = (f) => (...args) => {
      f(...args);
      this.refresh();
    };
    const move = (key) => this.guard((sp) => {
      this.stop();
      if (sp.selected === undefined) sp.focus_variable(1);
      if (key === 'f') sp.move_first(); else sp.move_last();
      this.hint(`${sp.selected_name} moved ${key === 'f' ? 'first' : 'last'}: ${sp.status()}`, 'Custom order: ');
    });
    onKeys(this, {
      ...walkKeys(selecting((sp, delta) => this.hint(sp.focus_variable(delta), 'Selected: '))),
      f: () => move('f'),
      l: () => move('l'),
      Escape: selecting((sp) => {
        sp.clear_selection();
        this.hint(null);
      }),
    });
  }

  hint(text, label = '') {
    setHint(this.ui.hint, text, label, IDLE_HINT);
  }

  /** One step of the game in play: the whole game takes about PLAY_TOTAL_MS. */
  #playPace() {
    const steps = Math.max(1, this.figure.steps);
    return Math.min(PLAY_MAX_STEP_MS, Math.max(PLAY_MIN_STEP_MS, PLAY_TOTAL_MS / steps));
  }

  statusText() {
    return this.figure.status();
  }

  /** Controls and readouts show the facade's state. */
  sync() {
    const ui = this.ui;
    const sp = this.figure;
    ui.preset.value = sp.preset;
    ui.ordering.value = sp.ordering;
    ui.back.disabled = sp.step === 0;
    const name = sp.selected_name;
    setText(ui.selected, name ?? '—');
    ui.first.disabled = name === undefined;
    ui.last.disabled = name === undefined;
    for (const [id, , getter] of READOUTS) {
      const el = ui.values[id];
      el.dataset.value = String(sp[getter]);
      setText(el, sp.readout_text(id) ?? '—');
    }
  }
}
