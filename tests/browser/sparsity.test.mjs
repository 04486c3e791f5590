// w15.2 in headless Chromium, on the real page: the Sparsity Scope reaches
// data-ready, draws, honours its DOM contract, shows the chapter's numbers
// (hub 351 / 20 and 216 / 5, loop: landmarks first beats chronological,
// apartment's ranking), plays the elimination game to exactly nnz(L), and is
// driven by pointer and keyboard. Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, canvasStats, checkNarrow, openPage } from './launch.mjs';

const TAG = 'springs-sparsity';
const ORDERINGS = ['min-degree', 'chronological', 'poses-first', 'landmarks-first'];
let page;
let problems;
let close;

before(async () => {
  ({ page, problems, close } = await openPage());
  await page.waitForSelector(`${TAG}[data-ready]`, { timeout: 60_000 });
  await fig().scrollIntoViewIfNeeded();
});

after(async () => close?.());

const fig = () => page.locator(TAG);
const value = async (id) => Number(await fig().getByTestId(id).getAttribute('data-value'));
const status = async () => (await fig().locator('.status').textContent()) ?? '';
async function choose(preset, ordering) {
  if (preset) await fig().getByTestId('preset').selectOption(preset);
  if (ordering) await fig().getByTestId('ordering').selectOption(ordering);
}

test('w15.2 draws, crisp, with no console error', async () => {
  const [c] = await canvasStats(page, TAG);
  assert.ok(c.ink > 0.02 && c.colours > 20, `canvas blank: ${JSON.stringify(c)}`);
  assert.ok(Math.abs(c.w - 2 * c.cssW) <= 1 && Math.abs(c.h - 2 * c.cssH) <= 1, `not crisp: ${JSON.stringify(c)}`);
  for (const id of ['preset', 'ordering', 'step', 'back', 'play', 'reset']) {
    assert.equal(await fig().getByTestId(id).count(), 1, `control ${id}`);
  }
  for (const id of ['nnz-omega', 'nnz-l', 'density', 'fill', 'flops']) {
    const el = fig().getByTestId(id);
    assert.equal(await el.getAttribute('role'), 'status', id);
    assert.ok(Number.isFinite(Number(await el.getAttribute('data-value'))), id);
  }
  assert.deepEqual(
    await fig().getByTestId('preset').locator('option').evaluateAll((os) => os.map((o) => o.value)),
    ['loop', 'hub', 'apartment', 'chain'],
  );
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-2.png') });
  assert.deepEqual(problems, []);
});

test('w15.2 hub: landmarks first 351 and 20, poses first 216 and 5', async () => {
  await choose('hub', 'landmarks-first');
  assert.equal(await value('nnz-l'), 351);
  assert.equal(await value('fill'), 20);
  assert.equal(await value('density'), 1);
  assert.equal(await fig().getByTestId('nnz-l').textContent(), '351');
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-2-hub-landmarks-first.png') });
  await choose(null, 'poses-first');
  assert.equal(await value('nnz-l'), 216);
  assert.equal(await value('fill'), 5);
});

test('w15.2 loop: landmarks first beats chronological', async () => {
  await choose('loop', 'landmarks-first');
  const lf = await value('nnz-l');
  await choose(null, 'chronological');
  const ch = await value('nnz-l');
  assert.ok(lf < ch, `landmarks-first ${lf} vs chronological ${ch}`);
});

test('w15.2 apartment: min-degree < chronological = poses-first < landmarks-first, ≥ 10× flops', async () => {
  await choose('apartment');
  const r = {};
  for (const o of ORDERINGS) {
    await choose(null, o);
    r[o] = { nnz: await value('nnz-l'), flops: await value('flops') };
  }
  assert.ok(r['min-degree'].nnz < r.chronological.nnz, JSON.stringify(r));
  assert.equal(r.chronological.nnz, r['poses-first'].nnz);
  assert.ok(r['poses-first'].nnz < r['landmarks-first'].nnz, JSON.stringify(r));
  const flops = ORDERINGS.map((o) => r[o].flops);
  assert.ok(Math.max(...flops) >= 10 * Math.min(...flops), `flops ${flops}`);
});

