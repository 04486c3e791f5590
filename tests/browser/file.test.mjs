// w15.1 with a reader's own pose graph, in headless Chromium: a g2o / TORO
// file picked or dropped is read and solved in a Web Worker with a progress
// bar and a cancel button, the page stays responsive (no main-thread task
// over 50 ms, by PerformanceObserver 'longtask'), the solved graph is drawn
// in the figure's canvas, a malformed file shows the reader's error with its
// line number, and the figure works afterwards.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, ROOT, openPage } from './launch.mjs';

const CITY = join(ROOT, 'tests/datasets/city10000.g2o');

let page;
let close;
let problems = [];

before(async () => {
  ({ page, problems, close } = await openPage());
  // Every figure booted, so their start-up work is not counted below.
  await page.waitForFunction(() => [...document.querySelectorAll('main *')]
    .filter((el) => el.localName.startsWith('springs-'))
    .every((el) => el.hasAttribute('data-ready')), null, { timeout: 60_000, polling: 200 });
});

after(async () => {
  await close?.();
});

const fig = () => page.locator('springs-smoother');
const fileState = () => fig().getByTestId('file-status').getAttribute('data-state');
const readout = async (id) => Number(await fig().getByTestId(id).getAttribute('data-value'));
/**
 * Waits for the file view to reach `state` ('drawn', 'error', …). Polls on a
 * timer: Playwright's default polls every animation frame, which would make
 * the page render frames the test then counts as its own long tasks.
 */
const waitState = (state, timeout = 60_000) => page.waitForFunction(
  (state) => document.querySelector('springs-smoother').shadowRoot
    .querySelector('[data-testid=file-status]').dataset.state === state,
  state,
  { timeout, polling: 200 },
);
/** A digest of the canvas: its size and a coarse hash of its pixels. */
const canvasPrint = () => page.evaluate(() => {
  const c = document.querySelector('springs-smoother').shadowRoot.querySelector('canvas');
  const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
  let hash = 0;
  for (let i = 0; i < data.length; i += 97) hash = (hash * 31 + data[i]) | 0;
  return `${c.width}×${c.height}:${hash}`;
});

test('city10000.g2o solves in a worker with progress, the page never blocks over 50 ms, and the graph is drawn', async () => {
  const apartment = await canvasPrint();
  // Start counting once the page is quiet: a second with no long task.
  const settled = await page.evaluate(() => new Promise((ok) => {
    window.springsLongTasks = [];
    let last = performance.now();
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.springsLongTasks.push(Math.round(e.duration));
      last = performance.now();
    }).observe({ type: 'longtask' });
    const t0 = performance.now();
    const check = () => (performance.now() - last > 1000 || performance.now() - t0 > 15_000
      ? ok(window.springsLongTasks.splice(0)) : setTimeout(check, 100));
    check();
  }));
  if (settled.length) console.log(`# long tasks before the file: ${JSON.stringify(settled)}`);
  const started = Date.now();
  await fig().getByTestId('file').setInputFiles(CITY);
  const progress = fig().getByTestId('progress');
  await page.waitForFunction(() => {
    const p = document.querySelector('springs-smoother').shadowRoot.querySelector('[data-testid=progress]');
    return !p.hidden && Number(p.dataset.value) > 0;
  }, null, { timeout: 60_000, polling: 200 });
  const midway = Number(await progress.getAttribute('data-value'));
  assert.ok(midway > 0 && midway < 1, `progress ${midway} while solving`);
  assert.equal(await fig().getByTestId('cancel').isVisible(), true);
  // While the worker solves, the main thread answers a timer promptly.
  const lag = await page.evaluate(() => new Promise((ok) => {
    const t0 = performance.now();
    setTimeout(() => ok(performance.now() - t0), 0);
  }));
  assert.ok(lag < 50, `a timer waited ${lag} ms while solving`);
  await waitState('drawn', 120_000);
  await page.waitForTimeout(300); // the frame is put on the next animation frame
  const seconds = (Date.now() - started) / 1000;
  const longTasks = await page.evaluate(() => window.springsLongTasks);
  const status = fig().getByTestId('file-status');
  const cost = Number(await status.getAttribute('data-cost'));
  const trials = Number(await status.getAttribute('data-iterations'));
  console.log(`# city10000: ${seconds.toFixed(1)} s to drawn, ${trials} LM trials, J = ${cost}, progress at first report ${midway.toFixed(3)}, long tasks ${JSON.stringify(longTasks)}`);
  assert.deepEqual(longTasks.filter((d) => d > 50), [], `main-thread tasks over 50 ms: ${longTasks}`);
  assert.ok(Math.abs(cost - 255.9937253) < 1e-5, `J = ${cost}, reference 255.9937253`);
  assert.equal(Number(await progress.getAttribute('data-value')), 1);
  assert.match(await status.textContent(), /city10000\.g2o: 10000 poses, \d+ factors · converged/);
  // Certified in the worker: the map is the global optimum (issue 21).
  assert.equal(await status.getAttribute('data-certificate'), 'certified');
  assert.match(await status.textContent(), /· certified: no map has J below 255\.9\d+, and this one has J = 255\.993725 \(0\.0\d+ % above that bound\)/);
  assert.equal(await fig().getByTestId('cancel').isVisible(), false);
  assert.notEqual(await canvasPrint(), apartment, 'the canvas still shows the Apartment');
  assert.match(await fig().locator('canvas').getAttribute('aria-label'), /^city10000\.g2o: 10000 poses/);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-1-city10000.png') });
  // Back to the Apartment: the figure works as before.
  await fig().getByTestId('apartment').click();
  assert.equal(await fileState(), '');
  assert.match(await fig().locator('canvas').getAttribute('aria-label'), /^The Apartment loop/);
  const clean = await readout('rmse');
  await fig().getByTestId('inject').click();
  await page.waitForFunction((clean) => Number(document.querySelector('springs-smoother').shadowRoot
    .querySelector('[data-testid=rmse]').dataset.value) > 3 * clean, clean, { polling: 100 });
  await fig().getByTestId('inject').click();
  assert.deepEqual(problems, []);
});

