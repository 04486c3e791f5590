// The facade's string arguments from plain JavaScript (no TypeScript to stop
// a wrong type): a number, null, undefined or an object where a name is
// expected is refused with a message that names the argument, and the
// figure — and the wasm instance every figure shares — keeps working.
// wasm-bindgen's own `&str` glue would have trapped inside wasm instead
// ("memory access out of bounds").
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const springs = await load('springs_wasm');
const { Smoother, Sparsity, Orderings, Kernels } = springs;
// w15.1's worker's module: the reader's file.
const files = await load('springs_files');
const { GraphFile } = files;

const WRONG = [
  [5, 'the number 5'],
  [null, 'null'],
  [undefined, 'undefined'],
  [{}, 'an object'],
  [true, 'true'],
];

/** `call(value)` throws "<what> must be a string, got …" for every wrong value. */
function refusesNonStrings(what, call) {
  for (const [value, described] of WRONG) {
    assert.throws(() => call(value), { message: `${what} must be a string, got ${described}` }, `${what} ← ${String(value)}`);
  }
}

test('constructors name the argument they refuse', () => {
  refusesNonStrings('scene', (v) => new Smoother(v, 42));
  refusesNonStrings('scene', (v) => Smoother.deferred(v, 42));
  refusesNonStrings('preset', (v) => new Sparsity(v));
  refusesNonStrings('preset', (v) => new Orderings(v));
  refusesNonStrings('file name', (v) => new GraphFile(v, 'VERTEX_SE2 0 0 0 0\n'));
  refusesNonStrings('file text', (v) => new GraphFile('a.g2o', v));
});

test('setters refuse a non-string and keep the figure as it was', () => {
  const w = new Smoother('apartment', 42);
  const rmse = w.rmse;
  refusesNonStrings('kernel', (v) => w.set_kernel(v));
  refusesNonStrings('init', (v) => w.set_init(v));
  assert.equal(w.rmse, rmse);
  w.set_kernel('huber');
  assert.notEqual(w.rmse, undefined);

  const s = new Sparsity('hub');
  const before = s.nnz_l;
  refusesNonStrings('preset', (v) => s.set_preset(v));
  refusesNonStrings('ordering', (v) => s.set_ordering(v));
  assert.equal(s.nnz_l, before);
  s.set_ordering('landmarks-first');
  assert.equal(s.nnz_l, 351);

  const o = new Orderings('hub');
  refusesNonStrings('preset', (v) => o.set_preset(v));

  const k = new Kernels();
  refusesNonStrings('kernel', (v) => k.set_kernel(v, true));
  refusesNonStrings('kernel', (v) => k.rho(v));
  refusesNonStrings('kernel', (v) => Kernels.kernel_label(v));
  refusesNonStrings('axis', (v) => k.set_axis(v));
  refusesNonStrings('target', (v) => k.nudge(v, 1));
  assert.equal(Kernels.kernel_label('gm'), 'Geman–McClure');
});

test('a readout asked for by a non-string name is simply absent', () => {
  const s = new Sparsity('hub');
  assert.equal(s.readout_text(7), undefined);
  assert.equal(typeof s.readout_text('nnz-l'), 'string');
});
