// Shared by the Chromium tests: the figures page served from web/ on a free
// loopback port, in Debian's headless Chromium driven by playwright-core,
// with the launch flags this machine needs (no background networking: its
// closed network refuses those connections) and every console error, page
// error, failed request and HTTP error collected in `problems`.
//
//   const { page, problems, close } = await openPage();
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CHROMIUM, launchChromium } from '../../scripts/chromium.mjs';
import { serve } from '../../scripts/serve.mjs';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));
export const ARTIFACTS = join(ROOT, 'artifacts');
export { CHROMIUM };

/** `init` (optional) runs in the page before any of its scripts (page.addInitScript). */
/** `touch`: a phone's touch screen (hasTouch, isMobile). */
export async function openPage({ path = '', viewport = { width: 1100, height: 900 }, deviceScaleFactor = 2, init = null, route = null, touch = false } = {}) {
  assert.ok(existsSync(join(ROOT, 'web/pkg/springs_wasm_bg.wasm')), 'run scripts/build-wasm.sh first');
  assert.ok(existsSync(CHROMIUM), `no Chromium at ${CHROMIUM} (apt-get install chromium)`);
  await mkdir(ARTIFACTS, { recursive: true });
  const server = await serve({ root: join(ROOT, 'web'), port: 0 });
  const base = `http://127.0.0.1:${server.address().port}/`;
  const profile = await mkdtemp(join(tmpdir(), 'springs-chromium-'));
  const context = await launchChromium(profile, { viewport, deviceScaleFactor, hasTouch: touch, isMobile: touch });
  const page = context.pages()[0] ?? (await context.newPage());
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => r.status() >= 400 && problems.push(`HTTP ${r.status()}: ${r.url()}`));
  if (init) await page.addInitScript(init);
  if (route) await route(page); // e.g. page.route(…) to delay a file
  await page.goto(base + path, { waitUntil: 'load' });
  const close = async () => {
    await context.close();
    await new Promise((ok) => server.close(ok));
    await rm(profile, { recursive: true, force: true });
  };
  return { page, problems, base, close };
}

/** The page's figures, in the chapter's order. */
export const FIGURES = ['springs-smoother', 'springs-sparsity', 'springs-orderings', 'springs-kernels', 'springs-incremental'];

/** `openPage(options)`, once every figure on it has its first frame (`data-ready`). */
export async function openFigures(options) {
  const opened = await openPage(options);
  await Promise.all(FIGURES.map((tag) => opened.page.waitForSelector(`${tag}[data-ready]`, { timeout: 60_000 })));
  return opened;
}

/**
 * Ink and colour count of every canvas in the shadow root of the first
 * element matching `selector`, and whether its backing store is crisp.
 */
export function canvasStats(page, selector) {
  return page.evaluate((selector) =>
    [...document.querySelector(selector).shadowRoot.querySelectorAll('canvas')].map((c) => {
      const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
      const colours = new Set();
      let ink = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i] < 235 || data[i + 1] < 235 || data[i + 2] < 235) ink += 1;
        if (i % 64 === 0) colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      }
      const r = c.getBoundingClientRect();
      return { w: c.width, h: c.height, cssW: r.width, cssH: r.height, ink: ink / (data.length / 4), colours: colours.size };
    }), selector);
}

/**
 * Narrows the viewport to 420 CSS px: the figure `tag` must follow its
 * container (a crisp backing store at dpr 2, narrower than before, with
 * ink) and stack (taller than wide). Screenshots it as `shot` in
 * artifacts/, then gives the viewport its width back.
 */
export async function checkNarrow(page, tag, shot) {
  const before = (await canvasStats(page, tag))[0];
  await page.setViewportSize({ width: 420, height: 900 });
  await page.waitForFunction((tag) => {
    const c = document.querySelector(tag).shadowRoot.querySelector('canvas');
    return Math.abs(c.width - 2 * c.getBoundingClientRect().width) <= 1 && c.width < 900;
  }, tag);
  const [c] = await canvasStats(page, tag);
  assert.ok(c.w < before.w && c.ink > 0.02, `narrow canvas: ${JSON.stringify(c)}`);
  assert.ok(c.h / c.w > 1, `the narrow figure stacks: ${JSON.stringify(c)}`);
  await page.locator(tag).screenshot({ path: join(ARTIFACTS, shot) });
  await page.setViewportSize({ width: 1100, height: 900 });
}
