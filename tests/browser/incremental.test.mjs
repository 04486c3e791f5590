// Beyond the chapter, in headless Chromium (Debian's, driven by
// playwright-core), on the real page: <springs-incremental> reaches
// data-ready, honours the DOM contract, steps and plays the drive (times
// measured by the page), names cliques under the pointer and from the
// keyboard, finishes at once under reduced motion, and ends on w15.1's map.
// Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, openPage } from './launch.mjs';

let page;
let close;
let problems = [];

before(async () => {
  ({ page, problems, close } = await openPage());
  await page.waitForSelector('springs-incremental[data-ready]', { timeout: 60_000 });
  await page.locator('springs-incremental').scrollIntoViewIfNeeded();
});

after(async () => {
  await close?.();
});

const fig = () => page.locator('springs-incremental');
const readout = async (id) => Number(await fig().getByTestId(id).getAttribute('data-value'));
const hint = () => fig().locator('.hint').textContent();

test('it is live: drawn, the DOM contract, under a heading beyond the chapter', async () => {
  const heading = await page.locator('#beyond-title').textContent();
  assert.match(heading, /Beyond the chapter/);
  const ids = await fig().evaluate((el) =>
    [...el.shadowRoot.querySelectorAll('[role=status][data-value]')].map((e) => e.dataset.testid));
  assert.deepEqual(ids, ['step', 'poses', 'reeliminated', 'ms-step', 'ms-batch', 'cost']);
  assert.equal(await readout('step'), 0);
  const ink = await fig().evaluate((el) => {
    const c = el.shadowRoot.querySelector('canvas');
    const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let n = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] < 235) n += 1;
    return n / (data.length / 4);
  });
  assert.ok(ink > 0.01, `canvas ink ${ink}`);
  assert.deepEqual(problems, []);
});

test('Step adds one pose with the page\'s times; Play runs on and pauses', async () => {
  await fig().getByTestId('advance').click();
  assert.equal(await readout('step'), 1);
  assert.equal(await readout('poses'), 1);
  assert.ok((await readout('ms-step')) >= 0);
  assert.ok((await readout('ms-batch')) >= 0);
  await fig().getByTestId('speed').selectOption('30');
  await fig().getByTestId('play').click();
  await page.waitForFunction(() => Number(document.querySelector('springs-incremental')
    .shadowRoot.querySelector('[role=status][data-testid=step]').dataset.value) >= 12, null, { timeout: 10_000 });
  await fig().getByTestId('play').click(); // pause
  const paused = await readout('step');
  await page.waitForTimeout(300);
  assert.equal(await readout('step'), paused, 'paused');
  assert.ok((await readout('reeliminated')) >= 1);
  await page.screenshot({ path: join(ARTIFACTS, 'incremental-mid.png') });
});

test('hover and the arrow keys name a clique of the Bayes tree', async () => {
  const box = await fig().locator('canvas').boundingBox();
  // The root sits at the top centre of the tree panel (the right half).
  let named = '';
  for (let dx = 0.55; dx < 0.98 && !/clique/.test(named); dx += 0.01) {
    await page.mouse.move(box.x + box.width * dx, box.y + 24);
    named = await hint();
  }
  assert.match(named, /clique/);
  await fig().locator('canvas').focus();
  await page.keyboard.press('ArrowRight');
  assert.match(await hint(), /^Clique: root clique: /);
  await page.keyboard.press('ArrowRight');
  assert.match(await hint(), / given /);
});

test('reduced motion: Play finishes the drive at once, on w15.1\'s map', async () => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await fig().getByTestId('reset').click();
  assert.equal(await readout('step'), 0);
  await fig().getByTestId('play').click();
  assert.equal(await readout('step'), 55);
  assert.equal(await readout('poses'), 55);
  const [ours, theirs] = await page.evaluate(() => {
    const f = document.querySelector('springs-incremental').figure;
    f.relinearize_all();
    return [f.cost, document.querySelector('springs-smoother').figure.cost];
  });
  assert.ok(Math.abs(ours - theirs) <= 1e-6 * theirs, `J ${ours} vs w15.1's ${theirs}`);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await page.screenshot({ path: join(ARTIFACTS, 'incremental-end.png') });
  assert.deepEqual(problems, []);
});
