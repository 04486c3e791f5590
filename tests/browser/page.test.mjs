// The figures page in headless Chromium (Debian's, driven by playwright-core):
// it loads cleanly, every figure reaches data-ready, canvases are drawn and
// crisp. Each figure's own story is in its file (smoother.test.mjs for
// w15.1, …). Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, FIGURES, openFigures } from './launch.mjs';


let page;
let close;
let problems = [];

before(async () => {
  ({ page, problems, close } = await openFigures());
});

after(async () => {
  await close?.();
});

test('the page loads with no console error or failed request', async () => {
  await page.screenshot({ path: join(ARTIFACTS, 'figures-page.png'), fullPage: true });
  assert.deepEqual(problems, []);
  assert.match(await page.title(), /Chapter 15/);
  // Figures in the chapter's order.
  const order = await page.$$eval(FIGURES.join(','), (els) => els.map((e) => e.localName));
  assert.deepEqual(order, FIGURES);
});

test('every canvas is drawn, crisp at devicePixelRatio 2', async () => {
  const canvases = await page.evaluate((tags) =>
    [...document.querySelectorAll(tags.join(', '))]
      .flatMap((el) => [...(el.shadowRoot?.querySelectorAll('canvas') ?? [])])
      .map((c) => {
        const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
        const colours = new Set();
        let ink = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (data[i] < 235 || data[i + 1] < 235 || data[i + 2] < 235) ink += 1;
          if (i % 64 === 0) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
        }
        const r = c.getBoundingClientRect();
        return { tag: c.getRootNode().host.localName, w: c.width, h: c.height, cssW: r.width, cssH: r.height, ink: ink / (data.length / 4), colours: colours.size };
      }), FIGURES);
  assert.ok(canvases.length >= 1, 'no canvas on the page');
  for (const c of canvases) {
    // The incremental figure opens before Rusty has driven, so its first
    // frame is mostly empty (measured 1.7 % ink at 958 CSS px).
    const floor = c.tag === 'springs-incremental' ? 0.01 : 0.02;
    assert.ok(c.ink > floor, `canvas mostly blank: ${JSON.stringify(c)}`);
    assert.ok(c.colours > 20, `canvas nearly monochrome: ${JSON.stringify(c)}`);
    assert.ok(Math.abs(c.w - 2 * c.cssW) <= 1 && Math.abs(c.h - 2 * c.cssH) <= 1, `not crisp: ${JSON.stringify(c)}`);
  }
});
