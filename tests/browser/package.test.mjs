// The path an author takes: `npm pack` the web/ package, install the tarball
// into an empty folder (offline: it has no dependencies), serve that folder,
// and load a page that embeds two figures from node_modules in Chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { mkdir, mkdtemp, readFile, readdir, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM, launchChromium } from '../../scripts/chromium.mjs';
import { serve } from '../../scripts/serve.mjs';
import { ROOT } from './launch.mjs';

const PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Two Springs figures from npm</title>
<link rel="icon" href="data:,">
<script type="module" src="node_modules/springs-figures/springs.js"></script></head>
<body>
<springs-smoother seed="42" kernel="huber" inject></springs-smoother>
<springs-kernels></springs-kernels>
</body></html>`;

test('npm pack → npm install into an empty folder → a page with two figures runs', { timeout: 180_000 }, async () => {
  assert.ok(existsSync(join(ROOT, 'web/pkg/springs_wasm_bg.wasm')), 'run scripts/build-wasm.sh first');
  const work = await mkdtemp(join(tmpdir(), 'springs-npm-'));
  const npm = (args, cwd) => execFileSync('npm', args, { cwd, encoding: 'utf8', env: { ...process.env, npm_config_update_notifier: 'false' } });
  try {
    const [packed] = JSON.parse(npm(['pack', '--json', '--pack-destination', work], join(ROOT, 'web')));
    const shipped = packed.files.map((f) => f.path);
    // What ships: the modules, the wasm with its glue and types, nothing of the page.
    for (const path of ['springs.js', 'js/figure.js', 'js/smoother.js', 'js/kernels.js', 'js/worker.js',
      'pkg/springs_wasm.js', 'pkg/springs_wasm_bg.wasm', 'pkg/springs_wasm.d.ts', 'pkg/springs_incremental_bg.wasm', 'pkg/springs_files_bg.wasm', 'package.json']) {
      assert.ok(shipped.includes(path), `${path} is in the package`);
    }
    for (const path of shipped) assert.doesNotMatch(path, /^(index\.html|styles\.css)$|\.rs$|\.map$/, `${path} should not ship`);

    // The author's empty site, with only a package.json for npm to install into.
    const site = join(work, 'site');
    await mkdir(site);
    await writeFile(join(site, 'package.json'), '{ "name": "author-site", "version": "1.0.0", "private": true }\n');
    npm(['install', '--offline', '--no-audit', '--no-fund', join(work, packed.filename)], site);
    const installed = (await readdir(join(site, 'node_modules'))).filter((n) => !n.startsWith('.'));
    assert.deepEqual(installed, ['springs-figures'], 'nothing but the package: it has no dependencies');
    const exportsMap = JSON.parse(await readFile(join(site, 'node_modules/springs-figures/package.json'), 'utf8')).exports;
    assert.equal(exportsMap['.'], './springs.js');
    assert.equal(exportsMap['./wasm'].types, './pkg/springs_wasm.d.ts');
    await writeFile(join(site, 'index.html'), PAGE);

    const server = await serve({ root: site, port: 0 });
    const profile = await mkdtemp(join(tmpdir(), 'springs-chromium-'));
    const context = await launchChromium(profile, { viewport: { width: 1000, height: 900 }, deviceScaleFactor: 1 });
    try {
      const page = context.pages()[0] ?? (await context.newPage());
      const problems = [];
      page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
      page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
      page.on('response', (r) => r.status() >= 400 && problems.push(`HTTP ${r.status()}: ${r.url()}`));
      await page.goto(`http://127.0.0.1:${server.address().port}/`, { waitUntil: 'load' });
      for (const tag of ['springs-smoother', 'springs-kernels']) {
        await page.waitForSelector(`${tag}[data-ready]`, { timeout: 60_000 });
      }
      const rmse = await page.$eval('springs-smoother', (el) => el.shadowRoot.querySelector('[data-testid=rmse]').dataset.value);
      assert.ok(Number(rmse) > 0, `w15.1's RMSE from the installed package: ${rmse}`);
      assert.deepEqual(problems, []);
    } finally {
      await context.close();
      await new Promise((ok) => server.close(ok));
      await rm(profile, { recursive: true, force: true });
    }
  } finally {
    await rm(work, { recursive: true, force: true });
  }
});
