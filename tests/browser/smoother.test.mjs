// w15.1, the loop-closure smoother, in headless Chromium on the figures
// page: it tells the chapter's story through its DOM contract — the clean
// RMSE, a false loop closure, the robust kernels that stop listening to it,
// the keyboard, hover, a refused attribute, run, and a narrow container.
// Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, openFigures } from './launch.mjs';


let page;
let close;
let problems = [];

before(async () => {
  ({ page, problems, close } = await openFigures());
});

after(async () => {
  await close?.();
});

const smoother = () => page.locator('springs-smoother');
const readout = async (id) => Number(await smoother().getByTestId(id).getAttribute('data-value'));
/** Waits until readout `id` differs from `before`, returns the new value. */
async function changed(id, before) {
  await page.waitForFunction(
    ([id, before]) => {
      const v = document.querySelector('springs-smoother').shadowRoot
        .querySelector(`[data-testid="${id}"]`).dataset.value;
      return v !== '' && Number(v) !== before;
    },
    [id, before],
    { timeout: 10_000 },
  );
  return readout(id);
}

/** The RMSE with the false closure out, read by toggling inject off and on again. */
async function cleanOf(inject) {
  const injected = (want) => page.waitForFunction(
    (want) => (document.querySelector('springs-smoother').shadowRoot
      .querySelector('[data-testid="false-weight"]').dataset.value !== '') === want,
    want,
    { timeout: 10_000 },
  );
  await inject.click();
  await injected(false);
  const clean = await readout('rmse');
  await inject.click();
  await injected(true);
  return clean;
}

test('w15.1: rmse near 0.2, inject raises it threefold, Geman–McClure brings it back', async () => {
  const fig = smoother();
  for (const id of ['rmse', 'landmark-rmse', 'drift', 'cost', 'iterations', 'false-weight', 'false-sigma']) {
    const el = fig.getByTestId(id);
    assert.equal(await el.getAttribute('role'), 'status', id);
    assert.notEqual(await el.getAttribute('data-value'), null, id);
  }
  const clean = await readout('rmse');
  assert.ok(clean > 0.15 && clean < 0.25, `clean RMSE ${clean} is not near 0.2`);
  assert.equal(await fig.getByTestId('false-weight').getAttribute('data-value'), '');
  // The certificate's verdict on the Apartment under least squares: its
  // sightings eliminated into the pose graph, the map certified (issue 21).
  const certificate = fig.getByTestId('certificate');
  const verdict = (want) => page.waitForFunction((want) => document.querySelector('springs-smoother').shadowRoot
    .querySelector('[data-testid=certificate]').dataset.value === want, want, { timeout: 20_000, polling: 100 });
  await verdict('certified');
  assert.match(await certificate.textContent(), /^Certificate of global optimality: certified: no map has J below \d+\.\d+, and this one has J = /);

  const inject = fig.getByTestId('inject');
  assert.equal(await inject.getAttribute('aria-pressed'), 'false');
  await inject.click();
  const injected = await changed('rmse', clean);
  assert.equal(await inject.getAttribute('aria-pressed'), 'true');
  assert.ok(injected >= 3 * clean, `inject raised RMSE from ${clean} to only ${injected}`);
  assert.equal(await readout('false-weight'), 1);
  await fig.screenshot({ path: join(ARTIFACTS, 'w15-1-injected.png') });

  assert.deepEqual(
    await fig.getByTestId('kernel').locator('option').evaluateAll((os) => os.map((o) => o.value)),
    ['l2', 'huber', 'cauchy', 'gm', 'dcs', 'gnc-gm'],
  );
  await fig.getByTestId('kernel').selectOption('gm');
  const gm = await changed('rmse', injected);
  assert.ok(gm < injected / 2, `Geman–McClure RMSE ${gm} vs least squares' ${injected}`);
  assert.ok((await readout('false-weight')) < 0.01);
  assert.ok((await readout('false-sigma')) > 10);
  // A robust kernel is outside least squares: the certificate says so.
  await verdict('not-certifiable');
  assert.match(await certificate.textContent(), /robust kernel/);
  await fig.screenshot({ path: join(ARTIFACTS, 'w15-1-geman-mcclure.png') });
  // Back near its own clean map (GM on every factor: not least squares' map).
  const gmClean = await cleanOf(inject);
  assert.ok(Math.abs(gm - gmClean) <= 0.1 * gmClean, `Geman–McClure RMSE ${gm} vs its clean ${gmClean}`);
  assert.deepEqual(problems, []);
});

