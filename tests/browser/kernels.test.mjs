// w15.4 in headless Chromium (Debian's, driven by playwright-core), on the
// real page: the kernel influence plot reaches data-ready, draws, honours
// its DOM contract, reads exercise 3 at the marker, shows the price of
// redescending and GNC paying it, and is driven by pointer and keyboard.
// Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, openPage } from './launch.mjs';

const KERNELS = ['l2', 'huber', 'cauchy', 'gm'];

let page;
let close;
let problems = [];

before(async () => {
  ({ page, problems, close } = await openPage());
  await page.waitForSelector('springs-kernels[data-ready]', { timeout: 60_000 });
  await page.locator('springs-kernels').scrollIntoViewIfNeeded();
});

after(async () => {
  await close?.();
});

const fig = () => page.locator('springs-kernels');
const raw = (id) => fig().getByTestId(id).getAttribute('data-value');
const readout = async (id) => Number(await raw(id));
const status = () => fig().locator('.status').textContent();
/** Waits until readout `id` satisfies `ok` (a predicate on its number), returns it. */
async function until(id, ok, what) {
  const deadline = Date.now() + 10_000;
  let v;
  while (Date.now() < deadline) {
    v = await readout(id);
    if (ok(v)) return v;
    await page.waitForTimeout(30);
  }
  assert.fail(`${id} = ${v}: ${what}`);
}

/** Ink and colours of the figure's canvas, and its backing size against its CSS box. */
const canvasStats = () => fig().evaluate((el) => {
  const c = el.shadowRoot.querySelector('canvas');
  const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
  const colours = new Set();
  let ink = 0;
  let sum = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i] < 235 || data[i + 1] < 235 || data[i + 2] < 235) ink += 1;
    if (i % 64 === 0) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    sum = (sum * 31 + data[i] + 7 * data[i + 1] + 13 * data[i + 2]) % 1_000_000_007;
  }
  const r = c.getBoundingClientRect();
  return { w: c.width, h: c.height, cssW: r.width, cssH: r.height, ink: ink / (data.length / 4), colours: colours.size, sum };
});

test('w15.4 is live: drawn, crisp, no coming-soon, no console error', async () => {
  const c = await canvasStats();
  assert.ok(c.ink > 0.02, `canvas mostly blank: ${JSON.stringify(c)}`);
  assert.ok(c.colours > 20, `canvas nearly monochrome: ${JSON.stringify(c)}`);
  assert.ok(Math.abs(c.w - 2 * c.cssW) <= 1 && Math.abs(c.h - 2 * c.cssH) <= 1, `not crisp: ${JSON.stringify(c)}`);
  assert.equal(await fig().locator('.soon').count(), 0);
  assert.equal(await fig().locator('.fallback').count(), 0, 'the fallback PNG is gone once drawn');
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-4.png') });
  assert.deepEqual(problems, []);
});

test('w15.4: the DOM contract', async () => {
  const f = fig();
  for (const id of [...KERNELS.map((k) => `kernel-${k}`), 'param', 'e', 'outlier', 'start', 'gnc', 'axis']) {
    assert.equal(await f.getByTestId(id).count(), 1, id);
  }
  for (const k of KERNELS) {
    assert.equal(await f.getByTestId(`kernel-${k}`).getAttribute('aria-pressed'), 'true', k);
    for (const q of ['rho', 'influence', 'weight']) {
      const el = f.getByTestId(`${q}-${k}`);
      assert.equal(await el.getAttribute('role'), 'status', `${q}-${k}`);
      assert.ok(Number.isFinite(Number(await el.getAttribute('data-value'))), `${q}-${k}`);
    }
  }
  assert.equal(await f.getByTestId('estimate').getAttribute('role'), 'status');
});

test('w15.4: exercise 3 at e = 30σ with k = c = 1', async () => {
  assert.equal(await fig().getByTestId('e').inputValue(), '30');
  assert.equal(await fig().getByTestId('param').inputValue(), '1');
  const want = { l2: 1, huber: 1 / 30, cauchy: 1 / 901, gm: 1 / (901 * 901) };
  for (const [k, w] of Object.entries(want)) {
    const got = await readout(`weight-${k}`);
    assert.ok(Math.abs(got - w) <= 1e-12 * w, `weight-${k} = ${got}, expected ${w}`);
    const influence = await readout(`influence-${k}`);
    assert.ok(Math.abs(influence - 30 * w) <= 1e-12 * 30 * w, `influence-${k} = ${influence}`);
  }
  assert.equal(await readout('rho-l2'), 450);
  assert.match(await fig().getByTestId('weight-gm').textContent(), /^1\.23×10⁻⁶$/);
});

