// Measures what a reader waits for: the bundle's size (raw and gzipped) and
// the time from navigation until the first figure (w15.1) is interactive,
// i.e. its element carries `data-ready` (wasm fetched, compiled, the
// Apartment solved and the first frame drawn). Headless Chromium, a fresh
// profile (cold cache) per run, the page served from loopback; prints the
// runs and their median. Run after scripts/build-wasm.sh:
//
//   node scripts/first-figure.mjs [runs]
//   WEB=/some/copy/of/web node scripts/first-figure.mjs 7   (another build)
//   WEB=/old/web,/new/web node scripts/first-figure.mjs 9   (builds compared:
//       run i of each build back to back, in alternating order, so a busy
//       spell of the machine falls on both)
//
// Used by scripts/bench.sh for BENCHMARKS.md; not a test (timings are noisy).
//
// The page is served by scripts/serve.mjs in a process of its own, as a real
// server would be: in this process its responses wait on Playwright's event
// loop (the 1.3 MB wasm took 160–250 ms to arrive that way, ~20 ms from its
// own process). One request warms it up first, so the first run does not pay
// for a fresh Node's first file read (170–330 ms, measured at the server).
// Per run it also prints when the last script and the wasm arrived, so a
// slow run shows whether the network or the main thread was slow, and the
// time from the later of the two to data-ready: the page's own part, which a
// starved server process (a busy machine) does not move.
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { launchChromium } from './chromium.mjs';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const WEBS = (process.env.WEB ?? join(ROOT, 'web')).split(',').filter(Boolean);
const RUNS = Number(process.argv[2] ?? 5);
const TARGET_KB = 300;
const TARGET_MS = 300;

for (const web of WEBS) {
  if (!existsSync(join(web, 'pkg/springs_wasm_bg.wasm'))) {
    console.error(`no ${join(web, 'pkg/springs_wasm_bg.wasm')}: run scripts/build-wasm.sh first`);
    process.exit(1);
  }
}
if (!Number.isInteger(RUNS) || RUNS < 1 || RUNS > 100) {
  console.error(`runs must be a whole number from 1 to 100, got ${process.argv[2]}`);
  process.exit(2);
}

// Records, in the page's own clock (0 = navigation start), when each figure
// element first gets data-ready; `window.__firstReady` resolves with w15.1's.
// The run awaits that promise rather than page.waitForSelector: a selector
// wait makes Playwright parse its injected script (~300 KB) on the page's
// main thread while the page loads, which cost the page 25–45 ms (traced)
// that no reader's browser spends.
const RECORDER = () => {
  window.__ready = {};
  let first;
  window.__firstReady = new Promise((ok) => { first = ok; });
  new MutationObserver((records) => {
    for (const r of records) {
      const el = r.target;
      if (el.localName?.startsWith('springs-') && el.hasAttribute('data-ready') && !(el.localName in window.__ready)) {
        window.__ready[el.localName] = performance.now();
        if (el.localName === 'springs-smoother') first(window.__ready[el.localName]);
      }
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
};

/** scripts/serve.mjs on a free port, in its own process, serving `web`; resolves to its URL. */
function startServer(web) {
  const child = spawn(process.execPath, [join(ROOT, 'scripts/serve.mjs'), web], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  return new Promise((ok, fail) => {
    let out = '';
    child.once('error', fail);
    child.once('exit', (code) => fail(new Error(`scripts/serve.mjs exited (${code}) before listening`)));
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) ok({ child, url: m[0] });
    });
  });
}

/** When the last script and the wasm finished arriving (ms after navigation). */
const ARRIVALS = () => {
  const entries = performance.getEntriesByType('resource');
  const end = (re) => Math.max(0, ...entries.filter((e) => re.test(e.name)).map((e) => e.responseEnd));
  return { js: end(/\.js$/), wasm: end(/\.wasm$/) };
};

/** One cold run: a fresh profile, navigation → w15.1's data-ready (ms) and the arrivals. */
async function run(url) {
  const profile = await mkdtemp(join(tmpdir(), 'springs-first-figure-'));
  const context = await launchChromium(profile, { viewport: { width: 1100, height: 900 }, deviceScaleFactor: 2 });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    await page.addInitScript(RECORDER);
    await page.goto(url, { waitUntil: 'commit' });
    const ms = await page.evaluate(() => Promise.race([
      window.__firstReady,
      new Promise((_, fail) => setTimeout(() => fail(new Error('w15.1 not ready after 60 s')), 60_000)),
    ]));
    return { ms, arrived: await page.evaluate(ARRIVALS) };
  } finally {
    await context.close();
    await rm(profile, { recursive: true, force: true });
  }
}

const builds = WEBS.map((web) => ({ web, runs: [], arrivals: [] }));
const servers = [];
try {
  for (const b of builds) {
    const { child, url } = await startServer(b.web);
    servers.push(child);
    b.url = url;
    await (await fetch(url)).text(); // warm-up: the server's first response is slow
  }
  for (let i = 0; i < RUNS; i++) {
    const order = i % 2 ? [...builds].reverse() : builds;
    for (const b of order) {
      const { ms, arrived } = await run(b.url);
      b.runs.push(ms);
      b.arrivals.push(arrived);
    }
  }
} finally {
  for (const child of servers) child.kill();
}

const median = (list) => [...list].sort((x, y) => x - y)[Math.floor(list.length / 2)];
const kb = (n) => (n / 1000).toFixed(1);
const verdict = (ok) => (ok ? 'met' : 'NOT met');
for (const b of builds) {
  const bytes = readFileSync(join(b.web, 'pkg/springs_wasm_bg.wasm'));
  const gz = gzipSync(bytes, { level: 9 }).length;
  b.median = median(b.runs);
  if (builds.length > 1) console.log(`== ${b.web}`);
  console.log(`bundle: ${bytes.length} B raw (${kb(bytes.length)} KB), ${gz} B gzipped (${kb(gz)} KB); target ≤ ${TARGET_KB} KB gzipped: ${verdict(gz <= TARGET_KB * 1000)}`);
  console.log(`first figure interactive (navigation → w15.1 data-ready), ${RUNS} cold runs: ${b.runs.map((t) => t.toFixed(0)).join(', ')} ms`);
  console.log(`  last script arrived: ${b.arrivals.map((a) => a.js.toFixed(0)).join(', ')} ms; wasm arrived: ${b.arrivals.map((a) => a.wasm.toFixed(0)).join(', ')} ms`);
  // What the page did once everything had arrived: the part a busy server
  // (or network) does not decide.
  b.after = b.runs.map((t, i) => t - Math.max(b.arrivals[i].js, b.arrivals[i].wasm));
  b.afterMedian = median(b.after);
  console.log(`  after the last byte: ${b.after.map((t) => t.toFixed(0)).join(', ')} ms (median ${b.afterMedian.toFixed(0)})`);
  console.log(`median ${b.median.toFixed(0)} ms; target ≤ ${TARGET_MS} ms: ${verdict(b.median <= TARGET_MS)}`);
}
if (builds.length > 1) {
  const [first] = builds;
  for (const b of builds.slice(1)) {
    const wins = b.runs.filter((t, i) => t < first.runs[i]).length;
    const diff = (x) => `${x >= 0 ? '+' : ''}${x.toFixed(0)}`;
    console.log(`${b.web} against ${first.web}: median ${diff(b.median - first.median)} ms (after the last byte ${diff(b.afterMedian - first.afterMedian)} ms); faster in ${wins} of ${RUNS} paired runs`);
  }
}
