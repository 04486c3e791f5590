// Loads the built package (web/pkg) in Node and drives w15.3 through the
// same API the page uses, timing with the same clock (performance.now()).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const { Orderings, memory } = await load('springs_wasm');

const ORDERINGS = ['min-degree', 'chronological', 'poses-first', 'landmarks-first'];
const rows = (o) => Object.fromEntries(ORDERINGS.map((name) => {
  const k = ORDERINGS.indexOf(name);
  return [name, { nnz: o.nnz_l(k), fill: o.fill_edges(k), flops: o.flops(k) }];
}));

test('the four orderings, in the chapter\'s order, with the hub\'s counts', () => {
  const o = new Orderings('hub');
  assert.equal(o.count, 4);
  assert.deepEqual(Array.from({ length: 4 }, (_, k) => o.ordering_name(k)), ORDERINGS);
  const r = rows(o);
  assert.deepEqual([r['landmarks-first'].nnz, r['landmarks-first'].fill], [351, 20]);
  assert.deepEqual([r['poses-first'].nnz, r['poses-first'].fill], [216, 5]);
  assert.equal(o.ordering_name(4), undefined);
  o.free();
});

test('apartment: min-degree < chronological = poses-first < landmarks-first, ≥ 10× flops', () => {
  const o = new Orderings('apartment');
  const r = rows(o);
  assert.ok(r['min-degree'].nnz < r.chronological.nnz, JSON.stringify(r));
  assert.equal(r.chronological.nnz, r['poses-first'].nnz);
  assert.ok(r['poses-first'].nnz < r['landmarks-first'].nnz);
  const flops = ORDERINGS.map((n) => r[n].flops);
  assert.ok(Math.max(...flops) >= 10 * Math.min(...flops), `flops ${flops}`);
  o.free();
});

test('timing: JavaScript\'s clock around Rust\'s factorizations', () => {
  const o = new Orderings('apartment');
  const plan = [];
  for (let k = 0; k < o.count; k++) {
    assert.equal(o.ms(k), undefined);
    assert.equal(o.prepare(k), true);
    const n = o.timing_repeats(k);
    assert.ok(n >= 1 && n <= 2000, `repeats ${n}`);
    o.factorize(k, n); // warm-up, as the page does
    plan.push({ k, n, batches: o.timing_batches(k) });
  }
  for (let b = 0; b < 5; b++) {
    for (const { k, n, batches } of plan) {
      if (b >= batches) continue;
      const t0 = performance.now();
      o.factorize(k, n);
      o.record_time(k, performance.now() - t0, n);
    }
  }
  for (let k = 0; k < o.count; k++) {
    o.release(k);
    assert.ok(o.ms(k) > 0 && o.ms(k) < 1000, `ms ${o.ms(k)}`);
    assert.match(o.readout_text('ms', k), /^[\d.]+\u2009(µs|ms)$/);
  }
  // The most flops should not be the fastest by far: a sanity check on the clock.
  const ms = ORDERINGS.map((_, k) => o.ms(k));
  console.log(`apartment, one numeric factorization (ms): ${ORDERINGS.map((n, k) => `${n} ${ms[k].toFixed(4)}`).join(', ')}`);
  assert.ok(ms[3] > ms[0], `landmarks-first ${ms[3]} ms vs min-degree ${ms[0]} ms`);
  assert.throws(() => o.factorize(0, 1), /ordering 0 is not prepared/);
  assert.throws(() => o.record_time(0, -1, 1), /elapsed time must be between 0 and/);
  assert.throws(() => o.prepare(4), /ordering index must be between 0 and 3, got 4/);
  o.free();
});

test('the solutions agree to machine precision', () => {
  for (const preset of ['hub', 'loop', 'apartment']) {
    const o = new Orderings(preset);
    assert.equal(o.max_diff, undefined);
    let solves = 0;
    while (o.advance_agreement()) solves += 1; // as the page does, one solve per task
    assert.equal(solves, 4);
    const stepped = o.max_diff;
    const d = o.compute_agreement();
    assert.equal(stepped, d);
    assert.equal(o.max_diff, d);
    assert.equal(o.solved, 4);
    assert.ok(d < 1e-9, `${preset}: ${d}`);
    o.free();
  }
});

test('the size control and the sweep', () => {
  const o = new Orderings('hub');
  const g = o.generation;
  o.set_size(200);
  assert.deepEqual([o.preset, o.size], ['synthetic', 200]);
  assert.notEqual(o.generation, g);
  assert.ok(o.nnz_l(0) < o.nnz_l(2), 'min-degree beats poses-first on a long loop');
  assert.throws(() => o.set_size(20), /size must be between 50 and 5000 poses, got 20/);
  assert.throws(() => o.set_size(120.5), /whole number/);
  assert.throws(() => o.set_preset('metis'), /unknown problem "metis"/);
  assert.equal(o.preset, 'synthetic');
  o.set_preset('synthetic:80');
  assert.equal(o.size, 80);
  assert.equal(o.exponent(0), undefined);
  let sizes = 0;
  while (o.advance_series()) sizes += 1;
  assert.equal(sizes, o.series_points);
  assert.ok(o.series_complete);
  const p = ORDERINGS.map((_, k) => o.exponent(k));
  console.log(`fitted nnz(L) exponents: ${ORDERINGS.map((n, k) => `${n} ${p[k].toFixed(2)}`).join(', ')}`);
  assert.ok(Math.abs(p[0] - 1) < 0.15, `min-degree ${p[0]}`);
  assert.ok(p[1] > 1.6, `chronological ${p[1]}`);
  o.free();
});

test('renders straight RGBA and reads rows out', () => {
  const o = new Orderings('hub');
  o.render(960, 420, 1);
  const px = new Uint8ClampedArray(memory.buffer, o.pixels_ptr(), o.pixels_len());
  assert.equal(px.length, 960 * 420 * 4);
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ink += 1;
  assert.ok(ink > 3000, `only ${ink} inked pixels`);
  assert.match(o.focus_row(1), /^min-degree: nnz\(L\) = 216/);
  assert.equal(o.hover(-1, -1), undefined);
  assert.throws(() => o.render(960, 0, 1), /canvas must be between/);
  o.free();
});