test('w15.2 the game, stepped to the end, writes exactly the nnz(L) readout', async () => {
  await choose('loop', 'chronological');
  const nnz = await value('nnz-l');
  const fill = await value('fill');
  await fig().getByTestId('reset').click();
  assert.equal(await value('eliminated'), 0);
  assert.equal(await value('written'), 0);
  assert.ok(await fig().getByTestId('back').isDisabled());
  const step = fig().getByTestId('step');
  await step.focus();
  await page.keyboard.press('Enter'); // keyboard operable
  assert.equal(await value('eliminated'), 1);
  assert.match(await status(), /^Step 1 of 30: eliminated/);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-2-game-step1.png') });
  for (let k = 1; k < 30; k++) await step.click();
  assert.equal(await value('eliminated'), 30);
  assert.equal(await value('written'), nnz);
  assert.equal(await value('fill-so-far'), fill);
  assert.match(await status(), /^All 30 variables eliminated/);
  await fig().getByTestId('back').click();
  assert.equal(await value('eliminated'), 29);
  assert.ok((await value('written')) < nnz);
  assert.deepEqual(problems, []);
});

test('w15.2 play animates one step at a time, or jumps with reduced motion', async () => {
  await choose('hub', 'min-degree');
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await fig().getByTestId('reset').click();
  await fig().getByTestId('play').click();
  await page.waitForFunction(() => {
    const v = document.querySelector('springs-sparsity').shadowRoot.querySelector('[data-testid=eliminated]').dataset.value;
    return Number(v) >= 1;
  }, null, { timeout: 10_000 });
  const early = await value('eliminated');
  assert.ok(early < 9, `play jumped to ${early}`);
  await page.waitForFunction(
    () => document.querySelector('springs-sparsity').shadowRoot.querySelector('[data-testid=play]').textContent === 'Play',
    null,
    { timeout: 30_000 },
  );
  assert.equal(await value('eliminated'), 9);
  assert.equal(await value('written'), await value('nnz-l'));

  await page.emulateMedia({ reducedMotion: 'reduce' });
  await fig().getByTestId('reset').click();
  await fig().getByTestId('play').click();
  assert.equal(await value('eliminated'), 9);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
});

test('w15.2 custom order from the keyboard: the hub landmark first, then last', async () => {
  await choose('hub', 'poses-first');
  assert.equal(await value('nnz-l'), 216);
  const canvas = fig().locator('canvas');
  await canvas.focus();
  await page.keyboard.press('ArrowLeft'); // the last in elimination order: m₀
  assert.match(await fig().locator('.hint').textContent(), /m₀ \(landmark, 8 factors\)/);
  assert.equal(await fig().getByTestId('selected').textContent(), 'm₀');
  await page.keyboard.press('f');
  assert.equal(await fig().getByTestId('ordering').inputValue(), 'custom');
  assert.equal(await value('nnz-l'), 351);
  assert.equal(await value('fill'), 20);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-2-custom-first.png') });
  await fig().getByTestId('move-last').click(); // the buttons act on the same selection
  assert.equal(await value('nnz-l'), 216);
  await canvas.focus();
  await page.keyboard.press('Escape');
  assert.equal(await fig().getByTestId('selected').textContent(), '—');
  assert.ok(await fig().getByTestId('move-first').isDisabled());
});

