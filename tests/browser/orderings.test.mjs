// w15.3 in headless Chromium, on the real page: the ordering comparer
// reaches data-ready, draws, times the four factorizations live with
// performance.now(), shows the solutions agree, and gives the chapter's
// numbers on hub, loop and apartment; the size control and the sweep work.
// Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, canvasStats, checkNarrow, openPage } from './launch.mjs';

const TAG = 'springs-orderings';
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
const value = async (id) => {
  const v = await fig().getByTestId(id).getAttribute('data-value');
  return v === '' || v === null ? null : Number(v);
};
const status = async () => (await fig().locator('.status').textContent()) ?? '';
/** Waits until every readout in `ids` has a value. */
async function measured(ids, timeout = 60_000) {
  await page.waitForFunction((ids) => {
    const root = document.querySelector('springs-orderings').shadowRoot;
    return ids.every((id) => root.querySelector(`[data-testid="${id}"]`)?.dataset.value);
  }, ids, { timeout });
}
const table = async () => {
  const r = {};
  for (const o of ORDERINGS) {
    r[o] = { nnz: await value(`nnz-l-${o}`), fill: await value(`fill-${o}`), flops: await value(`flops-${o}`), ms: await value(`ms-${o}`) };
  }
  return r;
};

test('w15.3 on the apartment: the chapter\'s ranking, live times, one answer', async () => {
  assert.equal(await fig().getByTestId('preset').inputValue(), 'apartment');
  await measured([...ORDERINGS.map((o) => `ms-${o}`), 'max-diff']);
  const r = await table();
  console.log(`apartment in Chromium: ${JSON.stringify(r)}, max-diff ${await value('max-diff')}`);
  assert.ok(r['min-degree'].nnz < r.chronological.nnz, JSON.stringify(r));
  assert.equal(r.chronological.nnz, r['poses-first'].nnz);
  assert.ok(r['poses-first'].nnz < r['landmarks-first'].nnz, JSON.stringify(r));
  const flops = ORDERINGS.map((o) => r[o].flops);
  assert.ok(Math.max(...flops) >= 10 * Math.min(...flops), `flops ${flops}`);
  for (const o of ORDERINGS) assert.ok(r[o].ms > 0 && r[o].ms < 1000, `${o}: ${r[o].ms} ms`);
  const d = await value('max-diff');
  assert.ok(d >= 0 && d < 1e-9, `max-diff ${d}`);
  assert.match(await status(), /Largest difference between the four solutions/);
  for (const id of ['nnz-l-min-degree', 'fill-min-degree', 'flops-min-degree', 'ms-min-degree', 'max-diff']) {
    assert.equal(await fig().getByTestId(id).getAttribute('role'), 'status', id);
  }
  const [c] = await canvasStats(page, TAG);
  assert.ok(c.ink > 0.02 && c.colours > 20, `canvas blank: ${JSON.stringify(c)}`);
  assert.ok(Math.abs(c.w - 2 * c.cssW) <= 1 && Math.abs(c.h - 2 * c.cssH) <= 1, `not crisp: ${JSON.stringify(c)}`);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-3-apartment.png') });
  assert.deepEqual(problems, []);
});

test('w15.3 hub: landmarks first 351 and 20, poses first 216 and 5', async () => {
  await fig().getByTestId('preset').selectOption('hub');
  assert.equal(await value('nnz-l-landmarks-first'), 351);
  assert.equal(await value('fill-landmarks-first'), 20);
  assert.equal(await value('nnz-l-poses-first'), 216);
  assert.equal(await value('fill-poses-first'), 5);
  await measured(['ms-landmarks-first', 'max-diff']);
  assert.ok((await value('max-diff')) < 1e-9);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-3-hub.png') });
});

test('w15.3 loop: landmarks first beats chronological', async () => {
  await fig().getByTestId('preset').selectOption('loop');
  const lf = await value('nnz-l-landmarks-first');
  const ch = await value('nnz-l-chronological');
  assert.ok(lf < ch, `landmarks-first ${lf} vs chronological ${ch}`);
});

