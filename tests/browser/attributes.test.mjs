// Issue 17, item 5, in headless Chromium: every figure recovers from any
// refused attribute once a valid value arrives, and says what it is doing
// meanwhile. Each attribute of each of the four figures is set bad, then
// good, twice: on a new element at start-up, and on the page's running
// figure.
//
// At start-up, a refused `scene` or `seed` (the attributes w15.1's wasm
// figure is made from) leaves nothing to show: the figure says "This figure
// could not start: <why> · waiting for a valid scene or seed attribute",
// its controls disabled and its readouts empty ("—", data-value ""), and it
// starts once the value is valid. Any other refused attribute is named in
// the status line while the figure runs with the rest, and a valid value
// clears it. The boolean attributes (w15.1's `inject`, `ellipses`) have no
// bad value: present is on, absent or "false" off.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { FIGURES, openFigures } from './launch.mjs';


/**
 * Per figure: attribute, a refused value and the refusal's words, a valid
 * value, and what shows that it applied ([test id, property, expected]).
 */
const CASES = {
  'springs-smoother': [
    ['scene', 'office', /unknown scene 'office'/, 'apartment', ['rmse', 'number', true]],
    ['seed', 'x', /seed must be a whole number/, '7', ['rmse', 'number', true]],
    ['lie', '12', /lie must be between 0 and 5 m, got 12/, '2.5', ['lie', 'value', '2.5']],
    ['kernel', 'nope', /nope/, 'cauchy', ['kernel', 'value', 'cauchy']],
    ['kernel-param', '99', /must be between/, '2', ['kernel-param', 'value', '2']],
    ['init', 'sideways', /sideways/, 'bad', ['init', 'value', 'bad']],
  ],
  'springs-sparsity': [
    ['preset', 'office', /unknown preset "office"/, 'loop', ['preset', 'value', 'loop']],
    ['ordering', 'random', /random/, 'amd', ['ordering', 'value', 'amd']],
    ['step', '-1', /step must be between 0 and \d+, got -1/, '3', ['eliminated', 'data-value', '3']],
  ],
  'springs-orderings': [
    ['size', '10', /size must be/, '1000', ['size', 'value', '1000']],
    ['preset', 'office', /office/, 'loop', ['preset', 'value', 'loop']],
  ],
  'springs-kernels': [
    ['param', '50', /param must be between 0.1 and 10 σ, got 50/, '2', ['param', 'value', '2']],
    ['e', '99', /must be between/, '10', ['e', 'value', '10']],
    ['outlier', '0', /must be between/, '12', ['outlier', 'value', '12']],
    ['start', '99', /must be between/, '9', ['start', 'value', '9']],
    ['axis', 'sideways', /sideways/, 'log', ['axis', 'aria-pressed', 'true']],
    ['kernels', 'huber nope', /nope/, 'huber gm', ['kernel-gm', 'aria-pressed', 'true']],
  ],
  'springs-incremental': [
    ['speed', '7', /speed must be one of .* poses per second, got 7/, '2', ['speed', 'value', '2']],
  ],
};

let page;
let problems;
let close;

before(async () => {
  ({ page, problems, close } = await openFigures());
});

after(async () => close?.());

/** What a reader finds in the figure `selector`: its error line, status, controls and readouts. */
const look = (selector) => page.evaluate((selector) => {
  const el = document.querySelector(selector);
  const root = el.shadowRoot;
  const status = root.querySelector('p.status');
  const readouts = [...root.querySelectorAll('[role=status][data-value]')];
  return {
    ready: el.hasAttribute('data-ready'),
    error: status.querySelector('.error')?.textContent ?? null,
    status: status.textContent,
    disabled: root.querySelector('fieldset.controls').disabled,
    values: readouts.map((r) => r.dataset.value),
    texts: readouts.map((r) => r.textContent),
  };
}, selector);

/** The control or readout `id`'s `what` (a property, an attribute, or whether its data-value is a number). */
const effect = (selector, [id, what]) => page.evaluate(([selector, id, what]) => {
  const target = document.querySelector(selector).shadowRoot.querySelector(`[data-testid="${id}"]`);
  if (what === 'value') return target.value;
  if (what === 'number') return target.dataset.value !== '' && Number.isFinite(Number(target.dataset.value));
  return target.getAttribute(what);
}, [selector, id, what]);

