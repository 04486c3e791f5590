// Dark mode in headless Chromium: under prefers-color-scheme: dark every
// figure's canvas is drawn on the dark palette's background (Rust's
// springs_widgets::canvas::DARK) and its shadow CSS follows, axe-core
// still finds no serious or critical violation (contrast included), a
// change of scheme redraws at once, and a `theme` attribute (on the page
// or on one figure) overrides the scheme either way; a bad name is refused
// like any attribute.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, ROOT, FIGURES, openFigures } from './launch.mjs';

const AXE = join(ROOT, 'node_modules/axe-core/axe.min.js');
/** The palettes' backgrounds (canvas::LIGHT / DARK `background`). */
const LIGHT = [255, 255, 255];
const DARK = [0x17, 0x19, 0x1c];
const closers = [];

after(async () => {
  for (const close of closers) await close();
});

/** Each figure's canvas: the corner pixel (the figure's background), its data-theme and the stage's CSS background. */
function grounds(page) {
  return page.evaluate((tags) => Object.fromEntries(tags.map((tag) => {
    const el = document.querySelector(tag);
    const c = el.shadowRoot.querySelector('canvas');
    const px = [...c.getContext('2d').getImageData(c.width - 2, c.height - 2, 1, 1).data.slice(0, 3)];
    const stage = getComputedStyle(el.shadowRoot.querySelector('.stage')).backgroundColor;
    return [tag, { px, theme: el.dataset.theme, stage }];
  })), FIGURES);
}

/** Waits until every figure in `tags` shows `ground` at its canvas corner. */
async function waitForGround(page, tags, ground) {
  await page.waitForFunction(({ tags, ground }) => tags.every((tag) => {
    const c = document.querySelector(tag).shadowRoot.querySelector('canvas');
    const d = c.getContext('2d').getImageData(c.width - 2, c.height - 2, 1, 1).data;
    return d[0] === ground[0] && d[1] === ground[1] && d[2] === ground[2];
  }), { tags, ground }, { polling: 50, timeout: 10_000 });
}

const rgb = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

test('under prefers-color-scheme: dark every canvas and the page are dark, and axe-core passes', async () => {
  const { page, problems, close } = await openFigures({
    route: (p) => p.emulateMedia({ colorScheme: 'dark' }),
  });
  closers.push(close);
  const got = await grounds(page);
  for (const tag of FIGURES) {
    assert.deepEqual(got[tag], { px: DARK, theme: 'dark', stage: rgb(DARK) }, tag);
  }
  const body = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.equal(body, 'rgb(18, 19, 22)');
  await page.screenshot({ path: join(ARTIFACTS, 'dark-page.png') });
  await page.addScriptTag({ path: AXE });
  const found = {};
  for (const tag of FIGURES) {
    await page.locator(tag).scrollIntoViewIfNeeded();
    const v = await page.evaluate(async (tag) => {
      const { violations } = await window.axe.run({ include: [[tag]] }, { resultTypes: ['violations'] });
      return violations.filter((x) => x.impact === 'serious' || x.impact === 'critical')
        .map((x) => `${x.impact} ${x.id}: ${x.help} (${x.nodes.slice(0, 3).map((n) => JSON.stringify(n.target)).join(', ')})`);
    }, tag);
    if (v.length) found[tag] = v;
  }
  assert.deepEqual(found, {});
  assert.deepEqual(problems, []);
});

test('a change of colour scheme redraws every figure; theme attributes override it, and a bad one is refused', async () => {
  const { page, problems, close } = await openFigures();
  closers.push(close);
  await waitForGround(page, FIGURES, LIGHT);
  await page.emulateMedia({ colorScheme: 'dark' });
  await waitForGround(page, FIGURES, DARK);
  // The page forces light: everything follows, scheme or not.
  await page.evaluate(() => document.documentElement.setAttribute('theme', 'light'));
  await waitForGround(page, FIGURES, LIGHT);
  assert.equal(await page.evaluate(() => getComputedStyle(document.body).backgroundColor), 'rgb(252, 251, 248)');
  // One figure forces dark under a light page: only it.
  await page.evaluate(() => document.querySelector('springs-kernels').setAttribute('theme', 'dark'));
  await waitForGround(page, ['springs-kernels'], DARK);
  const mixed = await grounds(page);
  assert.deepEqual(mixed['springs-sparsity'].px, LIGHT);
  assert.equal(mixed['springs-kernels'].theme, 'dark');
  // A name the palettes do not know: refused with its reason, the figure keeps its palette.
  await page.evaluate(() => document.querySelector('springs-kernels').setAttribute('theme', 'sepia'));
  const status = page.locator('springs-kernels').locator('.status');
  await assert.doesNotReject(status.getByText('theme must be light or dark, got "sepia"').waitFor());
  assert.deepEqual((await grounds(page))['springs-kernels'], { px: DARK, theme: 'dark', stage: rgb(DARK) });
  // Removing the attributes hands the choice back to the scheme (dark).
  await page.evaluate(() => {
    document.querySelector('springs-kernels').removeAttribute('theme');
    document.documentElement.removeAttribute('theme');
  });
  await waitForGround(page, FIGURES, DARK);
  assert.equal(await status.getByText('theme must be').count(), 0);
  assert.deepEqual(problems, []);
});
