// Issue 9, item 3 in headless Chromium: when a wasm call of a figure traps
// or its object is dead, the figure says so inside itself — "This figure
// stopped: <message>" in its status area, role=alert, the canvas's last
// frame dimmed, the controls disabled — instead of going blank; an ordinary
// refusal does not stop it, and the other figures keep working.
//
// The failures are forced from outside, on the real elements, with nothing
// test-only in the bundle: a method of the figure's class is patched so the
// next call either frees the object first (wasm-bindgen then throws "null
// pointer passed to rust") or calls the raw wasm export with a pointer past
// the end of memory (a genuine trap: "memory access out of bounds").
// A panic's own message takes the same path; its wording is tested natively
// (wasm/src/panic_hook.rs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { openPage, canvasStats, ARTIFACTS } from './launch.mjs';

const FIGURES = ['springs-smoother', 'springs-sparsity', 'springs-orderings', 'springs-kernels', 'springs-incremental'];
let page;
let problems;
let close;

before(async () => {
  ({ page, problems, close } = await openPage());
  for (const tag of FIGURES) await page.waitForSelector(`${tag}[data-ready]`, { timeout: 90_000 });
});

after(async () => close?.());

/** The figure's alert, status line and controls, as a reader would find them. */
const state = (tag) => page.evaluate((tag) => {
  const root = document.querySelector(tag).shadowRoot;
  const alert = root.querySelector('[role=alert][data-testid=stopped]');
  const status = root.querySelector('p.status:not(.stopped)');
  return {
    alert: alert?.textContent ?? null,
    alertVisible: alert ? alert.getBoundingClientRect().height > 0 : false,
    statusHidden: status?.hidden ?? null,
    status: status?.textContent ?? '',
    disabled: [...root.querySelectorAll('button, select, input')].every((el) => el.disabled || el.closest('fieldset')?.disabled),
    dimmed: root.querySelector('.figure')?.classList.contains('stopped') ?? false,
    label: root.querySelector('canvas')?.getAttribute('aria-label') ?? '',
  };
}, tag);

/** Moves the pointer over the figure's canvas (its pointermove calls `hover`). */
async function hoverCanvas(tag) {
  const canvas = page.locator(`${tag} canvas`).first();
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.5);
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4);
}

/** Patches `Class.prototype.hover` of the page's own wasm module. */
function breakHover(className, how) {
  return page.evaluate(async ({ className, how }) => {
    // The incremental figure has its own module (pkg/springs_incremental).
    const own = className === 'Incremental'
      ? (await import('/js/wasm-incremental.js')).incrementalWasm
      : null;
    const { springs, loadWasm } = await import('/js/wasm.js');
    const exports = own ? await own.load() : await loadWasm();
    const proto = (own ? own.bindings : springs)[className].prototype;
    const real = proto.hover;
    const raw = `${className.toLowerCase()}_hover`;
    proto.hover = how === 'free'
      ? function (...args) { this.free(); return real.apply(this, args); }
      // A pointer past the end of memory: the Rust side's first load traps.
      : function (x, y) { return exports[raw](0xfffffff0, x, y); };
  }, { className, how });
}

test('a refusal is a message, not a stop', async () => {
  await page.evaluate(() => document.querySelector('springs-kernels').setAttribute('param', '50'));
  await page.waitForFunction(() =>
    document.querySelector('springs-kernels').shadowRoot.querySelector('p.status').textContent.includes('param must be between'));
  const s = await state('springs-kernels');
  assert.equal(s.alert, null);
  assert.equal(s.disabled, false);
  await page.evaluate(() => document.querySelector('springs-kernels').removeAttribute('param'));
});

for (const [tag, className, how, message] of [
  ['springs-sparsity', 'Sparsity', 'free', 'null pointer passed to rust'],
  ['springs-kernels', 'Kernels', 'trap', 'memory access out of bounds'],
  ['springs-orderings', 'Orderings', 'trap', 'memory access out of bounds'],
  ['springs-smoother', 'Smoother', 'free', 'null pointer passed to rust'],
  ['springs-incremental', 'Incremental', 'trap', 'memory access out of bounds'],
]) {
  test(`${tag}: a ${how === 'free' ? 'dead object' : 'trap'} stops the figure with "${message}" inside it`, async () => {
    assert.equal((await state(tag)).alert, null, 'still live after the others stopped');
    const inkBefore = (await canvasStats(page, tag))[0].ink;
    assert.ok(inkBefore > 0.01, `${tag} drew before: ink ${inkBefore}`);
    await breakHover(className, how);
    await hoverCanvas(tag);
    await page.waitForFunction((tag) =>
      document.querySelector(tag).shadowRoot.querySelector('[data-testid=stopped]'), tag, { timeout: 10_000 });
    const s = await state(tag);
    assert.equal(s.alert, `This figure stopped: ${message}`);
    assert.ok(s.alertVisible, 'the alert is shown');
    assert.equal(s.statusHidden, true, 'the old status line gives way to the alert');
    assert.ok(s.disabled, 'every control is disabled');
    assert.ok(s.dimmed, 'the canvas is dimmed');
    assert.equal(s.label, s.alert, 'the canvas names why it stopped');
    // Not a dead, blank canvas: the last frame stays, under the alert.
    const [after] = await canvasStats(page, tag);
    assert.ok(after.ink > 0.01 && after.w > 0, `${tag} keeps its last frame: ink ${after.ink}`);
    // More pointer moves and a control click change nothing and throw nothing new.
    await hoverCanvas(tag);
    assert.equal((await state(tag)).alert, s.alert);
    await page.locator(tag).screenshot({ path: join(ARTIFACTS, `panic-${tag}.png`) });
  });
}

test('only the broken figures stopped, and nothing else went wrong', async () => {
  // The figures stopped one by one above; before each, the others were live
  // (each test checked its figure drew and had no alert until it broke).
  const unexpected = problems.filter((p) => !/This figure stopped: (null pointer passed to rust|memory access out of bounds)/.test(p));
  assert.deepEqual(unexpected, []);
  const alerts = await Promise.all(FIGURES.map(async (tag) => (await state(tag)).alert));
  assert.equal(new Set(alerts).size, 2, alerts.join(' | '));
});