test('w15.2 hovering a block names its factors; clicking a variable selects it', async () => {
  await choose('hub', 'landmarks-first');
  const box = await fig().locator('canvas').boundingBox();
  const seen = new Set();
  let variable = null;
  for (let y = 0.08; y < 0.85 && seen.size < 3; y += 0.03) {
    for (let x = 0.02; x < 0.98; x += 0.015) {
      await page.mouse.move(box.x + box.width * x, box.y + box.height * y);
      const hint = (await fig().locator('.hint').textContent()) ?? '';
      if (hint.startsWith('Ω[')) seen.add('omega');
      if (/^L\[.*fill, from eliminating m₀/.test(hint)) seen.add('fill');
      if (/^x\S+ \(pose/.test(hint)) { seen.add('variable'); variable ??= { x, y }; }
    }
  }
  assert.deepEqual([...seen].sort(), ['fill', 'omega', 'variable']);
  await page.mouse.click(box.x + box.width * variable.x, box.y + box.height * variable.y);
  assert.match(await fig().getByTestId('selected').textContent(), /^x/);
  assert.equal(await fig().getByTestId('move-first').isDisabled(), false);
  await page.mouse.move(0, 0);
  assert.match(await fig().locator('.hint').textContent(), /^Hover a block/);
  assert.deepEqual(problems, []);
});

test('w15.2 a bad attribute is refused with its message; the figure keeps working', async () => {
  await fig().evaluate((el) => el.setAttribute('preset', 'metis'));
  assert.match(await status(), /unknown preset "metis"; expected one of loop, hub, apartment, chain/);
  await fig().evaluate((el) => el.setAttribute('ordering', 'random'));
  assert.match(await status(), /random/);
  await choose('hub', 'landmarks-first');
  assert.doesNotMatch(await status(), /unknown/);
  assert.equal(await value('nnz-l'), 351);
  assert.deepEqual(problems, []);
});

test('w15.2 an embedded element with a bad preset shows the error, not a dead figure', async () => {
  await page.evaluate(() => {
    const el = document.createElement('springs-sparsity');
    el.id = 'embedded';
    el.setAttribute('preset', 'office');
    document.body.append(el);
  });
  await page.waitForSelector('#embedded[data-ready]', { timeout: 30_000 });
  const el = page.locator('#embedded');
  assert.match(await el.locator('.status').textContent(), /unknown preset "office"/);
  // It falls back to the loop graph, where the page's figure opens (exercise 4 starts there).
  assert.equal(await el.getByTestId('preset').inputValue(), 'loop');
  await el.getByTestId('ordering').selectOption('landmarks-first');
  await el.getByTestId('preset').selectOption('hub');
  assert.equal(Number(await el.getByTestId('nnz-l').getAttribute('data-value')), 351);
  await page.evaluate(() => document.getElementById('embedded').remove());
});

test('w15.2 follows its container: narrow and crisp', async () => {
  await checkNarrow(page, TAG, 'w15-2-narrow.png');
  assert.deepEqual(problems, []);
});

test('w15.2 embedding attributes pick the preset, the ordering and the step', async () => {
  await page.evaluate(() => {
    const el = document.createElement('springs-sparsity');
    el.id = 'embedded-step';
    el.setAttribute('preset', 'loop');
    el.setAttribute('ordering', 'landmarks-first');
    el.setAttribute('step', '3');
    document.body.append(el);
  });
  await page.waitForSelector('#embedded-step[data-ready]', { timeout: 30_000 });
  const el = page.locator('#embedded-step');
  assert.equal(await el.getByTestId('preset').inputValue(), 'loop');
  assert.equal(await el.getByTestId('ordering').inputValue(), 'landmarks-first');
  assert.equal(Number(await el.getByTestId('eliminated').getAttribute('data-value')), 3);
  assert.match(await el.locator('.status').textContent(), /^Step 3 of 30: eliminated m/);
  await el.evaluate((e) => e.setAttribute('step', '30'));
  assert.equal(
    await el.getByTestId('written').getAttribute('data-value'),
    await el.getByTestId('nnz-l').getAttribute('data-value'),
  );
  await page.evaluate(() => document.getElementById('embedded-step').remove());
  assert.deepEqual(problems, []);
});
