// Loads the built package (web/pkg, from scripts/build-wasm.sh) in Node and
// drives w15.1 through the same API the page uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const { Smoother, memory } = await load('springs_wasm');

test('constructs the book scene, solved from dead reckoning', () => {
  const s = new Smoother('apartment', 42);
  assert.ok(s.is_done);
  assert.ok(s.iterations > 0, `iterations ${s.iterations}`);
  assert.ok(s.rmse > 0 && s.rmse < 1, `rmse ${s.rmse}`);
  assert.ok(s.landmark_rmse > 0 && Number.isFinite(s.drift) && s.cost > 0);
  assert.equal(s.false_weight, undefined);
  assert.equal(s.false_sigma, undefined);
  assert.match(s.status(), /^converged/);
  s.free();
});

test('inject, then a redescending kernel, then back', () => {
  const s = new Smoother('apartment', 42);
  const clean = s.rmse;
  s.set_inject(true);
  assert.equal(s.inject, true);
  const l2 = s.rmse;
  assert.ok(l2 > clean, `clean ${clean}, injected ${l2}`);
  assert.equal(s.false_weight, 1);
  assert.ok(s.false_sigma > 1);
  s.set_kernel('gm');
  assert.ok(Math.abs(s.rmse - clean) < Math.abs(l2 - clean), `gm ${s.rmse}`);
  assert.ok(s.false_weight < 0.01, `weight ${s.false_weight}`);
  assert.match(s.worst(), /false loop closure/);
  s.set_inject(false);
  assert.equal(s.false_sigma, undefined);
  s.free();
});

test('reset and step replay the solve one trial at a time', () => {
  const s = new Smoother('apartment', 42);
  const [end, trials] = [s.rmse, s.iterations];
  s.reset();
  assert.equal(s.iterations, 0);
  assert.ok(!s.is_done);
  let n = 0;
  while (s.step()) n += 1;
  assert.equal(n, trials);
  assert.equal(s.rmse, end);
  s.set_init('bad');
  assert.equal(s.init, 'bad');
  assert.equal(s.rmse, s.bad_rmse);
  s.free();
});

test('bad input throws with a message that says what was expected', () => {
  const s = new Smoother('apartment', 42);
  assert.throws(() => s.set_lie(12), { message: 'lie must be between 0 and 5 m, got 12' });
  assert.throws(() => s.set_lie(NaN), /lie must be between 0 and 5 m/);
  assert.throws(() => s.set_kernel('tukey'), /kernel must be one of l2, huber, cauchy, gm, dcs, gnc-gm, got 'tukey'/);
  assert.throws(() => s.set_kernel_param(0), /kernel parameter must be between/);
  assert.throws(() => s.set_init('good'), /init must be 'odometry' or 'bad'/);
  assert.throws(() => s.render(0, 10, 1), /canvas must be between 1 and/);
  assert.throws(() => new Smoother('office', 42), /unknown scene 'office'/);
  assert.throws(() => new Smoother('apartment', 1.5), /seed must be a whole number/);
  // Still usable after every refusal.
  assert.equal(s.lie, 1.6);
  s.set_lie(2.5);
  assert.equal(s.lie, 2.5);
  s.free();
});

test('renders straight RGBA into wasm memory, and names springs', () => {
  const s = new Smoother('apartment', 42);
  s.set_inject(true);
  s.render(440, 250, 1);
  assert.equal(s.pixels_len(), 440 * 250 * 4);
  const px = new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len());
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) {
    assert.equal(px[i + 3], 255, 'the figure is opaque');
    if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ink += 1;
  }
  assert.ok(ink > 1000, `only ${ink} inked pixels`);
  const name = s.focus_spring(1);
  assert.match(name, /^false loop closure x.+: e = [\d.]+σ$/);
  assert.ok(s.focus_spring(1));
  assert.equal(s.hover(-5, -5), undefined);
  s.clear_focus();
  s.render(880, 500, 2); // memory may grow: take a fresh view
  assert.equal(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()).length, 880 * 500 * 4);
  s.free();
});

test('the robustness ladder: dcs and gnc-gm bring the false closure back, gnc-gm replays stage by stage', () => {
  const s = new Smoother('apartment', 42);
  s.set_inject(true);
  const l2 = s.rmse;
  for (const kernel of ['dcs', 'gnc-gm']) {
    s.set_kernel(kernel);
    assert.equal(s.kernel, kernel);
    // Each against its own clean map (the kernel is on every factor).
    // Measured (m, clean / with the lie): DCS 0.137 / 0.137, GNC-GM 0.186 / 0.186.
    s.set_inject(false);
    const clean = s.rmse;
    s.set_inject(true);
    assert.ok(Math.abs(s.rmse - clean) <= 0.1 * clean, `${kernel}: rmse ${s.rmse} vs clean ${clean}`);
    assert.ok(Math.abs(s.bad_rmse - clean) <= 0.1 * clean, `${kernel} from the bad start: ${s.bad_rmse}`);
    assert.ok(s.false_weight < 1e-4, `${kernel}: weight ${s.false_weight}`);
    assert.ok(s.is_done);
  }
  const [end, trials] = [s.rmse, s.iterations];
  s.reset();
  assert.equal(s.iterations, 0);
  assert.match(s.status(), /before GNC's least-squares stage/);
  assert.ok(s.step());
  // Stage 0 is least squares: the false closure pulls at full weight.
  assert.ok(Math.abs(s.rmse - l2) < 1e-6, `least-squares stage ${s.rmse} vs L2 ${l2}`);
  assert.equal(s.false_weight, 1);
  let stages = 1;
  while (s.step()) stages += 1;
  assert.ok(stages > 3, `${stages} stages`);
  assert.match(s.status(), new RegExp(`^GNC converged: .*after ${stages} stages and ${trials} LM trials$`));
  assert.equal(s.rmse, end);
  assert.equal(s.iterations, trials);
  assert.throws(() => s.set_kernel('gnc-tls'), /kernel must be one of/);
  s.free();
});
