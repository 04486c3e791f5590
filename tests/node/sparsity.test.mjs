// Loads the built package (web/pkg, from scripts/build-wasm.sh) in Node and
// drives w15.2 through the same API the page uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const { Sparsity, memory } = await load('springs_wasm');

const ORDERINGS = ['min-degree', 'chronological', 'poses-first', 'landmarks-first'];

test('hub: landmark first 351 / 20, last 216 / 5', () => {
  const s = new Sparsity('hub');
  assert.equal(s.preset, 'hub');
  assert.equal(s.ordering, 'min-degree');
  s.set_ordering('landmarks-first');
  assert.deepEqual([s.nnz_l, s.fill_edges, s.nnz_omega, s.density], [351, 20, 171, 1]);
  assert.equal(s.readout_text('density'), '100.0\u2009%');
  s.set_ordering('poses-first');
  assert.deepEqual([s.nnz_l, s.fill_edges], [216, 5]);
  s.free();
});

test('loop: landmarks-first beats chronological; apartment: the chapter\'s ranking', () => {
  const s = new Sparsity('loop');
  const at = (o) => { s.set_ordering(o); return { nnz: s.nnz_l, flops: s.flops }; };
  assert.ok(at('landmarks-first').nnz < at('chronological').nnz);
  s.set_preset('apartment');
  const r = Object.fromEntries(ORDERINGS.map((o) => [o, at(o)]));
  assert.ok(r['min-degree'].nnz < r.chronological.nnz, JSON.stringify(r));
  assert.equal(r.chronological.nnz, r['poses-first'].nnz);
  assert.ok(r['poses-first'].nnz < r['landmarks-first'].nnz);
  const flops = ORDERINGS.map((o) => r[o].flops);
  assert.ok(Math.max(...flops) >= 10 * Math.min(...flops), `flops ${flops}`);
  s.free();
});

test('the game, stepped to the end, writes exactly nnz(L)', () => {
  for (const preset of ['loop', 'hub', 'apartment', 'chain']) {
    const s = new Sparsity(preset);
    for (const o of ORDERINGS) {
      s.set_ordering(o);
      assert.ok(s.is_done, 'a new ordering shows the finished factor');
      s.reset();
      assert.deepEqual([s.step, s.nnz_l_written, s.fill_so_far], [0, 0, 0]);
      assert.match(s.status(), /^Nothing eliminated yet/);
      let steps = 0;
      while (s.step_forward()) steps += 1;
      assert.equal(steps, s.steps);
      assert.equal(s.nnz_l_written, s.nnz_l, `${preset} ${o}`);
      assert.equal(s.fill_so_far, s.fill_edges, `${preset} ${o}`);
      assert.ok(s.step_back());
      assert.ok(s.nnz_l_written < s.nnz_l);
    }
    s.free();
  }
});

test('custom: select a variable, move it first and last', () => {
  const s = new Sparsity('hub');
  assert.throws(() => s.move_first(), /no variable is selected/);
  s.select(8);
  assert.equal(s.selected_name, 'm₀');
  s.move_first();
  assert.equal(s.ordering, 'custom');
  assert.deepEqual([s.nnz_l, s.fill_edges], [351, 20]);
  s.move_last();
  assert.equal(s.nnz_l, 216);
  s.clear_selection();
  assert.equal(s.selected, undefined);
  assert.match(s.focus_variable(1), /step 1 of 9/);
  s.free();
});

test('bad input throws a message and leaves the figure as it was', () => {
  const s = new Sparsity('loop');
  const nnz = s.nnz_l;
  assert.throws(() => s.set_preset('metis'), /unknown preset "metis"; expected one of loop, hub, apartment, chain/);
  assert.throws(() => s.set_ordering('random'), /random/);
  assert.throws(() => s.select(30), /variable must be a whole number between 0 and 29, got 30/);
  assert.throws(() => s.select(-1), /variable must be/);
  assert.throws(() => s.set_step(0.5), /step must be/);
  assert.throws(() => s.set_step(99), /step must be between 0 and 30/);
  assert.throws(() => s.render(0, 10, 1), /canvas must be between 1 and/);
  assert.throws(() => new Sparsity('office'), /unknown preset "office"/);
  assert.deepEqual([s.preset, s.ordering, s.nnz_l], ['loop', 'min-degree', nnz]);
  s.free();
});

test('renders straight RGBA; hover and click name cells and variables', () => {
  const s = new Sparsity('hub');
  s.render(960, 420, 1);
  assert.equal(s.pixels_len(), 960 * 420 * 4);
  const px = new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len());
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) {
    assert.equal(px[i + 3], 255, 'the figure is opaque');
    if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ink += 1;
  }
  assert.ok(ink > 5000, `only ${ink} inked pixels`);
  const named = new Set();
  for (let y = 0; y < 420; y += 7) {
    for (let x = 0; x < 960; x += 7) {
      const t = s.hover(x, y);
      if (t) named.add(t.startsWith('Ω[') ? 'omega' : t.startsWith('L[') ? 'l' : 'variable');
    }
  }
  assert.deepEqual([...named].sort(), ['l', 'omega', 'variable']);
  assert.equal(s.hover(-5, -5), undefined);
  s.render(1920, 840, 2); // memory may grow: take a fresh view
  assert.equal(new Uint8ClampedArray(memory.buffer, s.pixels_ptr(), s.pixels_len()).length, 1920 * 840 * 4);
  s.free();
});
