// Every figure audited by axe-core (injected from node_modules) in headless
// Chromium, on the desktop and on a 390 px touch phone: no serious or
// critical violation (contrast, names, roles, live regions).
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ROOT, FIGURES, openFigures } from './launch.mjs';

const AXE = join(ROOT, 'node_modules/axe-core/axe.min.js');
const closers = [];

after(async () => {
  for (const close of closers) await close();
});

/** axe's serious and critical violations inside `tag` (shadow DOM included), as short strings. */
async function audit(page, tag) {
  const found = await page.evaluate(async (tag) => {
    const { violations } = await window.axe.run({ include: [[tag]] }, { resultTypes: ['violations'] });
    return violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.impact} ${v.id}: ${v.help} (${v.nodes.slice(0, 3).map((n) => JSON.stringify(n.target)).join(', ')})`);
  }, tag);
  return found;
}

for (const [name, options] of [
  ['desktop 1100×900', { viewport: { width: 1100, height: 900 } }],
  ['phone 390×844 with touch', { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, touch: true }],
]) {
  test(`axe-core finds no serious or critical violation on any figure (${name})`, async () => {
    const { page, problems, close } = await openFigures(options);
    closers.push(close);
    await page.addScriptTag({ path: AXE });
    const found = {};
    for (const tag of FIGURES) {
      await page.locator(tag).scrollIntoViewIfNeeded();
      const v = await audit(page, tag);
      if (v.length) found[tag] = v;
    }
    assert.deepEqual(found, {});
    assert.deepEqual(problems, []);
  });
}

test('each figure has one polite live region for its changes (besides the hint the keys walk), announcing one summary per settled change', async () => {
  const { page, problems, close } = await openFigures();
  closers.push(close);
  // Live: aria-live polite/assertive, or role=status/alert without aria-live=off.
  const live = await page.evaluate((tags) => Object.fromEntries(tags.map((tag) => [tag,
    [...document.querySelector(tag).shadowRoot.querySelectorAll('[role=status], [role=alert], [aria-live]')]
      .filter((el) => el.getAttribute('aria-live') !== 'off' && el.getAttribute('role') !== 'alert')
      .map((el) => el.dataset.testid ?? el.className)])), FIGURES);
  // The hint line stays live too: it reads what the arrow keys walk to, a
  // reader's own move, not a change of the figure.
  assert.deepEqual(live, {
    'springs-smoother': ['hint', 'file-status', 'announce'],
    'springs-sparsity': ['hint', 'announce'],
    'springs-orderings': ['hint', 'announce'],
    'springs-kernels': ['live', 'announce'],
    'springs-incremental': ['hint', 'announce'],
  });
  const fig = page.locator('springs-smoother');
  const announce = fig.getByTestId('announce');
  // The start-up's own announcement lands first (700 ms after the first frame's sync).
  await page.waitForFunction(() => document.querySelector('springs-smoother').shadowRoot
    .querySelector('[data-testid=announce]').textContent !== '', null, { polling: 100 });
  await page.waitForTimeout(1000);
  // Many slider ticks: one announcement, after the last, naming the settled numbers.
  const writes = await page.evaluate(() => {
    const el = document.querySelector('springs-smoother').shadowRoot.querySelector('[data-testid=announce]');
    window.springsAnnounced = [];
    new MutationObserver(() => window.springsAnnounced.push(el.textContent))
      .observe(el, { childList: true, characterData: true, subtree: true });
    return window.springsAnnounced.length;
  });
  assert.equal(writes, 0);
  // The lie matters only with the false loop closure in: put it in, then tick the lie.
  await fig.getByTestId('inject').click();
  const lie = fig.getByTestId('lie');
  await lie.focus();
  for (let i = 0; i < 8; i += 1) await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(1500);
  const said = await page.evaluate(() => window.springsAnnounced);
  assert.equal(said.length, 1, `announcements: ${JSON.stringify(said)}`);
  const rmse = Number(await fig.getByTestId('rmse').getAttribute('data-value')).toFixed(3);
  assert.match(said[0], new RegExp(`^Trajectory RMSE ${rmse.replace('.', '\\.')} m, J [\\d.]+\\. converged.* after \\d+ LM trials`));
  assert.equal(await announce.textContent(), said[0]);
  await fig.getByTestId('inject').click();
  assert.deepEqual(problems, []);
});