test('w15.4: Geman–McClure has two minima; IRLS stays on the outlier, GNC lands among the inliers', async () => {
  const f = fig();
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  assert.match(await status(), /Geman–McClure: 2 minima of C\(x\)/);
  assert.equal(await f.getByTestId('start').inputValue(), '9');
  assert.equal(await f.getByTestId('outlier').inputValue(), '12');
  const irls = await readout('estimate');
  assert.ok(Math.abs(irls - 12) < 0.1, `plain IRLS from 9σ: ${irls}`);
  // Without the redescending kernels the last shown is Huber: convex, one
  // minimum, and IRLS from 9σ goes to it. (Cauchy, not convex, keeps a
  // shallow second minimum near an outlier at 12σ.)
  await f.getByTestId('kernel-gm').click();
  assert.equal(await f.getByTestId('kernel-gm').getAttribute('aria-pressed'), 'false');
  assert.match(await status(), /^Cauchy: 2 minima of C\(x\)/);
  await f.getByTestId('kernel-cauchy').click();
  assert.match(await status(), /^Huber: 1 minimum of C\(x\)/);
  const huber = await readout('estimate');
  assert.ok(huber > 0 && huber < 3, `Huber's IRLS from 9σ: ${huber}`);
  await f.getByTestId('kernel-cauchy').click();
  await f.getByTestId('kernel-gm').click();
  assert.match(await status(), /^Geman–McClure: 2 minima/);

  const gnc = f.getByTestId('gnc');
  await gnc.click();
  assert.equal(await gnc.getAttribute('aria-pressed'), 'true');
  assert.equal(await gnc.getAttribute('data-state'), 'running');
  await page.waitForTimeout(600);
  const during = (await status()).match(/GNC frame (\d+) of (\d+)/);
  assert.ok(during, 'GNC frames in the status line');
  assert.ok(Number(during[1]) > 1 && Number(during[1]) < Number(during[2]), `animating: ${during[0]}`);
  await f.screenshot({ path: join(ARTIFACTS, 'w15-4-gnc-annealing.png') });
  await page.waitForFunction(
    () => document.querySelector('springs-kernels').shadowRoot.querySelector('[data-testid=gnc]').dataset.state === 'done',
    null,
    { timeout: 30_000 },
  );
  const landed = await readout('estimate');
  assert.ok(Math.abs(landed) < 0.5, `GNC from 9σ landed at ${landed}`);
  const [, frame, of] = (await status()).match(/GNC frame (\d+) of (\d+)/);
  assert.equal(frame, of, 'GNC stopped on its last frame');
  assert.ok(Number(of) > 3, `only ${of} frames`);
  await f.screenshot({ path: join(ARTIFACTS, 'w15-4-gnc-landed.png') });
  // Off again: back to IRLS on the outlier.
  await gnc.click();
  assert.equal(await gnc.getAttribute('data-state'), 'off');
  assert.ok(Math.abs((await readout('estimate')) - 12) < 0.1);

  // With reduced motion GNC jumps to its last frame.
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await gnc.click();
  assert.equal(await gnc.getAttribute('data-state'), 'done');
  assert.ok(Math.abs(await readout('estimate')) < 0.5);
  await gnc.click();
  await page.emulateMedia({ reducedMotion: 'no-preference' });

  // Starting near the inliers, plain IRLS under Geman–McClure is fine too.
  await f.getByTestId('start').fill('1');
  const good = await until('estimate', (v) => Math.abs(v) < 0.5, 'IRLS from 1σ should find the inliers');
  assert.ok(Math.abs(good) < 0.5);
  await f.getByTestId('start').fill('9');
  await until('estimate', (v) => Math.abs(v - 12) < 0.1, 'back on the outlier from 9σ');
  assert.deepEqual(problems, []);
});

test('w15.4: the keyboard drives the marker', async () => {
  const f = fig();
  const canvas = f.locator('canvas');
  await canvas.focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  assert.equal(await f.getByTestId('e').inputValue(), '29');
  const w = await readout('weight-huber');
  assert.ok(Math.abs(w - 1 / 29) <= 1e-12, `weight-huber at 29σ = ${w}`);
  assert.equal(await f.locator('.hint b').textContent(), 'marker e = 29σ');
  await page.keyboard.press('Shift+ArrowRight');
  assert.equal(await f.getByTestId('e').inputValue(), '34');
  await page.keyboard.press('Home');
  assert.equal(await readout('weight-huber'), 1);
  await page.keyboard.press('End');
  assert.equal(await f.getByTestId('e').inputValue(), '40');
  // Up/down move the initial guess.
  await page.keyboard.press('ArrowDown');
  assert.equal(await f.getByTestId('start').inputValue(), '8.5');
  await page.keyboard.press('ArrowUp');
  assert.equal(await f.getByTestId('start').inputValue(), '9');
  await f.screenshot({ path: join(ARTIFACTS, 'w15-4-keyboard.png') });
  // The slider is keyboard-operable too.
  const e = f.getByTestId('e');
  await e.focus();
  await page.keyboard.press('Home');
  await e.fill('30');
  assert.equal(await readout('weight-cauchy'), 1 / 901);
});