test('cancel stops the worker mid-solve and leaves the Apartment working', async () => {
  await fig().getByTestId('file').setInputFiles(CITY);
  await waitState('solving');
  await fig().getByTestId('cancel').click();
  assert.equal(await fileState(), 'cancelled');
  assert.match(await fig().getByTestId('file-status').textContent(), /Cancelled: city10000\.g2o/);
  assert.equal(await fig().getByTestId('progress').isVisible(), false);
  assert.equal(await fig().getByTestId('cancel').isVisible(), false);
  // Nothing arrives from the terminated worker.
  await page.waitForTimeout(1500);
  assert.equal(await fileState(), 'cancelled');
  await fig().getByTestId('reset').click();
  assert.equal(await readout('iterations'), 0);
  await fig().getByTestId('step').click();
  assert.equal(await readout('iterations'), 1);
  assert.deepEqual(problems, []);
});

/** Resolves after two animation frames: any redraw already asked for has landed. */
const framesLanded = () => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

test('a malformed file shows the reader\'s error with its line number, and the figure still works', async () => {
  await framesLanded(); // the previous test's last step may still be on its way to the canvas
  const before = await canvasPrint();
  await fig().getByTestId('file').setInputFiles({
    name: 'broken.g2o',
    mimeType: 'text/plain',
    buffer: Buffer.from('VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 zero 1 0 0 1 0 1\n'),
  });
  await waitState('error');
  const alert = fig().getByRole('alert');
  assert.equal(await alert.getAttribute('data-testid'), 'file-error');
  assert.equal(await alert.isVisible(), true);
  assert.match(await alert.textContent(), /^broken\.g2o: line 3: EDGE_SE2 .*'zero'/);
  assert.equal(await fig().getByTestId('progress').isVisible(), false);
  await framesLanded();
  assert.equal(await canvasPrint(), before, 'a refused file changed the canvas');
  // The controls still solve: the Apartment from dead reckoning, converged.
  await fig().getByTestId('init').selectOption('bad');
  await fig().getByTestId('init').selectOption('odometry');
  const rmse = await readout('rmse');
  assert.ok(rmse > 0.15 && rmse < 0.25, `rmse ${rmse}`);
  assert.match(await fig().locator('.status').textContent(), /^converged/);
  // A missing vertex is named on its edge's line too.
  await fig().getByTestId('file').setInputFiles({
    name: 'dangling.graph',
    mimeType: 'text/plain',
    buffer: Buffer.from('VERTEX2 0 0 0 0\nVERTEX2 1 1 0 0\n\nEDGE2 0 9 1 0 0 100 0 100 400 0 0\n'),
  });
  await page.waitForFunction(() => /line 4/.test(document.querySelector('springs-smoother').shadowRoot
    .querySelector('[data-testid=file-error]').textContent), null, { polling: 100 });
  assert.match(await alert.textContent(), /^dangling\.graph: line 4: EDGE2 names vertex 9/);
  assert.deepEqual(problems, []);
});

