// How the figures page starts, in headless Chromium: the wasm compiles as it
// streams in; w15.1 (the one on screen) is interactive first and draws its
// first frame once, before it solves its bad-start row, which lands in the
// tiles after; the figures below start after it, one at a time in page
// order, without being scrolled to; and w15.3 times no factorization until a
// reader can see it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openPage } from './launch.mjs';

const FIGURES = ['springs-smoother', 'springs-sparsity', 'springs-orderings', 'springs-kernels', 'springs-incremental'];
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
  const NEW = { smoother_new: 'springs-smoother', smoother_deferred: 'springs-smoother', sparsity_new: 'springs-sparsity', orderings_new: 'springs-orderings', kernels_new: 'springs-kernels', incremental_new: 'springs-incremental' };
  const watch = (result) => {
    const exports = {};
    for (const [name, value] of Object.entries(result.instance.exports)) {
      exports[name] = name in NEW && typeof value === 'function'
        ? (...args) => { window.startup.made[NEW[name]] ??= performance.now(); return value(...args); }
        : value;
    }
    // w15.1's deferred second row: when its solve ended.
    const solve = exports.smoother_solve_bad_row;
    if (typeof solve === 'function') {
      exports.smoother_solve_bad_row = (...args) => {
        const r = solve(...args);
        window.startup.badSolved ??= performance.now();
        return r;
      };
    }
    return { module: result.module, instance: { exports } };
  };
  // springs.js compiles the module as it streams in; wasm.js instantiates it.
  const instantiate = WebAssembly.instantiate;
  WebAssembly.instantiate = (...args) => instantiate.apply(WebAssembly, args).then((r) =>
    watch(r instanceof WebAssembly.Instance ? { instance: r, module: args[0] } : r));
  const streaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = (...args) => streaming.apply(WebAssembly, args).then(watch);
  const compileStreaming = WebAssembly.compileStreaming;
  WebAssembly.compileStreaming = (...args) => {
    window.startup.compileAsked = performance.now();
    return compileStreaming.apply(WebAssembly, args).then((m) => { window.startup.compiled = performance.now(); return m; });
  };
  new MutationObserver((records) => {
    for (const r of records) {
      const tag = r.target.localName;
      if (tag?.startsWith('springs-') && r.target.hasAttribute('data-ready') && !(tag in window.startup.ready)) {
        window.startup.ready[tag] = performance.now();
        if (tag === 'springs-smoother') {
          // What the first frame shows of the tiles (in the task that drew it).
          const q = (id) => r.target.shadowRoot.querySelector(`[data-testid="${id}"]`);
          window.startup.tilesAtReady = {
            rmse: q('rmse').dataset.value,
            badRmse: q('bad-rmse').dataset.value,
            badText: q('bad-rmse').textContent,
            badRow: q('bad-rmse').closest('.tilerow').dataset.state,
          };
        }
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

test('w15.1 still starts first when its module arrives after the others', async () => {
  // The network may deliver sparsity.js before smoother.js: a figure below
  // must not take the first turn just because its module came first.
  const slow = await openPage({
    init: RECORDER,
    route: (p) => p.route('**/js/smoother.js', async (r) => {
      await new Promise((ok) => setTimeout(ok, 800));
      await r.continue();
    }),
  });
  try {
    await Promise.all(FIGURES.map((tag) => slow.page.waitForSelector(`${tag}[data-ready]`, { timeout: 60_000 })));
    const { ready, made } = await slow.page.evaluate(() => window.startup);
    for (const tag of FIGURES.slice(1)) {
      assert.ok(made[tag] >= ready['springs-smoother'], `${tag} started at ${made[tag]} ms, before w15.1 was ready at ${ready['springs-smoother']} ms`);
    }
    assert.deepEqual(slow.problems, []);
  } finally {
    await slow.close();
  }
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

test('the wasm compiles as it streams in: asked for by springs.js, done before w15.1 is made', async () => {
  const { compileAsked, compiled, made } = await startup();
  assert.ok(Number.isFinite(compileAsked) && Number.isFinite(compiled), `compileStreaming asked ${compileAsked}, done ${compiled}`);
  assert.ok(compiled <= made['springs-smoother'], `compiled at ${compiled} ms, w15.1 made at ${made['springs-smoother']} ms`);
});

test('w15.1 draws its first frame before solving the bad-start row, which then lands in its tiles before the next figure starts', async () => {
  const { tilesAtReady, ready, badSolved, made } = await startup();
  // The first frame: the main row solved, the bad-start row said to be on its way.
  assert.ok(Number(tilesAtReady.rmse) > 0, `main row at ready: ${JSON.stringify(tilesAtReady)}`);
  assert.deepEqual({ value: tilesAtReady.badRmse, text: tilesAtReady.badText, row: tilesAtReady.badRow },
    { value: '', text: '…', row: 'solving' });
  assert.ok(badSolved > ready['springs-smoother'], `bad row solved at ${badSolved} ms, ready at ${ready['springs-smoother']} ms`);
  assert.ok(made['springs-sparsity'] >= badSolved, `w15.2 made at ${made['springs-sparsity']} ms, before w15.1's second row at ${badSolved} ms`);
  // Then: exactly the row a full construction gives, and the row says so.
  const shown = await page.evaluate(async () => {
    const root = document.querySelector('springs-smoother').shadowRoot;
    const { springs } = await import('/js/wasm.js');
    const full = new springs.Smoother('apartment', 42);
    const ids = ['rmse', 'landmark-rmse', 'drift', 'cost', 'iterations'];
    const out = {
      shown: ids.map((id) => Number(root.querySelector(`[data-testid="bad-${id}"]`).dataset.value)),
      full: [full.bad_rmse, full.bad_landmark_rmse, full.bad_drift, full.bad_cost, full.bad_iterations],
      mainTrials: full.iterations,
      row: root.querySelector('[data-testid="bad-rmse"]').closest('.tilerow').dataset.state,
      busy: root.querySelector('[data-testid="bad-rmse"]').closest('.tilerow').getAttribute('aria-busy'),
      name: root.querySelector('.tilerow.alt .rowname').textContent,
    };
    full.free();
    return out;
  });
  assert.deepEqual(shown.shown, shown.full);
  // No lie is injected yet, so the bad start (the front end that believed the
  // lie) is dead reckoning: the row is solved all the same, to the same trials.
  assert.ok(shown.full[4] > 0 && shown.full[4] === shown.mainTrials, `the bad start's trials: ${shown.full[4]} vs ${shown.mainTrials}`);
  assert.deepEqual([shown.row, shown.busy, shown.name], ['solved', 'false', 'from the bad start']);
  assert.deepEqual(problems, []);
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
