// Issue 9, item 3: no panic across wasm. Loads the built package (web/pkg,
// from scripts/build-wasm.sh) and drives 10,000 seeded random UI operations
// across the four figures and a GraphFile: setters with values in range, out
// of range, NaN, ±Infinity, huge, negative and wrong strings; steps, runs,
// resets and back; hovers, presses and drags anywhere; renders at random and
// absurd sizes; toggles. Every call must succeed or throw a JS Error with a
// message — never a trap — and after every refusal the figure still renders.
// The wasm memory must stop growing after a warm-up (no leak).
//
//   SPRINGS_SEED=123 node --test tests/node/random-ops.test.mjs   (replay a seed)
//   SPRINGS_OPS=50000 …                                           (a longer run)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const springs = await load('springs_wasm');
const { memory } = springs;
const { Smoother, Sparsity, Orderings, Kernels } = springs;
// w15.1's worker's module (its own memory, watched too).
const files = await load('springs_files');
const filesMemory = files.memory;
const { GraphFile } = files;
/** Both modules' memory, bytes. */
const memoryBytes = () => memory.buffer.byteLength + filesMemory.buffer.byteLength;

const SEED = (process.env.SPRINGS_SEED ? Number(process.env.SPRINGS_SEED) : 20261215) >>> 0;
const OPS = Number(process.env.SPRINGS_OPS ?? 10_000);
const WARMUP = Math.min(2_000, Math.floor(OPS / 5));
const EVENTS = 200_000;

/** Panics reported by the hook (there must be none). */
const panics = [];
springs.on_panic((message) => panics.push(message));

