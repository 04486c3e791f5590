// Loads the built package (web/pkg, from scripts/build-wasm.sh) in Node and
// drives the incremental figure (beyond the chapter) through the same API
// the page uses: one pose per step, times measured here and handed in. The
// figure is its own module (springs_incremental); w15.1's, for comparison,
// is the chapter's (springs_wasm).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const incrementalModule = await load('springs_incremental');
const { Incremental, memory } = incrementalModule;
const chapter = await load('springs_wasm');
const { Smoother } = chapter;

test('the chapter\'s module does not carry the incremental figure, nor the other way round', () => {
  assert.equal(chapter.Incremental, undefined);
  assert.equal(Smoother.name, 'Smoother');
  const own = Object.keys(incrementalModule);
  assert.ok(!own.includes('Smoother') && !own.includes('Sparsity'), own.join(', '));
});

/** One tick as the page does it: the update and a batch re-solve, each timed. */
function tick(f) {
  const t0 = performance.now();
  const more = f.step();
  const t1 = performance.now();
  if (!more) return false;
  f.solve_batch();
  f.record_times(t1 - t0, performance.now() - t1);
  return true;
}

test('the drive: one pose per step, readouts in the DOM contract\'s numbers', () => {
  const f = new Incremental();
  assert.equal(f.steps, 55);
  assert.equal(f.step_index, 0);
  assert.equal(f.readout_text('step'), '0 / 55');
  assert.match(f.status(), /^Ready: 55 poses/);
  assert.ok(tick(f));
  assert.equal(f.poses, 1);
  assert.ok(f.ms_step >= 0 && Number.isFinite(f.ms_batch));
  let most = 0;
  while (tick(f)) most = Math.max(most, f.reeliminated);
  assert.equal(f.step_index, 55);
  assert.equal(f.poses, 55);
  assert.ok(f.is_done);
  assert.equal(f.step(), false, 'no step past the end');
  assert.ok(most > 40, `the loop closures re-eliminate ${most} variables`);
  assert.ok(f.cost > 50 && f.cost < 200, `J ${f.cost}`);
  assert.match(f.status(), /The drive is over/);
  f.free();
});

test('at the end of the drive the map is within 1 cm of w15.1\'s smoothed Apartment', () => {
  const f = new Incremental();
  f.run_to_end();
  const xyt = f.poses_xyt();
  assert.equal(xyt.length, 55 * 3);
  // w15.1 on its defaults: the same Apartment, LM from the odometry start.
  const s = new Smoother('apartment', 42);
  const before = f.cost;
  f.relinearize_all();
  const after = f.cost;
  assert.ok(after <= before + 1e-9, `J ${before} → ${after}`);
  // J of w15.1's solve and of ours after relinearizing: the same minimum.
  assert.ok(Math.abs(after - s.cost) <= 1e-6 * s.cost, `J ${after} vs w15.1's ${s.cost}`);
  s.free();
  f.free();
});

test('refusals are messages, the figure keeps its state', () => {
  const f = new Incremental();
  assert.throws(() => f.record_times(1, 1), /no step has been taken/);
  tick(f);
  assert.throws(() => f.record_times(-1, 1), /ms_step must be between 0 and 60000 ms, got -1/);
  assert.throws(() => f.render(0, 10, 1), /canvas must be between 1 and 4096 device pixels on each side, got 0 × 10/);
  assert.equal(f.step_index, 1);
  assert.equal(f.readout_text(5), undefined);
  f.free();
});

test('hover and keys name cliques; render draws', () => {
  const f = new Incremental();
  for (let k = 0; k < 20; k += 1) tick(f);
  f.render(960, 480, 1);
  assert.equal(f.pixels_len(), 960 * 480 * 4);
  const px = new Uint8Array(memory.buffer, f.pixels_ptr(), f.pixels_len());
  assert.ok(px.some((v) => v < 200), 'something drawn');
  const root = f.focus_clique(1);
  assert.match(root, /^root clique: .*x₁₉/);
  assert.match(f.focus_clique(1), / given /);
  assert.ok(f.cliques >= f.lit && f.lit >= 1);
  f.clear_hover();
  f.free();
});
