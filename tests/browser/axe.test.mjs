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
