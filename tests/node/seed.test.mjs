// seed="random" (issue 19, item 3): drawSeed is the one draw from the
// platform's randomness (getrandom → crypto.getRandomValues); a figure made
// from the drawn seed is made again, the same, from it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const { drawSeed, Smoother } = await load('springs_wasm');

test('drawSeed gives whole numbers in 0..2^32, not the same one each time', () => {
  const seeds = Array.from({ length: 8 }, () => drawSeed());
  for (const s of seeds) {
    assert.ok(Number.isInteger(s) && s >= 0 && s < 2 ** 32, `seed ${s}`);
  }
  // Eight equal draws from 2^32 values: once in 2^224 runs.
  assert.ok(new Set(seeds).size > 1, `seeds ${seeds}`);
});

test('a drawn seed makes the same Apartment again', () => {
  const seed = drawSeed();
  const a = new Smoother('apartment', seed);
  const b = new Smoother('apartment', seed);
  assert.equal(a.rmse, b.rmse);
  assert.equal(a.cost, b.cost);
  assert.equal(a.status(), b.status());
  a.free();
  b.free();
});