/** Waits until the figure's status line has an error (`bad`) or none, and the figure is ready if `ready`. */
const settle = (selector, { error, ready }) => page.waitForFunction(([selector, error, ready]) => {
  const el = document.querySelector(selector);
  const hasError = Boolean(el?.shadowRoot?.querySelector('p.status .error'));
  return hasError === error && (!ready || el.hasAttribute('data-ready'));
}, [selector, error, ready], { timeout: 30_000 });

/** Waits until nothing in the figure is on its way (w15.1's bad-start row after a new seed). */
const idle = (selector) => page.waitForFunction((selector) =>
  !document.querySelector(selector).shadowRoot.querySelector('[aria-busy=true]'), selector, { timeout: 30_000 });

for (const tag of FIGURES) {
  test(`${tag}: each attribute refused at start-up is named, and a valid value starts or clears it`, async () => {
    for (const [name, bad, why, good, applied] of CASES[tag]) {
      const id = `fresh-${name}`;
      await page.evaluate(([tag, id, name, bad]) => {
        const el = document.createElement(tag);
        el.id = id;
        el.setAttribute(name, bad);
        document.querySelector('main').prepend(el); // on screen: its turn comes next
      }, [tag, id, name, bad]);
      const selector = `#${id}`;
      const madeFrom = tag === 'springs-smoother' && (name === 'scene' || name === 'seed');
      await settle(selector, { error: true, ready: !madeFrom });
      if (!madeFrom) await idle(selector); // still named once w15.1's deferred row has landed
      const refused = await look(selector);
      assert.match(refused.error, why, `${tag} ${name}="${bad}"`);
      if (madeFrom) {
        // Nothing to show: it says so, and waits.
        assert.match(refused.error, /^This figure could not start: /);
        assert.match(refused.status, /waiting for a valid scene or seed attribute$/);
        assert.equal(refused.ready, false, 'no first frame yet');
        assert.equal(refused.disabled, true, 'controls disabled meanwhile');
        assert.ok(refused.values.every((v) => v === ''), `readouts cleared: ${refused.values}`);
        assert.ok(refused.texts.every((t) => t === '—'), `readouts cleared: ${refused.texts}`);
      } else {
        // The figure runs with its defaults, the refusal named.
        assert.equal(refused.ready, true);
        assert.equal(refused.disabled, false);
      }

      await page.evaluate(([id, name, good]) => document.getElementById(id).setAttribute(name, good), [id, name, good]);
      await settle(selector, { error: false, ready: true });
      const recovered = await look(selector);
      assert.equal(recovered.disabled, false, `${tag} ${name}="${good}": controls live`);
      assert.doesNotMatch(recovered.status, /could not start|waiting/);
      assert.ok(recovered.values.some((v) => v !== ''), `${tag} ${name}="${good}": readouts shown`);
      assert.deepEqual(await effect(selector, applied), applied[2], `${tag} ${name}="${good}" applied`);
      await page.evaluate((id) => document.getElementById(id).remove(), id);
    }
    assert.deepEqual(problems, []);
  });

  test(`${tag}: each attribute refused while it runs leaves it as it was, and a valid value applies`, async () => {
    const own = `${tag}:not([id^="fresh-"])`; // the page's own figure
    for (const [name, bad, why, good, applied] of CASES[tag]) {
      await page.locator(own).scrollIntoViewIfNeeded();
      await idle(own);
      const before = await look(own);
      await page.evaluate(([own, name, bad]) => document.querySelector(own).setAttribute(name, bad), [own, name, bad]);
      await settle(own, { error: true, ready: true });
      const refused = await look(own);
      assert.match(refused.error, why, `${tag} ${name}="${bad}"`);
      assert.equal(refused.disabled, false, 'still live');
      if (tag !== 'springs-orderings') {
        // (w15.3's timings may land meanwhile.)
        assert.deepEqual(refused.values, before.values, `${tag} ${name}="${bad}" changed nothing`);
      }
      await page.evaluate(([own, name, good]) => document.querySelector(own).setAttribute(name, good), [own, name, good]);
      await settle(own, { error: false, ready: true });
      assert.deepEqual(await effect(own, applied), applied[2], `${tag} ${name}="${good}" applied`);
    }
    assert.deepEqual(problems, []);
  });
}