test('w15.4: dragging on the canvas moves the marker and the start; log axes redraw', async () => {
  const f = fig();
  const box = await f.locator('canvas').boundingBox();
  const before = await canvasStats();
  // The weight panel spans the right third of the top; drag across it.
  await page.mouse.move(box.x + box.width * 0.8, box.y + box.height * 0.2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.75, box.y + box.height * 0.2, { steps: 4 });
  const mid = Number(await f.getByTestId('e').inputValue());
  await page.mouse.move(box.x + box.width * 0.9, box.y + box.height * 0.2, { steps: 4 });
  await page.mouse.up();
  const end = Number(await f.getByTestId('e').inputValue());
  assert.ok(mid > 0 && mid < end && end < 40, `drag: ${mid} then ${end}`);
  // In the location plot a press places the start.
  await page.mouse.click(box.x + box.width * 0.2, box.y + box.height * 0.88);
  const start = Number(await f.getByTestId('start').inputValue());
  assert.ok(start > -6 && start < 8, `start placed at ${start}`);
  assert.match(await status(), /IRLS from/);

  const axis = f.getByTestId('axis');
  await axis.click();
  assert.equal(await axis.getAttribute('aria-pressed'), 'true', `axis not pressed; status: ${await status()}`);
  await page.waitForTimeout(200);
  const log = await canvasStats();
  assert.notEqual(log.sum, before.sum, 'the log axes redrew the canvas');
  await f.screenshot({ path: join(ARTIFACTS, 'w15-4-log.png') });
  await axis.click();
  assert.equal(await axis.getAttribute('aria-pressed'), 'false');
  assert.deepEqual(problems, []);
});

test('w15.4: a bad attribute value is refused with its message, not a crash', async () => {
  const f = fig();
  await f.evaluate((el) => el.setAttribute('param', '50'));
  assert.match(await status(), /param must be between 0.1 and 10 σ, got 50/);
  assert.equal(await f.getByTestId('param').inputValue(), '1');
  await f.evaluate((el) => el.setAttribute('kernels', 'l2 tukey'));
  assert.match(await status(), /kernel must be one of .* got 'tukey'/);
  assert.equal(await f.getByTestId('kernel-gm').getAttribute('aria-pressed'), 'true', 'unchanged by the refusal');
  await f.evaluate((el) => { el.setAttribute('param', '2'); el.setAttribute('e', '30'); });
  assert.doesNotMatch(await status(), /must be/);
  assert.equal(await f.getByTestId('param').inputValue(), '2');
  assert.equal(await readout('weight-huber'), 2 / 30);
  await f.evaluate((el) => el.setAttribute('e', 'thirty'));
  assert.match(await status(), /e must be between 0 and 40 σ, got NaN/);
  await f.evaluate((el) => { el.setAttribute('param', '1'); el.setAttribute('e', '30'); });
  assert.deepEqual(problems, []);
});

test('w15.4: attributes set a new figure up; a bad one is named, the rest apply', async () => {
  await page.evaluate(() => {
    const el = document.createElement('springs-kernels');
    el.id = 'extra';
    el.setAttribute('param', '50');
    el.setAttribute('e', '10');
    el.setAttribute('axis', 'log');
    el.setAttribute('kernels', 'huber gm');
    document.querySelector('main').append(el);
  });
  const extra = page.locator('#extra');
  await page.waitForSelector('#extra[data-ready]', { timeout: 30_000 });
  assert.match(await extra.locator('.status').textContent(), /param must be between 0.1 and 10 σ, got 50/);
  assert.equal(await extra.getByTestId('e').inputValue(), '10');
  assert.equal(await extra.getByTestId('param').inputValue(), '1');
  assert.equal(await extra.getByTestId('axis').getAttribute('aria-pressed'), 'true');
  assert.equal(await extra.getByTestId('kernel-l2').getAttribute('aria-pressed'), 'false');
  assert.equal(await extra.getByTestId('kernel-huber').getAttribute('aria-pressed'), 'true');
  assert.equal(Number(await extra.getByTestId('weight-huber').getAttribute('data-value')), 1 / 10);
  await extra.scrollIntoViewIfNeeded();
  await extra.screenshot({ path: join(ARTIFACTS, 'w15-4-attributes.png') });
  await page.evaluate(() => document.querySelector('#extra').remove());
  assert.deepEqual(problems, []);
});

test('w15.4: the canvas follows its container', async () => {
  await page.setViewportSize({ width: 420, height: 900 });
  await page.waitForFunction(() => {
    const c = document.querySelector('springs-kernels').shadowRoot.querySelector('canvas');
    return Math.abs(c.width - 2 * c.getBoundingClientRect().width) <= 1 && c.width < 900;
  });
  await fig().scrollIntoViewIfNeeded();
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-4-narrow.png') });
  await page.setViewportSize({ width: 1100, height: 900 });
  assert.deepEqual(problems, []);
});