test('w15.3 the size control compares on the synthetic loop; the sweep fits exponents', async () => {
  const size = fig().getByTestId('size');
  assert.equal(await size.getAttribute('min'), '50');
  assert.equal(await size.getAttribute('max'), '5000');
  // Off unless the problem is the synthetic loop: no arrow press switches to it unasked.
  assert.notEqual(await fig().getByTestId('preset').inputValue(), 'synthetic');
  assert.equal(await size.isDisabled(), true);
  await fig().getByTestId('preset').selectOption('synthetic');
  assert.equal(await size.isDisabled(), false);
  await size.fill('1000');
  const r = await table();
  assert.ok(r['min-degree'].nnz < r.chronological.nnz / 10, JSON.stringify(r));
  // Keyboard: the slider steps by 50 poses.
  await size.focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await size.inputValue(), '1050');
  await page.waitForFunction(() => document.querySelector('springs-orderings').shadowRoot
    .querySelector('output').textContent === '1050 poses');
  await measured(ORDERINGS.map((o) => `exponent-${o}`), 120_000);
  const p = Object.fromEntries(await Promise.all(ORDERINGS.map(async (o) => [o, await value(`exponent-${o}`)])));
  console.log(`fitted exponents in Chromium: ${JSON.stringify(p)}`);
  assert.ok(Math.abs(p['min-degree'] - 1) < 0.15, JSON.stringify(p));
  assert.ok(p.chronological > 1.6, JSON.stringify(p));
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-3-synthetic.png') });
  assert.deepEqual(problems, []);
});

test('w15.3 keyboard and hover read the rows out', async () => {
  await fig().getByTestId('preset').selectOption('hub');
  const canvas = fig().locator('canvas');
  await canvas.focus();
  await page.keyboard.press('ArrowRight');
  assert.match(await fig().locator('.hint').textContent(), /^Reading: min-degree: nnz\(L\) = 216/);
  await page.keyboard.press('ArrowLeft');
  assert.match(await fig().locator('.hint').textContent(), /nnz\(L\) ∝ nᵖ on the synthetic loop/);
  await page.keyboard.press('Escape');
  const box = await canvas.boundingBox();
  let named = '';
  for (let y = 0.1; y < 0.9 && !named.includes('landmarks-first'); y += 0.02) {
    await page.mouse.move(box.x + box.width * 0.1, box.y + box.height * y);
    named = (await fig().locator('.hint').textContent()) ?? '';
  }
  assert.match(named, /^Reading: landmarks-first: nnz\(L\) = 351/);
  await page.mouse.move(0, 0);
  assert.match(await fig().locator('.hint').textContent(), /^Hover a row/);
});

test('w15.3 a bad attribute is refused with its message; the figure keeps working', async () => {
  await fig().evaluate((el) => el.setAttribute('size', '20'));
  assert.match(await status(), /size must be between 50 and 5000 poses, got 20/);
  await fig().evaluate((el) => el.setAttribute('preset', 'metis'));
  assert.match(await status(), /unknown problem "metis"/);
  await fig().getByTestId('preset').selectOption('hub');
  assert.doesNotMatch(await status(), /unknown|must be/);
  assert.equal(await value('nnz-l-landmarks-first'), 351);
  assert.deepEqual(problems, []);
});

test('w15.3 follows its container: narrow and crisp', async () => {
  await checkNarrow(page, TAG, 'w15-3-narrow.png');
  assert.deepEqual(problems, []);
});

test('w15.3 embedding attributes: a synthetic loop of a chosen size', async () => {
  await page.evaluate(() => {
    const el = document.createElement('springs-orderings');
    el.id = 'embedded';
    el.setAttribute('preset', 'synthetic');
    el.setAttribute('size', '300');
    document.body.append(el);
  });
  await page.waitForSelector('#embedded[data-ready]', { timeout: 30_000 });
  const el = page.locator('#embedded');
  assert.equal(await el.getByTestId('preset').inputValue(), 'synthetic');
  assert.equal(await el.getByTestId('size').inputValue(), '300');
  const md = Number(await el.getByTestId('nnz-l-min-degree').getAttribute('data-value'));
  const ch = Number(await el.getByTestId('nnz-l-chronological').getAttribute('data-value'));
  assert.ok(md > 0 && md < ch, `min-degree ${md}, chronological ${ch}`);
  await page.evaluate(() => document.getElementById('embedded').remove());
  assert.deepEqual(problems, []);
});
