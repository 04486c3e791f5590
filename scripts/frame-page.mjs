// What scripts/frame-bench.mjs (w15.1) and scripts/figures-bench.mjs (the
// other figures) share: the builds to compare and the frame count from the
// command line, each build's page in its own headless Chromium at 1280×900
// CSS px and dpr 2, and the percentiles they print.
import { existsSync } from 'node:fs';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium } from './chromium.mjs';
import { serve } from './serve.mjs';

/** 60 frames a second. */
export const BUDGET_MS = 16;

/**
 * The builds (`WEB=/old/web,/new/web`, else the repository's web/) and the
 * frame count (argv[2], else `frames`); exits with a message when either is
 * unusable.
 */
export function builds(frames) {
  const root = fileURLToPath(new URL('../', import.meta.url));
  const webs = (process.env.WEB ?? join(root, 'web')).split(',').filter(Boolean);
  const n = Number(process.argv[2] ?? frames);
  if (!Number.isInteger(n) || n < 10 || n > 2000) {
    console.error(`frames must be a whole number from 10 to 2000, got ${process.argv[2]}`);
    process.exit(2);
  }
  for (const web of webs) {
    if (!existsSync(join(web, 'pkg/springs_wasm_bg.wasm'))) {
      console.error(`no ${join(web, 'pkg/springs_wasm_bg.wasm')}: run scripts/build-wasm.sh first`);
      process.exit(1);
    }
  }
  return { webs, frames: n };
}

/** The page of `web`, served and loaded in its own browser; `close` ends both. */
export async function openBuild(web) {
  const server = await serve({ root: web, port: 0 });
  const url = `http://127.0.0.1:${server.address().port}/`;
  const profile = await mkdtemp(join(tmpdir(), 'springs-frame-bench-'));
  const context = await launchChromium(profile, { viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const page = context.pages()[0] ?? (await context.newPage());
  await page.goto(url, { waitUntil: 'load' });
  const close = async () => {
    await context.close();
    await new Promise((ok) => server.close(ok));
    await rm(profile, { recursive: true, force: true });
  };
  return { page, close };
}

/** The `p` quantile (0–1) of `list`, nearest rank. */
export const pct = (list, p) => {
  const s = [...list].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)];
};

/** Milliseconds to one decimal. */
export const ms = (x) => `${x.toFixed(1)} ms`;
