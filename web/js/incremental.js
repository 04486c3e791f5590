// Beyond the chapter: incremental smoothing on a Bayes tree, <springs-incremental>.
//
//   <springs-incremental speed="4"></springs-incremental>
//
// Rusty drives the Apartment one pose per tick; each tick is one iSAM2
// update, timed here with performance.now() (there is no clock in wasm32)
// beside a batch re-solve of the same graph, and both times are handed to
// the figure for its trace. Attribute: speed (poses per second, 1…30).
// Rust owns the numbers, the sentences and the pixels; this file owns the
// controls, the readouts and the pace (figure.js the rest).

import { SpringsFigure } from './figure.js';
import { incremental, incrementalWasm } from './wasm-incremental.js';
import { walkKeys, namePointed, onKeys } from './input.js';
import { h, setText, readout, group, caption, row, setHint } from './dom.js';

/** The readouts: test id, tile name, getter of the raw value. */
const READOUTS = [
  ['step', 'Step', 'step_index'],
  ['poses', 'Poses', 'poses'],
  ['reeliminated', 'Re-eliminated', 'reeliminated'],
  ['ms-step', 'Update', 'ms_step'],
  ['ms-batch', 'Batch re-solve', 'ms_batch'],
  ['cost', 'J', 'cost'],
];
const SPEEDS = [1, 2, 4, 8, 15, 30];
const DEFAULT_SPEED = 4;

const IDLE_HINT = 'Hover a box of the Bayes tree (or focus the figure and use the arrow keys) to name its variables. Space plays or pauses, S steps.';

const STYLE = `
.stage { aspect-ratio: 960 / 480; }
.readouts { display: grid; grid-template-columns: repeat(auto-fit, minmax(7.5em, 1fr));
  border-top: 1px solid var(--line); font-variant-numeric: tabular-nums; }
.readouts .tile { padding: 8px 10px; }
.readouts [role=status] { font-size: 18px; font-weight: 650; white-space: nowrap; }
@media (max-width: 640px) { .stage { aspect-ratio: 420 / 760; } }
`;

/** A whole speed from the list, or a refusal naming the list. */
function parseSpeed(value) {
  const v = Number(value);
  if (!SPEEDS.includes(v)) throw new Error(`speed must be one of ${SPEEDS.join(', ')} poses per second, got ${value}`);
  return v;
}

export class SpringsIncremental extends SpringsFigure {
  static observedAttributes = ['speed'];
  static wasm = incrementalWasm;
  static style = STYLE;
  static label = 'Rusty drives the Apartment one pose per step: the map so far, the Bayes tree with the cliques each step re-eliminates lit, and the time of each incremental update against a batch re-solve. Focus and use the arrow keys to name the cliques; Space plays or pauses, S steps.';
  static announced = ['step', 'reeliminated', 'ms-step'];

  speed = DEFAULT_SPEED;

  create() {
    return new incremental.Incremental();
  }

  apply(name, value) {
    if (name === 'speed') this.#setSpeed(value === null ? DEFAULT_SPEED : parseSpeed(value));
  }

  build() {
    const ui = this.ui;
    ui.hint = h('p', { class: 'hint', 'aria-live': 'polite' });
    this.hint(null);
    const button = (id, text, cls) => h('button', { type: 'button', 'data-testid': id, class: cls, text });
    ui.play = button('play', 'Play', 'primary');
    ui.step = button('advance', 'Step ▶');
    ui.reset = button('reset', 'Reset');
    ui.speed = h('select', { 'data-testid': 'speed', id: 'speed' },
      ...SPEEDS.map((s) => h('option', { value: String(s), text: `${s} / s` })));
    ui.controls = h('fieldset', { class: 'controls', disabled: true, 'aria-label': 'Controls' },
      group(caption('Drive'), row(ui.play, ui.step, ui.reset)),
      group('Poses per second', ui.speed),
    );
    ui.values = {};
    const tiles = h('div', { class: 'readouts', role: 'group', 'aria-label': 'Readouts' });
    for (const [id, name] of READOUTS) {
      ui.values[id] = readout(id, name);
      tiles.append(h('div', { class: 'tile' }, h('span', { class: 'tile-name', text: name }), ui.values[id]));
    }
    return [ui.hint, ui.controls, tiles];
  }

  wire() {
    const ui = this.ui;
    ui.play.addEventListener('click', () => this.#play());
    ui.step.addEventListener('click', () => this.guard(() => {
      this.stop();
      this.#tick();
      this.invalidate();
    }));
    ui.reset.addEventListener('click', () => this.guard((f) => {
      this.stop();
      f.reset();
      this.invalidate();
    }));
    ui.speed.addEventListener('change', () => this.guard(() => this.#setSpeed(parseSpeed(ui.speed.value))));
    namePointed(this, { hover: (f, x, y) => f.hover(x, y), leave: (f) => f.clear_hover() });
    const naming = (f, delta) => {
      this.hint(f.focus_clique(delta));
    };
    onKeys(this, {
      ...walkKeys(naming),
      ' ': () => this.#play(),
      s: () => this.guard(() => {
        this.stop();
        this.#tick();
      }),
      Escape: (f) => {
        f.clear_hover();
        this.hint(null);
      },
    });
  }

  #setSpeed(v) {
    this.speed = v;
    this.ui.speed.value = String(v);
  }

  /**
   * One pose: the update and a batch re-solve of the same graph, each timed
   * here, the times handed to the figure. False at the end of the drive.
   */
  #tick() {
    const f = this.figure;
    const t0 = performance.now();
    const more = f.step();
    const t1 = performance.now();
    if (!more) return false;
    f.solve_batch();
    const t2 = performance.now();
    f.record_times(t1 - t0, t2 - t1);
    return !f.is_done;
  }

  #play() {
    this.guard((f) => {
      if (this.running) return this.stop();
      if (f.is_done) f.reset();
      this.runPaced({
        button: this.ui.play,
        label: 'Pause the drive',
        step: () => this.#tick(),
        pace: () => 1000 / this.speed,
        finish: () => { while (this.#tick()); },
      });
    });
  }

  hint(text) {
    setHint(this.ui.hint, text, text ? 'Clique: ' : '', IDLE_HINT);
  }

  statusText() {
    return this.figure.status();
  }

  sync() {
    const ui = this.ui;
    const f = this.figure;
    ui.step.disabled = f.is_done;
    for (const [id, , getter] of READOUTS) {
      const el = ui.values[id];
      const v = f[getter];
      el.dataset.value = Number.isFinite(v) ? String(v) : '';
      setText(el, f.readout_text(id) ?? '—');
    }
  }
}
