// Measures w15.1's frame while the reader drags the lie slider: the page in
// headless Chromium at 1280×900 CSS px and devicePixelRatio 2 (the canvas's
// backing store is then ≈ 1916×914), the false loop closure injected, and
// for each of FRAMES lie values the figure's own work for one frame — the
// wasm render into its pixel buffer (premultiplied → straight alpha
// included), then putImageData — timed with performance.now() in the page.
// Prints p50 / p95 / max of the render, of putImageData and of the whole
// frame, the p95 against the 16 ms budget of 60 frames a second, and,
// apart, the re-solve each slider input costs before its frame (set_lie). Not a test (timings are noisy); run after scripts/build-wasm.sh:
//
//   node scripts/frame-bench.mjs [frames]
//   WEB=/old/web,/new/web node scripts/frame-bench.mjs 120   (builds compared:
//       every build's page open at once, frames alternating between them,
//       the p95s printed as ratios of the first's)
import { BUDGET_MS, builds, ms, openBuild, pct } from './frame-page.mjs';

const { webs: WEBS, frames: FRAMES } = builds(90);

/** In the page, once: the figure with the false closure in, and what a frame needs. */
const SETUP = async () => {
  const { loadWasm } = await import('./js/wasm.js');
  const el = document.querySelector('springs-smoother');
  const fig = el.figure;
  if (!fig.inject) fig.set_inject(true);
  window.__bench = { el, fig, memory: (await loadWasm()).memory, ctx: el.shadowRoot.querySelector('canvas').getContext('2d') };
  return el.backing();
};

/**
 * In the page: one frame of the drag at lie `lie`, applied as the slider's
 * input event does (set_lie, which re-solves; not timed: a drag's readouts
 * follow it separately), then timed: render (wasm) and render +
 * putImageData (the canvas).
 */
const FRAME = (lie) => {
  const { el, fig, memory, ctx } = window.__bench;
  const { w, h, dpr } = el.backing();
  const ts = performance.now();
  fig.set_lie(lie);
  const t0 = performance.now();
  fig.render(w, h, dpr);
  const t1 = performance.now();
  const px = new Uint8ClampedArray(memory.buffer, fig.pixels_ptr(), fig.pixels_len());
  ctx.putImageData(new ImageData(px, w, h), 0, 0);
  return [t1 - t0, performance.now() - t0, t0 - ts];
};

/** The page of `web` in its own browser, w15.1 ready and set up. */
async function open(web) {
  const { page, close } = await openBuild(web);
  await page.waitForSelector('springs-smoother[data-ready]', { timeout: 60_000 });
  const size = await page.evaluate(SETUP);
  return { web, page, close, ...size, render: [], frame: [], solve: [] };
}

// Every build's page is open at once and the frames alternate between them
// (frame i of each, in turn), so a busy spell of the machine falls on all.
const lieAt = (i, n) => { const t = i / (n - 1); return 5 * (t < 0.5 ? 2 * t : 2 - 2 * t); };
const results = [];
try {
  for (const web of WEBS) results.push(await open(web));
  for (const r of results) for (let i = 0; i < 10; i++) await r.page.evaluate(FRAME, lieAt(i, 10)); // warm-up
  for (let i = 0; i < FRAMES; i++) {
    for (const r of i % 2 ? [...results].reverse() : results) {
      const [render, frame, solve] = await r.page.evaluate(FRAME, lieAt(i, FRAMES));
      r.render.push(render);
      r.frame.push(frame);
      r.solve.push(solve);
    }
  }
} finally {
  for (const r of results) await r.close();
}

for (const r of results) {
  if (results.length > 1) console.log(`== ${r.web}`);
  console.log(`w15.1 frame at ${r.w} × ${r.h} device px (dpr ${r.dpr}), ${FRAMES} frames of a lie drag:`);
  console.log(`  render (wasm):          p50 ${ms(pct(r.render, 0.5))}, p95 ${ms(pct(r.render, 0.95))}, max ${ms(Math.max(...r.render))}`);
  const put = r.frame.map((f, i) => f - r.render[i]);
  console.log(`  putImageData:           p50 ${ms(pct(put, 0.5))}, p95 ${ms(pct(put, 0.95))}, max ${ms(Math.max(...put))}`);
  console.log(`  render + putImageData:  p50 ${ms(pct(r.frame, 0.5))}, p95 ${ms(pct(r.frame, 0.95))}, max ${ms(Math.max(...r.frame))}`);
  console.log(`  (not in the frame) set_lie, both rows re-solved: p50 ${ms(pct(r.solve, 0.5))}, p95 ${ms(pct(r.solve, 0.95))}`);
  const p95 = pct(r.frame, 0.95);
  console.log(`  p95 ${ms(p95)}; target ≤ ${BUDGET_MS} ms (60 frames a second): ${p95 <= BUDGET_MS ? 'met' : 'NOT met'}`);
}
if (results.length > 1) {
  const [first] = results;
  for (const r of results.slice(1)) {
    console.log(`${r.web} against ${first.web}: frame p95 × ${(pct(r.frame, 0.95) / pct(first.frame, 0.95)).toFixed(2)}`);
  }
}
