// The figures on a phone, in headless Chromium with touch emulation at
// 390×844 (dpr 3): a swipe over w15.1 scrolls the page (only w15.4's marker
// and the sliders keep a finger to themselves), a tap on a spring names it
// and the sentence stays after the finger lifts, w15.4's marker drags under
// a finger, controls are at least 44 px on a coarse pointer, and at 360 px
// wide nothing scrolls sideways.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, FIGURES, openFigures } from './launch.mjs';

let page;
let close;
let problems = [];
let cdp;

before(async () => {
  ({ page, problems, close } = await openFigures({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, touch: true }));
  cdp = await page.context().newCDPSession(page);
});

after(async () => {
  await close?.();
});

/** A finger down at (x, y), moved by (dx, dy) in `steps`, then lifted (viewport CSS px). */
async function swipe(x, y, dx, dy, steps = 8) {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let i = 1; i <= steps; i += 1) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * i) / steps, y: y + (dy * i) / steps }] });
    await page.waitForTimeout(16);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(300);
}

/** A point (viewport CSS px) over the canvas of `tag` where `accept(figure.hover(x, y))`, found on a grid. */
const findOver = (tag, accept) => page.evaluate(([tag, accept]) => {
  const el = document.querySelector(tag);
  const c = el.shadowRoot.querySelector('canvas');
  const r = c.getBoundingClientRect();
  const ok = new Function('name', `return (${accept})(name)`);
  for (let y = 8; y < r.height - 8; y += 4) {
    for (let x = 8; x < r.width - 8; x += 4) {
      const name = el.figure.hover(x, y);
      if (name && ok(name)) {
        el.figure.clear_focus?.();
        el.figure.clear_hover?.();
        return { x: r.left + x, y: r.top + y, name };
      }
    }
  }
  return null;
}, [tag, accept.toString()]);

test('a swipe over w15.1 scrolls the page', async () => {
  await page.locator('springs-smoother').scrollIntoViewIfNeeded();
  const box = await page.locator('springs-smoother').locator('canvas').boundingBox();
  assert.ok(box && box.height > 200, `w15.1's canvas on screen: ${JSON.stringify(box)}`);
  const before = await page.evaluate(() => window.scrollY);
  await swipe(box.x + box.width / 2, box.y + box.height * 0.8, 0, -box.height * 0.6);
  const after = await page.evaluate(() => window.scrollY);
  assert.ok(after - before > 40, `the page scrolled ${after - before} px under a swipe over w15.1`);
  assert.deepEqual(problems, []);
});

test('a tap on a spring names it, and the sentence stays after the finger lifts', async () => {
  const fig = page.locator('springs-smoother');
  await fig.locator('canvas').scrollIntoViewIfNeeded();
  const spot = await findOver('springs-smoother', (name) => /./.test(name));
  assert.ok(spot, 'no spring under any point of w15.1');
  const hint = fig.locator('.hint');
  const idle = await hint.textContent();
  await page.touchscreen.tap(spot.x, spot.y);
  await page.waitForTimeout(400);
  const named = await hint.textContent();
  assert.notEqual(named, idle, 'the tap named nothing');
  assert.ok(named.length > 10, `hint: ${named}`);
  await page.waitForTimeout(800);
  assert.equal(await hint.textContent(), named, 'the sentence went away after the tap');
  await page.screenshot({ path: join(ARTIFACTS, 'touch-w15-1-tap.png') });
  assert.deepEqual(problems, []);
});

test('a tap on a w15.2 matrix cell names it', async () => {
  const fig = page.locator('springs-sparsity');
  await fig.locator('canvas').scrollIntoViewIfNeeded();
  const spot = await findOver('springs-sparsity', (name) => /./.test(name));
  assert.ok(spot, 'no cell or variable under any point of w15.2');
  const hint = fig.locator('.hint');
  const idle = await hint.textContent();
  await page.touchscreen.tap(spot.x, spot.y);
  await page.waitForTimeout(400);
  assert.notEqual(await hint.textContent(), idle, 'the tap on w15.2 named nothing');
  assert.deepEqual(problems, []);
});

test('w15.4\'s marker drags under a finger', async () => {
  const fig = page.locator('springs-kernels');
  await fig.locator('canvas').scrollIntoViewIfNeeded();
  const spot = await findOver('springs-kernels', (name) => !name.startsWith('kernel-'));
  assert.ok(spot, 'no marker under any point of w15.4');
  const e0 = Number(await fig.getByTestId('e').inputValue());
  const scroll0 = await page.evaluate(() => window.scrollY);
  await swipe(spot.x, spot.y, 60, 0);
  const e1 = Number(await fig.getByTestId('e').inputValue());
  const o1 = Number(await fig.getByTestId('outlier').inputValue());
  assert.ok(e1 !== e0 || spot.name !== 'e', `marker ${spot.name}: e ${e0} → ${e1}, outlier ${o1}`);
  assert.equal(await page.evaluate(() => window.scrollY), scroll0, 'the drag scrolled the page');
  assert.deepEqual(problems, []);
});

test('on a coarse pointer every control is at least 44 px tall', async () => {
  const small = await page.evaluate((tags) => tags.flatMap((tag) => [...document.querySelector(tag).shadowRoot
    .querySelectorAll('button, select, input')]
    .filter((el) => el.getClientRects().length && getComputedStyle(el).visibility !== 'hidden')
    .map((el) => ({ tag, id: el.dataset.testid ?? el.id ?? el.localName, h: el.getBoundingClientRect().height }))
    .filter(({ h }) => h < 43.5)), FIGURES);
  assert.deepEqual(small, []);
});

test('at 360 px wide nothing scrolls sideways', async () => {
  await page.setViewportSize({ width: 360, height: 800 });
  await page.waitForTimeout(500);
  const wide = await page.evaluate(() => ({
    page: document.documentElement.scrollWidth,
    view: document.documentElement.clientWidth,
    inner: [...document.querySelectorAll('main *')].filter((el) => el.shadowRoot).flatMap((el) =>
      [...el.shadowRoot.querySelectorAll('*')].filter((x) => x.scrollWidth > x.clientWidth + 1
        && ['auto', 'scroll'].includes(getComputedStyle(x).overflowX))
        .map((x) => `${el.localName} ${x.localName}.${x.className}: ${x.scrollWidth} > ${x.clientWidth}`)),
  }));
  assert.ok(wide.page <= wide.view, `the page is ${wide.page} px wide in a ${wide.view} px viewport`);
  assert.deepEqual(wide.inner, [], 'a part of a figure scrolls sideways');
  await page.screenshot({ path: join(ARTIFACTS, 'touch-360.png'), fullPage: true });
  assert.deepEqual(problems, []);
});