test('a TORO .graph dropped on the map is solved and drawn; a control keeps it shown and says so; "Back to the Apartment" brings the Apartment back', async () => {
  const apartment = await canvasPrint();
  const toro = [
    'VERTEX2 0 0 0 0', 'VERTEX2 1 1.1 0 1.5', 'VERTEX2 2 1.2 1.1 3.0', 'VERTEX2 3 0.1 1.0 -1.6',
    'EDGE2 0 1 1 0 1.5708 100 0 100 400 0 0', 'EDGE2 1 2 1 0 1.5708 100 0 100 400 0 0',
    'EDGE2 2 3 1 0 1.5708 100 0 100 400 0 0', 'EDGE2 3 0 1 0 1.5708 100 0 100 400 0 0', '',
  ].join('\n');
  const transfer = await page.evaluateHandle((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'square.graph', { type: 'text/plain' }));
    return dt;
  }, toro);
  const stage = fig().locator('.stage');
  await stage.dispatchEvent('dragover', { dataTransfer: transfer });
  await stage.dispatchEvent('drop', { dataTransfer: transfer });
  await waitState('drawn');
  assert.equal(await fig().getByRole('alert').isVisible(), false, 'the old error is cleared');
  assert.match(await fig().getByTestId('file-status').textContent(), /^square\.graph: 4 poses, 5 factors · converged/);
  assert.ok(Number(await fig().getByTestId('file-status').getAttribute('data-cost')) < 1e-3);
  assert.equal(await fig().getByTestId('file-status').getAttribute('data-certificate'), 'certified');
  assert.notEqual(await canvasPrint(), apartment);
  await fig().screenshot({ path: join(ARTIFACTS, 'w15-1-toro-square.png') });
  // The anchor prior the reader added is named on the note line.
  assert.match(await fig().getByTestId('file-notes').textContent(), /anchored the first pose \(vertex 0\)/);
  // A control does not drop the reader's graph: it says so and points at the way back.
  const shown = await canvasPrint();
  await fig().getByTestId('ellipses').click();
  await fig().getByTestId('run').click();
  await framesLanded();
  assert.equal(await fileState(), 'drawn');
  assert.equal(await canvasPrint(), shown, 'a control replaced the reader\'s graph');
  assert.match(await fig().getByTestId('file-kept').textContent(), /square\.graph stays shown.*Back to the Apartment/);
  assert.equal(await fig().getByTestId('run').textContent(), 'Run', 'a run started behind the graph');
  await fig().getByTestId('apartment').click();
  assert.equal(await fileState(), '');
  assert.equal(await fig().getByTestId('file-note').isVisible(), false);
  await fig().getByTestId('ellipses').click(); // the change made behind the graph, undone
  await page.waitForTimeout(200);
  assert.equal(await canvasPrint(), apartment);
  assert.deepEqual(problems, []);
});

test('the file row shows the parser\'s notes: skipped lines and the added anchor prior', async () => {
  await fig().getByTestId('file').setInputFiles({
    name: 'noted.g2o',
    mimeType: 'text/plain',
    buffer: Buffer.from('VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nMYSTERY 7 1 1\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n'),
  });
  await waitState('drawn');
  const notes = fig().getByTestId('file-notes');
  assert.equal(await notes.isVisible(), true);
  const text = await notes.textContent();
  assert.match(text, /skipped 1 line\(s\) tagged MYSTERY/);
  assert.match(text, /anchored the first pose \(vertex 0\)/);
  await fig().getByTestId('apartment').click();
  assert.equal(await notes.isVisible(), false);
  assert.deepEqual(problems, []);
});
