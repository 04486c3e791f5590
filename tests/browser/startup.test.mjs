// How the figures page starts, in headless Chromium: w15.1 (the one on
// screen) is interactive first and draws its first frame once; the figures
// below start after it, one at a time in page order, without being scrolled
// to; and w15.3 times no factorization until a reader can see it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage } from './launch.mjs';

const FIGURES = ['springs-smoother', 'springs-sparsity', 'springs-orderings', 'springs-kernels'];
let page;
let problems;
let close;

/**
 * In the page before its scripts: when each figure got data-ready, when it
 * started (its wasm object was made: the first call of `<figure>_new`, seen
 * through the instance's exports), and how many frames each figure's canvas
 * was given (putImageData calls).
 */
const RECORDER = () => {
  window.startup = { ready: {}, puts: {}, made: {} };
  const NEW = { smoother_new: 'springs-smoother', sparsity_new: 'springs-sparsity', orderings_new: 'springs-orderings', kernels_new: 'springs-kernels' };
  const watch = (result) => {
    const exports = {};
    for (const [name, value] of Object.entries(result.instance.exports)) {
      exports[name] = name in NEW && typeof value === 'function'
        ? (...args) => { window.startup.made[NEW[name]] ??= performance.now(); return value(...args); }
        : value;
    }
    return { module: result.module, instance: { exports } };
  };
  const streaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = (...args) => streaming(...args).then(watch);
  new MutationObserver((records) => {
    for (const r of records) {
      const tag = r.target.localName;
      if (tag?.startsWith('springs-') && r.target.hasAttribute('data-ready') && !(tag in window.startup.ready)) {
        window.startup.ready[tag] = performance.now();
      }
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  const put = CanvasRenderingContext2D.prototype.putImageData;
  CanvasRenderingContext2D.prototype.putImageData = function (...args) {
    const tag = this.canvas.getRootNode().host?.localName ?? 'page';
    const s = window.startup;
    s.puts[tag] = (s.puts[tag] ?? 0) + 1;
    return put.apply(this, args);
  };
};

before(async () => {
  ({ page, problems, close } = await openPage({ init: RECORDER }));
  await Promise.all(FIGURES.map((tag) => page.waitForSelector(`${tag}[data-ready]`, { timeout: 60_000 })));
});

after(async () => close?.());

const startup = () => page.evaluate(() => window.startup);

test('w15.1 is ready first; the figures below start after it, one at a time, in page order, unscrolled', async () => {
  const { ready, made } = await startup();
  assert.equal(await page.evaluate(() => window.scrollY), 0);
  for (const tag of FIGURES) {
    assert.ok(Number.isFinite(ready[tag]) && Number.isFinite(made[tag]), `${tag}: made ${made[tag]}, ready ${ready[tag]}`);
  }
  for (let i = 1; i < FIGURES.length; i++) {
    const [prev, next] = [FIGURES[i - 1], FIGURES[i]];
    // The next figure does not even make its wasm object until the previous one is ready.
    assert.ok(made[next] >= ready[prev], `${next} started at ${made[next]} ms, before ${prev} was ready at ${ready[prev]} ms`);
  }
  console.log(`# ready (ms after navigation): ${FIGURES.map((t) => `${t} ${ready[t].toFixed(0)}`).join(', ')}`);
  assert.deepEqual(problems, []);
});

test('w15.1 draws its first frame once: at the size it measured, not again when the ResizeObserver agrees', async () => {
  await page.waitForTimeout(500); // any late resize report would have redrawn by now
  const { puts } = await startup();
  assert.equal(puts['springs-smoother'], 1, `w15.1 frames: ${JSON.stringify(puts)}`);
  const c = await page.evaluate(() => {
    const canvas = document.querySelector('springs-smoother').shadowRoot.querySelector('canvas');
    const r = canvas.getBoundingClientRect();
    return { w: canvas.width, h: canvas.height, cssW: r.width, cssH: r.height };
  });
  assert.ok(Math.abs(c.w - 2 * c.cssW) <= 1 && Math.abs(c.h - 2 * c.cssH) <= 1, `crisp at dpr 2: ${JSON.stringify(c)}`);
});

test('w15.3 times no factorization while it is off screen, and starts once scrolled to', async () => {
  const ms = () => page.evaluate(() => [...document.querySelector('springs-orderings').shadowRoot
    .querySelectorAll('[data-testid^="ms-"]')].map((el) => el.dataset.value));
  await page.waitForTimeout(1000);
  assert.deepEqual(await ms(), ['', '', '', ''], 'timed while off screen');
  await page.locator('springs-orderings').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => [...document.querySelector('springs-orderings').shadowRoot
    .querySelectorAll('[data-testid^="ms-"]')].every((el) => el.dataset.value !== ''), null, { timeout: 60_000 });
  assert.ok((await ms()).every((v) => Number(v) > 0), `times: ${await ms()}`);
  assert.deepEqual(problems, []);
});
