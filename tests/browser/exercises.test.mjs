// The chapter's exercises that name a figure, done as a student would do
// them: on the real page in headless Chromium, through the DOM contract
// only (controls by data-testid, numbers by data-value). Each test is named
// after its exercise; what it checks is what the exercise asks the student
// to find. Exercise 5 also logs the robustness table (Huber, GM, GNC-GM;
// odometry start / bad start; lies 0.2–5 m).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { ARTIFACTS, openFigures } from './launch.mjs';

let page;
let problems;
let close;

before(async () => {
  ({ page, problems, close } = await openFigures());
});

after(async () => close?.());

const figure = (tag) => page.locator(tag);
/** A readout's number, `null` while it is empty. */
async function value(tag, id) {
  const v = await figure(tag).getByTestId(id).getAttribute('data-value');
  return v === '' || v === null ? null : Number(v);
}
/** Two frames: a control's change has been applied and the readouts refreshed. */
const settle = () => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

test('exercise 3: Huber\'s weight, from stationarity — w15.4 at 30σ', async () => {
  const tag = 'springs-kernels';
  const f = figure(tag);
  await f.scrollIntoViewIfNeeded();
  await f.getByTestId('param').fill('1');
  await f.getByTestId('e').fill('30');
  await settle();
  // The chapter's table of kernels, w = ρ′(e)/e, at e = 30 and k = c = 1.
  const e = 30;
  const want = { huber: Math.min(1, 1 / e), cauchy: 1 / (1 + e * e), gm: 1 / (1 + e * e) ** 2 };
  for (const [k, w] of Object.entries(want)) {
    const got = await value(tag, `weight-${k}`);
    assert.ok(Math.abs(got - w) <= 1e-12 * w, `weight-${k} at 30σ: ${got}, the table says ${w}`);
  }
  // Which still moves the map, relative to a 1σ inlier: the influence e·w.
  const at30 = {};
  for (const k of ['l2', 'huber', 'cauchy', 'gm']) at30[k] = await value(tag, `influence-${k}`);
  await f.getByTestId('e').fill('1');
  await settle();
  const inlier = await value(tag, 'influence-l2');
  assert.equal(inlier, 1);
  assert.equal(at30.l2 / inlier, 30, 'L2 is unbounded: thirty times an inlier');
  assert.ok(Math.abs(at30.huber / inlier - 1) < 1e-12, 'Huber saturates at k: as hard as a 1σ inlier, forever');
  assert.ok(at30.cauchy / inlier < 0.05 && at30.gm / inlier < 1e-4, JSON.stringify(at30));
  assert.ok(at30.gm < at30.cauchy && at30.cauchy < at30.huber, JSON.stringify(at30));
  await f.getByTestId('e').fill('30');
  assert.deepEqual(problems, []);
});

test('exercise 4: which ordering wins? — w15.2, loop graph then hub', async () => {
  const tag = 'springs-sparsity';
  const f = figure(tag);
  await f.scrollIntoViewIfNeeded();
  // The figure opens where the exercise starts, not on the hub with its answer showing.
  assert.equal(await f.getByTestId('preset').inputValue(), 'loop');
  const nnz = async (preset, ordering) => {
    await f.getByTestId('preset').selectOption(preset);
    await f.getByTestId('ordering').selectOption(ordering);
    await settle();
    return { nnz: await value(tag, 'nnz-l'), fill: await value(tag, 'fill') };
  };
  // The loop graph: each landmark is seen by two or three consecutive poses,
  // so eliminating it first costs a small clique; the rule of thumb holds.
  const loopLf = await nnz('loop', 'landmarks-first');
  const loopCh = await nnz('loop', 'chronological');
  assert.ok(loopLf.nnz < loopCh.nnz, `loop: landmarks first ${loopLf.nnz} vs chronological ${loopCh.nnz}`);
  // One landmark seen by all: eliminating it first welds every pose into one
  // clique. The chapter: hub first 351 and twenty fill edges, hub last 216 and five.
  const hubLf = await nnz('hub', 'landmarks-first');
  const hubCh = await nnz('hub', 'chronological');
  assert.deepEqual(hubLf, { nnz: 351, fill: 20 });
  assert.deepEqual(hubCh, { nnz: 216, fill: 5 });
  assert.ok(hubLf.nnz > hubCh.nnz, 'on the hub the rule fails');
  console.log(`exercise 4 in Chromium: loop landmarks-first ${loopLf.nnz}/${loopLf.fill} vs chronological ${loopCh.nnz}/${loopCh.fill}; hub ${hubLf.nnz}/${hubLf.fill} vs ${hubCh.nnz}/${hubCh.fill}`);
  await f.screenshot({ path: join(ARTIFACTS, 'exercise-4-hub.png') });
  await f.getByTestId('preset').selectOption('loop');
  assert.deepEqual(problems, []);
});