/** mulberry32: small, seedable, good enough to pick operations. */
function prng(seed) {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const rand = prng(SEED);
const pick = (xs) => xs[Math.floor(rand() * xs.length)];
const uniform = (lo, hi) => lo + (hi - lo) * rand();
const int = (lo, hi) => Math.floor(uniform(lo, hi + 1));
const chance = (p) => rand() < p;

/** Numbers a reader (or a buggy page) could send a numeric setter. */
const ABSURD = [NaN, Infinity, -Infinity, 1e300, -1e300, 5e-324, -0, -1, -1e9, 2 ** 53, 2 ** 32, Number.MAX_VALUE];
/** A value for a setter whose range is [lo, hi]: in range half the time. */
function number(lo, hi, whole = false) {
  const r = rand();
  if (r < 0.5) return whole ? int(Math.ceil(lo), Math.floor(hi)) : uniform(lo, hi);
  if (r < 0.6) return pick([lo, hi]);
  if (r < 0.75) return chance(0.5) ? lo - uniform(1e-9, 10) : hi + uniform(1e-9, 10);
  if (r < 0.85) return uniform(lo, hi) + 0.5; // a fraction, or just past the end
  return pick(ABSURD);
}
/** What a `u32` parameter might be handed (wasm-bindgen wraps it modulo 2³²). */
function index(n) {
  return chance(0.7) ? int(0, n - 1) : pick([n, n + 1, -1, 2 ** 32 - 1, 2 ** 31, NaN, 1.5, 1e20, -Infinity]);
}
/** Strings: a valid name most of the time, else a wrong one. */
const WRONG = ['', ' ', 'HUB', 'nope', 'l2 ', 'custom:', 'custom:0,0,1', 'custom:-1', 'custom:1e99',
  'custom:99999999999999999999', 'synthetic:', 'synthetic:abc', 'synthetic:-5', 'synthetic:1e9',
  'synthetic:49', 'synthetic:5001', 'synthetic:120.5', '\u0000', 'ünïcødé 😀', 'x'.repeat(5000), 'kernel-gm'];
function name(valid) {
  if (chance(0.6)) return pick(valid);
  // null / undefined are refused by wasm-bindgen's glue with a TypeError before any wasm runs.
  return chance(0.95) ? pick(WRONG) : pick([null, undefined]);
}
/** A pointer position, CSS px: mostly on the canvas, sometimes far off it. */
function coordinate() {
  return chance(0.8) ? uniform(-20, 1000) : pick([-1e9, 1e9, NaN, Infinity, -Infinity, 1e300, -0]);
}
/** Render sizes: small valid ones (the budget), the edges, and absurd ones. */
const FRAME = { w: 160, h: 100 };
const MAX_W = 640;
const MAX_H = 420;
function size() {
  const r = rand();
  if (r < 0.7) return [int(1, MAX_W), int(1, MAX_H), pick([1, 2, 0.25, 8, 1.5, 3.7])];
  if (r < 0.8) return [pick([1, 4096]), 1, pick([1, 8])];
  return [pick([0, 1, 10000, 4097, -1, NaN, 2 ** 32 + 10, 100.5]), pick([0, 1, 10000, 50]), pick([1, NaN, 0, -2, Infinity, 8.01, 0.2])];
}

/** A render at a random size: refused, or exactly w × h pixels (never a wrapped size). */
function render(fig) {
  const [w, h, dpr] = size();
  fig.render(w, h, dpr);
  assert.equal(fig.pixels_len(), w * h * 4, `render(${w}, ${h}, ${dpr}) drew another size`);
}

const G2O = [
  'VERTEX_SE2 0 0 0 0',
  'VERTEX_SE2 1 1 0 0',
  'VERTEX_SE2 2 2 0 0.1',
  'VERTEX_SE2 3 2 1 1.6',
  'EDGE_SE2 0 1 1 0 0 100 0 0 100 0 400',
  'EDGE_SE2 1 2 1 0 0.1 100 0 0 100 0 400',
  'EDGE_SE2 2 3 0 1 1.5 100 0 0 100 0 400',
  'EDGE_SE2 3 0 -2 1.5 -1.6 100 0 0 100 0 400',
].join('\n');
/** A g2o file with one line broken the way a reader's file might be. */
function badG2o() {
  const lines = G2O.split('\n');
  const at = int(0, lines.length - 1);
  const fields = lines[at].split(' ');
  const f = int(1, fields.length - 1);
  fields[f] = pick(['nan', 'inf', '-inf', '1e300', '', 'x', '-1', '99', '0', '1e999', '0x10']);
  lines[at] = fields.join(' ');
  if (chance(0.2)) lines.push(pick(['EDGE_SE2 0 7 1 0 0 1 0 0 1 0 1', 'VERTEX_SE2 1 0 0 0', 'FIX 0', 'GARBAGE', 'EDGE_SE2 0 0 0 0 0 1 0 0 1 0 1']));
  return lines.join(chance(0.1) ? '\r\n' : '\n');
}

// Each figure: how to make one, and its operations with weights. A weight is
// how often the operation is picked relative to its figure's others; the ones
// that re-solve (w15.1's settings, w15.3's agreement) are rarer to keep the
// run under a minute on two cores.
const SMOOTHER_KERNELS = ['l2', 'huber', 'cauchy', 'gm', 'dcs', 'gnc-gm'];
const PRESETS = ['loop', 'hub', 'apartment', 'chain'];
const ORDERINGS = ['min-degree', 'chronological', 'poses-first', 'landmarks-first', 'amd', 'custom'];
const KERNELS = ['l2', 'huber', 'cauchy', 'gm', 'dcs', 'tls'];

const figures = {
  smoother: {
    make: () => new Smoother('apartment', 42),
    remake: () => new Smoother(name(['apartment']), chance(0.5) ? 42 : number(0, 2 ** 53 - 1, true)),
    ops: [
      [3, 'set_inject', (s) => s.set_inject(chance(0.5))],
      [6, 'set_lie', (s) => (chance(0.8) ? s.set_lie(pick([NaN, -1, 5.01, 1e300, Infinity, -Infinity])) : s.set_lie(number(0, 5)))],
      [5, 'set_kernel', (s) => (chance(0.8) ? s.set_kernel(pick(WRONG)) : s.set_kernel(name(SMOOTHER_KERNELS)))],
      [6, 'set_kernel_param', (s) => (chance(0.85) ? s.set_kernel_param(pick(ABSURD)) : s.set_kernel_param(number(0.1, 5)))],
      [4, 'set_init', (s) => (chance(0.7) ? s.set_init(pick(WRONG)) : s.set_init(name(['odometry', 'bad'])))],
      [5, 'set_ellipses', (s) => s.set_ellipses(chance(0.5))],
      [10, 'step', (s) => s.step()],
      [1, 'run_to_end', (s) => s.run_to_end()],
      [6, 'reset', (s) => s.reset()],
      [6, 'render', (s) => render(s)],
      [10, 'hover', (s) => s.hover(coordinate(), coordinate())],
      [8, 'focus_spring', (s) => s.focus_spring(chance(0.8) ? pick([1, -1, 10, -10]) : pick([2 ** 31 - 1, -(2 ** 31), 0, NaN, 1e20]))],
      [4, 'clear_focus', (s) => s.clear_focus()],
      [6, 'readouts', (s) => [s.rmse, s.landmark_rmse, s.drift, s.cost, s.iterations, s.false_weight, s.false_sigma,
        s.bad_rmse, s.bad_cost, s.bad_false_weight, s.inject, s.lie, s.kernel, s.kernel_param, s.init, s.ellipses,
        s.is_done, s.status(), s.worst()]],
    ],
  },
  sparsity: {
    make: () => new Sparsity('hub'),
    remake: () => new Sparsity(name(PRESETS)),
    ops: [
      [5, 'set_preset', (s) => s.set_preset(name(PRESETS))],
      [6, 'set_ordering', (s) => s.set_ordering(chance(0.15) ? `custom:${Array.from({ length: s.steps }, (_, i) => s.steps - 1 - i).join(',')}` : name(ORDERINGS))],
      [6, 'select', (s) => s.select(number(0, s.steps - 1, true))],
      [4, 'move_first', (s) => s.move_first()],
      [4, 'move_last', (s) => s.move_last()],
      [10, 'step_forward', (s) => s.step_forward()],
      [8, 'step_back', (s) => s.step_back()],
      [3, 'reset', (s) => s.reset()],
      [6, 'set_step', (s) => s.set_step(number(0, s.steps, true))],
      [6, 'render', (s) => render(s)],
      [10, 'hover', (s) => s.hover(coordinate(), coordinate())],
      [8, 'click', (s) => s.click(coordinate(), coordinate())],
      [6, 'focus_variable', (s) => s.focus_variable(chance(0.8) ? pick([1, -1]) : pick([2 ** 31 - 1, -(2 ** 31), 0, 1e20]))],
      [3, 'clear', (s) => (chance(0.5) ? s.clear_hover() : s.clear_selection())],
      [6, 'readouts', (s) => [s.nnz_omega, s.nnz_l, s.density, s.fill_edges, s.flops, s.nnz_l_written, s.fill_so_far,
        s.selected, s.selected_name, s.preset, s.title, s.ordering, s.step, s.steps, s.is_done, s.status(),
        s.readout_text(name(['nnz-omega', 'nnz-l', 'density', 'fill', 'flops', 'eliminated', 'written', 'fill-so-far']))]],
    ],
  },
  orderings: {
    make: () => new Orderings('hub'),
    remake: () => new Orderings(name(['loop', 'hub', 'apartment', 'chain', 'synthetic', 'synthetic:120'])),
    ops: [
      [4, 'set_preset', (o) => o.set_preset(name(['loop', 'hub', 'apartment', 'chain', 'synthetic', 'synthetic:60', 'synthetic:300']))],
      // In range, the sizes stay small (a 5,000-pose agreement takes a second).
      [5, 'set_size', (o) => o.set_size(chance(0.35) ? pick([50, 60, 120, 300, 500]) : pick([49, 5001, 100.5, ...ABSURD]))],
      [5, 'prepare', (o) => o.prepare(index(o.count))],
      [4, 'timing', (o) => [o.timing_repeats(index(o.count)), o.timing_batches(index(o.count))]],
      [6, 'factorize', (o) => o.factorize(index(o.count), chance(0.7) ? int(1, 3) : pick([0, 2001, -1, NaN, 2 ** 32 + 1]))],
      [5, 'record_time', (o) => o.record_time(index(o.count), number(0, 50), chance(0.8) ? int(1, 10) : pick([0, -1, NaN]))],
      [3, 'release', (o) => o.release(index(o.count))],
      [2, 'advance_agreement', (o) => o.advance_agreement()],
      [2, 'advance_series', (o) => o.advance_series()],
      [6, 'render', (o) => render(o)],
      [10, 'hover', (o) => o.hover(coordinate(), coordinate())],
      [6, 'focus_row', (o) => o.focus_row(chance(0.8) ? pick([1, -1]) : pick([2 ** 31 - 1, -(2 ** 31), 0, 1e20]))],
      [2, 'clear_focus', (o) => o.clear_focus()],
      [8, 'readouts', (o) => {
        const k = index(o.count);
        return [o.ordering_name(k), o.nnz_l(k), o.density(k), o.fill_edges(k), o.flops(k), o.ms(k), o.timeable(k),
          o.exponent(index(o.count)), o.max_diff, o.solved, o.series_complete, o.series_points, o.size, o.preset,
          o.title, o.generation, o.nnz_omega, o.status(), o.readout_text(name(['nnz-l', 'fill', 'flops', 'ms', 'max-diff']), k)];
      }],
    ],
  },
  kernels: {
    make: () => new Kernels(),
    remake: () => new Kernels(),
    ops: [
      [6, 'set_kernel', (k) => k.set_kernel(name(KERNELS), chance(0.5))],
      [6, 'set_param', (k) => k.set_param(number(0.1, 10))],
      [6, 'set_e', (k) => k.set_e(number(0, 40))],
      [6, 'set_outlier', (k) => k.set_outlier(number(2, 38))],
      [6, 'set_start', (k) => k.set_start(number(-6, 42))],
      [4, 'set_axis', (k) => k.set_axis(name(['linear', 'log']))],
      [6, 'nudge', (k) => k.nudge(name(['e', 'start', 'outlier']), number(-1000, 1000))],
      [6, 'gnc', (k) => (chance(0.7) ? k.gnc_step() : chance(0.5) ? k.gnc_finish() : k.gnc_off())],
      [6, 'render', (k) => render(k)],
      [8, 'press', (k) => k.press(coordinate(), coordinate())],
      [8, 'drag', (k) => k.drag(coordinate())],
      [3, 'release', (k) => k.release()],
      [8, 'hover', (k) => k.hover(coordinate(), coordinate())],
      [6, 'readouts', (k) => {
        const n = name(KERNELS);
        return [k.rho(n), k.influence(n), k.weight(n), k.minima(n), k.is_shown(n), k.describe(), k.estimate, k.param,
          k.e, k.outlier, k.start, k.axis, k.gnc_frame, k.gnc_frames, Kernels.format(pick([...ABSURD, 1.5, 1e-7])),
          Kernels.kernel_label(n)];
      }],
    ],
  },
  graphFile: {
    make: () => new GraphFile('square.g2o', G2O),
    remake: () => (chance(0.5) ? new GraphFile(name(['square.g2o', 'square.graph']), G2O) : new GraphFile('bad.g2o', badG2o())),
    ops: [
      [6, 'step', (g) => g.step()],
      [4, 'render', (g) => render(g)],
      [4, 'readouts', (g) => [g.progress, g.is_done, g.iterations, g.max_iterations, g.cost, g.initial_cost, g.poses,
        g.landmarks, g.factors, g.summary(), g.status(), g.notes()]],
    ],
  },
};

const live = {};
const tally = {}; // op → [calls, refusals]

/** A trap, a wasm-bindgen "dead object" error, or anything but an Error with a message. */
function assertClean(e, where) {
  assert.ok(!(e instanceof WebAssembly.RuntimeError), `${where}: trapped (${e?.message}); panics: ${panics.join(' | ')}`);
  assert.ok(e instanceof Error, `${where}: threw a non-Error ${String(e)}`);
  assert.ok(typeof e.message === 'string' && e.message.trim().length > 0, `${where}: an Error without a message`);
  assert.doesNotMatch(e.message, /unreachable|null pointer passed to rust|recursive use of an object|while it was borrowed/, where);
}

/** After a refusal the figure must still draw: a fresh small frame, every pixel there. */
function assertRenders(fig, where) {
  try {
    fig.render(FRAME.w, FRAME.h, 1);
  } catch (e) {
    assert.fail(`${where}: the figure no longer renders: ${e?.constructor?.name}: ${e?.message}`);
  }
  assert.equal(fig.pixels_len(), FRAME.w * FRAME.h * 4, `${where}: pixel count after the refusal`);
}

function once(i) {
  const key = pick(['smoother', 'sparsity', 'orderings', 'kernels', 'kernels', 'sparsity', 'orderings', 'graphFile']);
  const fig = figures[key];
  let op;
  let call;
  if (chance(0.004)) {
    op = 'remake';
    call = () => {
      const next = fig.remake();
      live[key].free();
      live[key] = next;
    };
  } else {
    const total = fig.ops.reduce((s, [w]) => s + w, 0);
    let r = rand() * total;
    const entry = fig.ops.find(([w]) => (r -= w) < 0) ?? fig.ops.at(-1);
    op = entry[1];
    call = () => entry[2](live[key]);
  }
  const where = `op ${i} (seed ${SEED}): ${key}.${op}`;
  const t = (tally[`${key}.${op}`] ??= [0, 0]);
  t[0] += 1;
  try {
    call();
  } catch (e) {
    if (e instanceof assert.AssertionError) throw e;
    t[1] += 1;
    assertClean(e, where);
    assertRenders(live[key], where);
  }
  assert.equal(panics.length, 0, `${where}: panicked: ${panics.join(' | ')}`);
}

test(`${OPS} random UI operations: refusals, never a trap; memory stops growing`, () => {
  console.log(`# seed ${SEED} (replay: SPRINGS_SEED=${SEED}), ${OPS} operations, warm-up ${WARMUP}`);
  for (const [key, fig] of Object.entries(figures)) live[key] = fig.make();

  // The heaviest valid states first, so warm-up holds the run's peak
  // allocations: the largest frames and the largest w15.3 problem.
  for (const fig of Object.values(live)) fig.render(MAX_W, MAX_H, 8);
  // A remade file lives beside the old one for a moment; in the files
  // module's own memory, nothing else's peak leaves room for it.
  const spare = figures.graphFile.make();
  spare.render(MAX_W, MAX_H, 8);
  spare.free();
  live.orderings.set_size(500); // the default size, and the largest the ops pick
  for (let k = 0; k < live.orderings.count; k++) live.orderings.prepare(k);
  while (live.orderings.advance_agreement());
  while (live.orderings.advance_series());
  live.orderings.set_preset('hub');

  const start = performance.now();
  let warm = 0;
  for (let i = 0; i < OPS; i++) {
    if (i === WARMUP) warm = memoryBytes();
    once(i);
  }
  const seconds = (performance.now() - start) / 1000;
  const end = memoryBytes();
  const calls = Object.values(tally).reduce((s, [c]) => s + c, 0);
  const refused = Object.values(tally).reduce((s, [, r]) => s + r, 0);
  console.log(`# ${calls} operations in ${seconds.toFixed(1)} s: ${(calls / seconds).toFixed(0)} ops/s, ${refused} refused with a message, 0 traps`);
  console.log(`# wasm memory: ${warm} bytes (${warm / 65536} pages) after ${WARMUP} ops, ${end} bytes (${end / 65536} pages) after ${OPS}`);
  assert.equal(calls, OPS);
  // Every figure, and every kind of operation, was exercised.
  for (const [key, fig] of Object.entries(figures)) {
    for (const [, op] of fig.ops) assert.ok(tally[`${key}.${op}`]?.[0] > 0, `${key}.${op} never ran`);
  }
  // wasm memory never shrinks, so "stops growing" is: equal after warm-up.
  assert.equal(end, warm, `wasm memory grew after warm-up: ${warm} → ${end} bytes`);
});

// The calls a page makes per pointer move and per frame, many times over:
// each returns a string, an option or a refusal (a JsError). The heap keeps
// ~25 MB free after the warm-up's peak, so this catches a leak of a few
// hundred bytes a call (checked: one 5 KB figure kept every 20 calls is caught).
test(`per-event calls leak nothing: ${EVENTS} hovers, readouts and refusals`, () => {
  const { smoother: sm, sparsity: sp, orderings: o, kernels: k, graphFile: g } = live;
  const calls = [
    () => sp.hover(uniform(0, 700), uniform(0, 400)), () => sp.readout_text('density'), () => sp.status(),
    () => o.hover(uniform(0, 700), uniform(0, 400)), () => o.readout_text('nnz-l', 1), () => o.status(),
    () => k.hover(uniform(0, 700), uniform(0, 400)), () => k.describe(), () => k.rho('cauchy'),
    () => sm.status(), () => sm.worst(), () => sm.focus_spring(1), () => g.summary(), () => g.status(),
    () => sm.set_lie(NaN), () => sp.set_ordering('metis'), () => o.prepare(9), () => k.set_param(50),
    () => k.render(10000, 1, 1), () => Kernels.format(uniform(-1e6, 1e6)),
  ];
  for (let i = 0; i < 2 * calls.length; i++) try { calls[i % calls.length](); } catch {} // warm
  const before = memoryBytes();
  let refused = 0;
  const start = performance.now();
  for (let i = 0; i < EVENTS; i++) {
    try {
      calls[i % calls.length]();
    } catch (e) {
      assertClean(e, `per-event call ${i % calls.length}`);
      refused += 1;
    }
  }
  const after = memoryBytes();
  console.log(`# ${EVENTS} per-event calls in ${((performance.now() - start) / 1000).toFixed(1)} s, ${refused} refused; wasm memory ${before} → ${after} bytes`);
  assert.ok(refused > 0, 'the refusals ran');
  assert.equal(after, before, 'wasm memory grew over per-event calls');
  for (const fig of Object.values(live)) fig.free();
});