test('w15.1: the robustness ladder — dcs and gnc-gm each bring rmse back near the clean value', async () => {
  const fig = smoother();
  const inject = fig.getByTestId('inject');
  await fig.getByTestId('kernel').selectOption('l2');
  if ((await inject.getAttribute('aria-pressed')) === 'true') await inject.click();
  const l2Clean = await readout('rmse');
  await inject.click();
  let previous = await changed('rmse', l2Clean);
  // Measured natively (scenes/examples/robustness.rs; RMSE m, clean / with
  // the lie): L2 0.202 / 0.764, DCS 0.137 / 0.137, GNC-GM 0.186 / 0.186;
  // each against its own clean map.
  for (const kernel of ['dcs', 'gnc-gm']) {
    await fig.getByTestId('kernel').selectOption(kernel);
    const rmse = await changed('rmse', previous);
    const clean = await cleanOf(inject);
    assert.ok(Math.abs(rmse - clean) <= 0.1 * clean, `${kernel}: RMSE ${rmse} vs clean ${clean}`);
    assert.ok(Math.abs((await readout('bad-rmse')) - clean) <= 0.1 * clean, `${kernel} from the bad start`);
    assert.ok((await readout('false-weight')) < 1e-4, `${kernel}: the false closure still pulls`);
    previous = rmse;
    if (kernel === 'dcs') {
      assert.equal(await fig.locator('label[for=kernel-param]').textContent(), 'Kernel Φ');
      assert.match(await fig.locator('output[for=kernel-param]').textContent(), /σ²$/);
    }
  }
  await fig.screenshot({ path: join(ARTIFACTS, 'w15-1-gnc-gm.png') });
  // GNC steps one stage at a time: least squares first, the lie at full weight.
  await fig.getByTestId('reset').click();
  assert.match(await fig.locator('.status').textContent(), /before GNC's least-squares stage/);
  await fig.getByTestId('step').click();
  assert.equal(await readout('false-weight'), 1);
  assert.match(await fig.locator('.status').textContent(), /^GNC: 1 stage solved \(last μ = ∞, least squares\)/);
  await fig.getByTestId('step').click();
  assert.match(await fig.locator('.status').textContent(), /^GNC: 2 stages solved/);
  assert.ok((await readout('false-weight')) < 1);
  assert.deepEqual(problems, []);
});

test('w15.1: keyboard — controls operate, the canvas names springs', async () => {
  const fig = smoother();
  await fig.getByTestId('kernel').selectOption('l2');
  const inject = fig.getByTestId('inject');
  if ((await inject.getAttribute('aria-pressed')) === 'true') {
    await inject.focus();
    await page.keyboard.press('Space');
  }
  assert.equal(await inject.getAttribute('aria-pressed'), 'false');
  await inject.focus();
  await page.keyboard.press('Enter');
  assert.equal(await inject.getAttribute('aria-pressed'), 'true');
  // The lie slider follows the arrow keys, live.
  const lie = fig.getByTestId('lie');
  const sigma = await readout('false-sigma');
  await lie.focus();
  await page.keyboard.press('ArrowRight');
  assert.equal(await lie.inputValue(), '1.7');
  assert.notEqual(await changed('false-sigma', sigma), sigma);
  // Tab into the canvas from the page: it names the tensest spring.
  await fig.locator('canvas').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  const hint = await fig.locator('.hint').textContent();
  assert.match(hint, /false loop closure .*e = [\d.]+σ/);
  await fig.screenshot({ path: join(ARTIFACTS, 'w15-1-keyboard-focus.png') });
  await page.keyboard.press('Escape');
  // Step from the start with the keyboard.
  await fig.getByTestId('reset').focus();
  await page.keyboard.press('Enter');
  assert.equal(await readout('iterations'), 0);
  await fig.getByTestId('step').focus();
  await page.keyboard.press('Enter');
  await page.keyboard.press('Enter');
  assert.equal(await readout('iterations'), 2);
});

test('w15.1: hovering a spring names it', async () => {
  const fig = smoother();
  const box = await fig.locator('canvas').boundingBox();
  let named = '';
  // Sweep the map on a coarse grid until the pointer is on a spring.
  outer: for (let y = 0.2; y < 0.95; y += 0.05) {
    for (let x = 0.05; x < 0.7; x += 0.025) {
      await page.mouse.move(box.x + box.width * x, box.y + box.height * y);
      named = (await fig.locator('.hint').textContent()) ?? '';
      if (named.startsWith('Spring:')) break outer;
    }
  }
  assert.match(named, /^Spring: .+e = [\d.]+σ/);
  await fig.screenshot({ path: join(ARTIFACTS, 'w15-1-hover.png') });
  await page.mouse.move(0, 0);
  assert.match(await fig.locator('.hint').textContent(), /^Hover a spring/);
});

test('w15.1: a bad attribute value is refused with its message, not a crash', async () => {
  const fig = smoother();
  await fig.evaluate((el) => el.setAttribute('lie', '12'));
  assert.match(await fig.locator('.status').textContent(), /lie must be between 0 and 5 m, got 12/);
  await fig.evaluate((el) => el.setAttribute('lie', '1.6'));
  assert.doesNotMatch(await fig.locator('.status').textContent(), /must be/);
  assert.equal(await fig.getByTestId('lie').inputValue(), '1.6');
  assert.deepEqual(problems, []);
});

test('w15.1: run animates one LM trial at a time, or jumps with reduced motion', async () => {
  const fig = smoother();
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await fig.getByTestId('run').click();
  await page.waitForTimeout(100);
  const early = await readout('iterations');
  await page.waitForFunction(
    () => document.querySelector('springs-smoother').shadowRoot.querySelector('[data-testid=run]').textContent === 'Run',
    null,
    { timeout: 30_000 },
  );
  const final = await readout('iterations');
  assert.ok(early < final, `run did not animate: ${early} then ${final}`);

  await page.emulateMedia({ reducedMotion: 'reduce' });
  await fig.getByTestId('reset').click();
  assert.equal(await readout('iterations'), 0);
  await fig.getByTestId('run').click();
  assert.equal(await readout('iterations'), final);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
});

test('w15.1: the canvas follows its container', async () => {
  await page.setViewportSize({ width: 420, height: 900 });
  await page.waitForFunction(() => {
    const c = document.querySelector('springs-smoother').shadowRoot.querySelector('canvas');
    return Math.abs(c.width - 2 * c.getBoundingClientRect().width) <= 1 && c.width < 900;
  });
  await page.screenshot({ path: join(ARTIFACTS, 'figures-page-narrow.png'), fullPage: true });
  await page.setViewportSize({ width: 1100, height: 900 });
  assert.deepEqual(problems, []);
});