test('exercise 5: where robustness runs out — w15.1, Huber doubles, Geman–McClure fails from the bad start, GNC does not', async () => {
  const tag = 'springs-smoother';
  const f = figure(tag);
  await f.scrollIntoViewIfNeeded();
  const inject = f.getByTestId('inject');
  const setInject = async (on) => {
    if ((await inject.getAttribute('aria-pressed')) !== String(on)) await inject.click();
    await settle();
  };
  const setKernel = async (k) => {
    await f.getByTestId('kernel').selectOption(k);
    await settle();
  };
  const setLie = async (m) => {
    await f.getByTestId('lie').fill(String(m));
    await page.waitForFunction(
      (text) => document.querySelector('springs-smoother').shadowRoot.querySelector('output[for=lie]').textContent === text,
      `${m.toFixed(1)} m`,
    );
    await settle();
  };
  /** The readouts a student writes down: both rows' RMSE and switched-off springs. */
  const read = async () => ({
    rmse: await value(tag, 'rmse'),
    bad: await value(tag, 'bad-rmse'),
    off: await value(tag, 'switched-off'),
    badOff: await value(tag, 'bad-switched-off'),
  });
  /** Each back end's clean RMSE: the same kernel, the false closure out. */
  const clean = async (k) => {
    await setKernel(k);
    await setInject(false);
    const r = await read();
    await setInject(true);
    return r.rmse;
  };
  /** Raises the lie from 0 in the slider's 0.1 m steps until `failed(readouts)`. */
  const raise = async (failed) => {
    for (let i = 0; i <= 50; i += 1) {
      const lie = i / 10;
      await setLie(lie);
      const r = await read();
      if (failed(r)) return { lie, ...r };
    }
    return null;
  };
  assert.equal(await f.getByTestId('kernel-param').inputValue(), '1');
  assert.equal(await f.getByTestId('init').inputValue(), 'odometry');

  const huberClean = await clean('huber');
  const huber = await raise((r) => r.rmse >= 2 * huberClean);
  assert.ok(huber, 'Huber never doubled up to 5 m');
  assert.ok(huber.lie > 0, 'Huber doubled with no lie at all');
  // Convex: the bad start changes nothing.
  assert.ok(Math.abs(huber.bad - huber.rmse) <= 0.01 * huber.rmse, JSON.stringify(huber));

  const gmClean = await clean('gm');
  const gm = await raise((r) => r.bad >= 2 * gmClean);
  assert.ok(gm, 'Geman–McClure from the bad start never failed up to 5 m');
  assert.ok(gm.lie > huber.lie, `GM failed at ${gm.lie} m, before Huber doubled at ${huber.lie} m`);
  // From dead reckoning it still ignores the lie; from the bad start it
  // trusts the lie and switches off the springs that disagree with it.
  assert.ok(Math.abs(gm.rmse - gmClean) <= 0.1 * gmClean, JSON.stringify({ gm, gmClean }));
  assert.ok(gm.badOff > gm.off, JSON.stringify(gm));
  console.log(`exercise 5 in Chromium: Huber doubles at ${huber.lie.toFixed(1)} m (${huber.rmse} vs clean ${huberClean}); GM fails from the bad start at ${gm.lie.toFixed(1)} m (${gm.bad}, ${gm.badOff} springs switched off, vs clean ${gmClean})`);
  await f.screenshot({ path: join(ARTIFACTS, 'exercise-5-gm-bad-start.png') });

  // The pitch for graduated non-convexity: same lie, same bad start, the clean map.
  const gncClean = await clean('gnc-gm');
  const gnc = await read();
  assert.ok(Math.abs(gnc.bad - gncClean) <= 0.1 * gncClean, JSON.stringify({ gnc, gncClean }));

  // The robustness table, as the reader sees it (RMSE, m: odometry start / bad start).
  const dcsClean = await clean('dcs'); // reported beside
  const table = {};
  const lines = [`clean: Huber ${huberClean}, GM ${gmClean}, GNC-GM ${gncClean}, DCS ${dcsClean}`];
  for (const k of ['huber', 'gm', 'gnc-gm', 'dcs']) {
    await setKernel(k);
    table[k] = {};
    const cells = [];
    for (const lie of [0.2, 1.0, 1.6, 3, 5]) {
      await setLie(lie);
      const r = await read();
      table[k][lie] = r;
      cells.push(`${lie} m: ${r.rmse.toFixed(3)} / ${r.bad.toFixed(3)} (${r.off} / ${r.badOff} off)`);
    }
    lines.push(`${k}: ${cells.join(' | ')}`);
  }
  console.log(`exercise 5 table in Chromium (RMSE m, odometry start / bad start):\n${lines.join('\n')}`);
  // At the chapter's lie: Huber's rows agree, GM's bad row fails, GNC's does not.
  const h = table.huber[1.6];
  assert.ok(Math.abs(h.rmse - h.bad) <= 0.01 * h.rmse, JSON.stringify(h));
  const g = table.gm[1.6];
  assert.ok(Math.abs(g.rmse - gmClean) <= 0.1 * gmClean && g.bad >= 2 * gmClean, JSON.stringify(g));
  const n = table['gnc-gm'][1.6];
  assert.ok(Math.abs(n.bad - gncClean) <= 0.1 * gncClean, JSON.stringify(n));
  await setKernel('l2');
  await setLie(1.6);
  await setInject(false);
  assert.deepEqual(problems, []);
});

