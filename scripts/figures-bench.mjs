// Measures the other figures' frames during their drags and animations, as
// scripts/frame-bench.mjs measures w15.1's: the page in headless Chromium at
// 1280×900 CSS px and devicePixelRatio 2, and for each figure FRAMES frames
// of its own interaction, each frame the element's own paint (the wasm
// render into its pixel buffer, straight alpha included, then
// putImageData) timed with performance.now() in the page; the change that
// precedes a frame (a re-solve, an elimination step) is applied untimed and
// reported apart.
//   w15.2 (springs-sparsity)    the elimination played step by step, the
//                                preset changed (at step 0) whenever it ends
//   w15.3 (springs-orderings)   the size slider's changes (set_size) swept
//   w15.4 (springs-kernels)     the marker dragged: e swept over 0–12 σ
//   incremental                 the drive, one pose a step
// Prints p50 / p95 / max of the frame and of the render alone for each, the
// p95 against the 16 ms budget of 60 frames a second. Not a test (timings
// are noisy); run after scripts/build-wasm.sh:
//
//   node scripts/figures-bench.mjs [frames]
//   WEB=/old/web,/new/web node scripts/figures-bench.mjs 60   (builds
//       compared: frames alternate between them, p95 ratios printed)
import { BUDGET_MS, builds, ms, openBuild, pct } from './frame-page.mjs';

const { webs: WEBS, frames: FRAMES } = builds(60);

/** The figures measured: element, name, and the change before frame i (in the page). */
const FIGURES = [
  { tag: 'springs-sparsity', name: 'w15.2 elimination' },
  { tag: 'springs-orderings', name: 'w15.3 size slider' },
  { tag: 'springs-kernels', name: 'w15.4 marker drag' },
  { tag: 'springs-incremental', name: 'incremental drive' },
];

/**
 * In the page: frame `i` of figure `tag`'s interaction: the change (untimed),
 * then the element's paint, timed, with its render timed apart.
 */
const FRAME = ([tag, i]) => {
  const el = document.querySelector(tag);
  const f = el.figure;
  const ts = performance.now();
  switch (tag) {
    case 'springs-sparsity':
      if (!f.step_forward()) {
        const presets = ['loop', 'hub', 'apartment', 'chain'];
        // A preset opens with its game finished: back to step 0, so the
        // frames that follow are the elimination's steps.
        f.set_preset(presets[(presets.indexOf(f.preset) + 1) % presets.length]);
        f.reset();
      }
      break;
    case 'springs-orderings': {
      const lo = f.min_size, hi = f.max_size;
      f.set_size(lo + ((i * 37) % (hi - lo + 1)));
      break;
    }
    case 'springs-kernels':
      f.set_e(12 * (0.5 - 0.5 * Math.cos(i / 9)));
      break;
    case 'springs-incremental':
      if (!f.step()) f.reset();
      break;
  }
  const size = el.backing();
  const render = f.render;
  let took = 0;
  f.render = (...args) => { const t = performance.now(); render.apply(f, args); took = performance.now() - t; };
  const t0 = performance.now();
  try { el.paint(size); } finally { delete f.render; }
  return [took, performance.now() - t0, t0 - ts, size.w, size.h];
};

/** The page of `web` in its own browser, every figure ready. */
async function open(web) {
  const { page, close } = await openBuild(web);
  for (const { tag } of FIGURES) {
    await page.locator(tag).scrollIntoViewIfNeeded();
    await page.waitForSelector(`${tag}[data-ready]`, { timeout: 120_000 });
  }
  // Each figure's own animations stop, so only the bench draws.
  await page.evaluate((tags) => { for (const t of tags) document.querySelector(t).stop?.(); }, FIGURES.map((f) => f.tag));
  const runs = FIGURES.map((f) => ({ ...f, render: [], frame: [], change: [], size: '' }));
  return { web, page, close, runs };
}

const results = [];
try {
  for (const web of WEBS) results.push(await open(web));
  for (const r of results) for (const f of r.runs) for (let i = 0; i < 5; i++) await r.page.evaluate(FRAME, [f.tag, i]); // warm-up
  for (let i = 0; i < FRAMES; i++) {
    for (const r of i % 2 ? [...results].reverse() : results) {
      for (const f of r.runs) {
        const [render, frame, change, w, h] = await r.page.evaluate(FRAME, [f.tag, i + 5]);
        f.render.push(render);
        f.frame.push(frame);
        f.change.push(change);
        f.size = `${w} × ${h}`;
      }
    }
  }
} finally {
  for (const r of results) await r.close();
}

for (const r of results) {
  if (results.length > 1) console.log(`== ${r.web}`);
  for (const f of r.runs) {
    const p95 = pct(f.frame, 0.95);
    console.log(`${f.name} (${f.tag}) at ${f.size} device px (dpr 2), ${FRAMES} frames:`);
    console.log(`  render (wasm):          p50 ${ms(pct(f.render, 0.5))}, p95 ${ms(pct(f.render, 0.95))}, max ${ms(Math.max(...f.render))}`);
    console.log(`  render + putImageData:  p50 ${ms(pct(f.frame, 0.5))}, p95 ${ms(p95)}, max ${ms(Math.max(...f.frame))}`);
    console.log(`  (not in the frame) the change: p50 ${ms(pct(f.change, 0.5))}, p95 ${ms(pct(f.change, 0.95))}`);
    console.log(`  p95 ${ms(p95)}; target ≤ ${BUDGET_MS} ms: ${p95 <= BUDGET_MS ? 'met' : 'NOT met'}`);
  }
}
if (results.length > 1) {
  const [first] = results;
  for (const r of results.slice(1)) {
    r.runs.forEach((f, k) => {
      console.log(`${f.name}: ${r.web} against ${first.web}: frame p95 × ${(pct(f.frame, 0.95) / pct(first.runs[k].frame, 0.95)).toFixed(2)}`);
    });
  }
}
