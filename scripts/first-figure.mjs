// Measures what a reader waits for: the bundle's size (raw and gzipped) and
// the time from navigation until the first figure (w15.1) is interactive,
// i.e. its element carries `data-ready` (wasm fetched, compiled, the
// Apartment solved and the first frame drawn). Headless Chromium, a fresh
// profile (cold cache) per run, the page served from loopback; prints the
// runs and their median. Run after scripts/build-wasm.sh:
//
//   node scripts/first-figure.mjs [runs]
//
// Used by scripts/bench.sh for BENCHMARKS.md; not a test (timings are noisy).
import { existsSync, readFileSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';
import { serve } from './serve.mjs';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const WASM = join(ROOT, 'web/pkg/springs_wasm_bg.wasm');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const RUNS = Number(process.argv[2] ?? 5);
const TARGET_KB = 300;
const TARGET_MS = 300;

if (!existsSync(WASM)) {
  console.error(`no ${WASM}: run scripts/build-wasm.sh first`);
  process.exit(1);
}
if (!Number.isInteger(RUNS) || RUNS < 1 || RUNS > 100) {
  console.error(`runs must be a whole number from 1 to 100, got ${process.argv[2]}`);
  process.exit(2);
}

const bytes = readFileSync(WASM);
const gz = gzipSync(bytes, { level: 9 }).length;

// Records, in the page's own clock (0 = navigation start), when each figure
// element first gets data-ready.
const RECORDER = () => {
  window.__ready = {};
  new MutationObserver((records) => {
    for (const r of records) {
      const el = r.target;
      if (el.localName?.startsWith('springs-') && el.hasAttribute('data-ready') && !(el.localName in window.__ready)) {
        window.__ready[el.localName] = performance.now();
      }
    }
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
};

const server = await serve({ root: join(ROOT, 'web'), port: 0 });
const url = `http://127.0.0.1:${server.address().port}/`;
const runs = [];
try {
  for (let i = 0; i < RUNS; i++) {
    const profile = await mkdtemp(join(tmpdir(), 'springs-first-figure-'));
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM,
      headless: true,
      args: [
        '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
        '--disable-background-networking', '--disable-component-update', '--disable-sync',
      ],
      viewport: { width: 1100, height: 900 },
      deviceScaleFactor: 2,
    });
    try {
      const page = context.pages()[0] ?? (await context.newPage());
      await page.addInitScript(RECORDER);
      await page.goto(url, { waitUntil: 'commit' });
      await page.waitForSelector('springs-smoother[data-ready]', { timeout: 60_000 });
      const t = await page.evaluate(() => window.__ready['springs-smoother']);
      runs.push(t);
    } finally {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    }
  }
} finally {
  await new Promise((ok) => server.close(ok));
}

const sorted = [...runs].sort((a, b) => a - b);
const median = sorted[Math.floor(sorted.length / 2)];
const kb = (n) => (n / 1000).toFixed(1);
const verdict = (ok) => (ok ? 'met' : 'NOT met');
console.log(`bundle: ${bytes.length} B raw (${kb(bytes.length)} KB), ${gz} B gzipped (${kb(gz)} KB); target ≤ ${TARGET_KB} KB gzipped: ${verdict(gz <= TARGET_KB * 1000)}`);
console.log(`first figure interactive (navigation → w15.1 data-ready), ${RUNS} cold runs: ${runs.map((t) => t.toFixed(0)).join(', ')} ms`);
console.log(`median ${median.toFixed(0)} ms; target ≤ ${TARGET_MS} ms: ${verdict(median <= TARGET_MS)}`);