test('exercise 7: ordering, measured — w15.3\'s exponents on the synthetic loop', async () => {
  const tag = 'springs-orderings';
  const f = figure(tag);
  await f.scrollIntoViewIfNeeded();
  const compared = ['min-degree', 'chronological', 'landmarks-first'];
  await f.getByTestId('preset').selectOption('synthetic');
  /** nnz(L) per ordering at `poses`, once the figure shows that size. */
  const at = async (poses) => {
    await f.getByTestId('size').fill(String(poses));
    await page.waitForFunction(
      (text) => document.querySelector('springs-orderings').shadowRoot.querySelector('output').textContent === text,
      `${poses} poses`,
    );
    await settle();
    return Object.fromEntries(await Promise.all(compared.map(async (o) => [o, await value(tag, `nnz-l-${o}`)])));
  };
  const n500 = await at(500);
  assert.ok(n500['min-degree'] < n500.chronological && n500['min-degree'] <= n500['landmarks-first'], JSON.stringify(n500));
  // The student's own log–log fit, from the size control's readouts.
  const sizes = [250, 500, 1000, 2000];
  const points = [];
  for (const n of sizes) points.push([n, await at(n)]);
  const slope = (o) => {
    const xy = points.map(([n, r]) => [Math.log(n), Math.log(r[o])]);
    const mx = xy.reduce((s, p) => s + p[0], 0) / xy.length;
    const my = xy.reduce((s, p) => s + p[1], 0) / xy.length;
    const sxy = xy.reduce((s, p) => s + (p[0] - mx) * (p[1] - my), 0);
    const sxx = xy.reduce((s, p) => s + (p[0] - mx) ** 2, 0);
    return sxy / sxx;
  };
  // The figure's fitted exponents, over its own sweep.
  await page.waitForFunction((ids) => {
    const root = document.querySelector('springs-orderings').shadowRoot;
    return ids.every((id) => root.querySelector(`[data-testid="${id}"]`)?.dataset.value);
  }, compared.map((o) => `exponent-${o}`), { timeout: 120_000 });
  const fitted = {};
  const mine = {};
  for (const o of compared) {
    fitted[o] = await value(tag, `exponent-${o}`);
    mine[o] = slope(o);
  }
  console.log(`exercise 7 in Chromium: nnz(L) at 500 poses ${JSON.stringify(n500)}; exponents, the figure's ${JSON.stringify(fitted)}, a student's fit over ${sizes} ${JSON.stringify(mine)}`);
  for (const o of compared) {
    assert.ok(Math.abs(fitted[o] - mine[o]) < 0.25, `${o}: figure ${fitted[o]} vs fit ${mine[o]}`);
  }
  // Minimum degree is linear in the size; chronological is not.
  assert.ok(Math.abs(fitted['min-degree'] - 1) < 0.15, JSON.stringify(fitted));
  assert.ok(fitted.chronological > fitted['min-degree'] + 0.3, JSON.stringify(fitted));
  // Every ordering solves to the same answer.
  assert.ok((await value(tag, 'max-diff')) < 1e-8);
  await f.screenshot({ path: join(ARTIFACTS, 'exercise-7-synthetic.png') });
  assert.deepEqual(problems, []);
});
