// seed="random" on <springs-smoother> (issue 19, item 3), in headless
// Chromium: the figure draws a seed from getrandom, shows it in its status
// line, writes it into its `seed` attribute, and a second figure given that
// seed shows the same world.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openFigures } from './launch.mjs';

let page;
let close;

before(async () => {
  ({ page, close } = await openFigures());
});

after(async () => {
  await close?.();
});

/** Adds a smoother with `seed`, waits for its first readouts, returns what it shows. */
async function smootherWith(id, seed) {
  await page.evaluate(([id, seed]) => {
    const el = document.createElement('springs-smoother');
    el.id = id;
    el.setAttribute('seed', seed);
    document.querySelector('main').prepend(el); // on screen: its turn comes next
  }, [id, seed]);
  await page.waitForFunction((id) => {
    const el = document.getElementById(id);
    return /^\d+$/.test(el.getAttribute('seed') ?? '') &&
      el.shadowRoot?.querySelector('[data-testid="rmse"]')?.dataset.value;
  }, id, { timeout: 30_000 });
  return page.evaluate((id) => {
    const el = document.getElementById(id);
    const readout = (t) => el.shadowRoot.querySelector(`[data-testid="${t}"]`).dataset.value;
    return {
      seed: el.getAttribute('seed'),
      status: el.shadowRoot.querySelector('.status').textContent,
      rmse: readout('rmse'),
      cost: readout('cost'),
    };
  }, id);
}

test('seed="random" draws a seed, shows it, reflects it, and the seed makes the world again', async () => {
  const drawn = await smootherWith('drawn', 'random');
  const seed = Number(drawn.seed);
  assert.ok(Number.isInteger(seed) && seed >= 0 && seed < 2 ** 32, `seed ${drawn.seed}`);
  assert.ok(drawn.status.includes(`seed ${drawn.seed} (drawn)`), drawn.status);
  const twin = await smootherWith('twin', drawn.seed);
  assert.equal(twin.seed, drawn.seed);
  assert.ok(!twin.status.includes('(drawn)'), twin.status);
  assert.equal(twin.rmse, drawn.rmse);
  assert.equal(twin.cost, drawn.cost);
});
