// Times w15.1 in the figures' own build (web/pkg, as the page loads it),
// in Node: what one reader input costs. Prints Markdown list items.
//
//   node scripts/figure-timing.mjs [ROUNDS]     (SPRINGS_PKG=DIR: another build)
//
// - construct: `new Smoother('apartment', 42)` — the scene built and solved
//   twice (from dead reckoning and from the bad start), workspaces set up;
// - one input: `set_lie` between two values — w15.1 re-solves both rows
//   with the workspaces it kept (the topology does not change);
// - one frame: `render(760, 480, 2)`.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

const rounds = Number(process.argv[2] ?? 41);
const pkg = process.env.SPRINGS_PKG
  ? new URL(`file://${process.env.SPRINGS_PKG.replace(/\/?$/, '/')}`)
  : new URL('../web/pkg/', import.meta.url);
const { initSync, Smoother } = await import(new URL('springs_wasm.js', pkg));
initSync({ module: readFileSync(new URL('springs_wasm_bg.wasm', pkg)) });

function median(f, n) {
  const t = [];
  for (let i = 0; i < n; i++) {
    const start = performance.now();
    f(i);
    t.push(performance.now() - start);
  }
  t.sort((a, b) => a - b);
  return t[Math.floor(t.length / 2)];
}

const fmt = (ms) => (ms < 1 ? ms.toFixed(3) : ms.toPrecision(3));
// Warm-up: let V8 tier the module up before anything is timed.
for (let i = 0; i < 5; i++) {
  const s = new Smoother('apartment', 42);
  s.set_lie(1.0 + i * 0.1);
  s.render(760, 480, 2);
  s.free();
}
const construct = median(() => new Smoother('apartment', 42).free(), Math.max(5, rounds >> 2));
const s = new Smoother('apartment', 42);
s.set_inject(true);
const input = median((i) => s.set_lie(i % 2 ? 1.6 : 1.2), rounds);
const frame = median(() => s.render(760, 480, 2), Math.max(5, rounds >> 2));
console.log(`w15.1 in the figures' build (Node ${process.version}, median): construct ${fmt(construct)} ms; one input (set_lie: two LM re-solves, workspaces kept) ${fmt(input)} ms; one frame 760×480 at dpr 2 ${fmt(frame)} ms`);
s.free();
