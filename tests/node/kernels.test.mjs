// Loads the built package (web/pkg, from scripts/build-wasm.sh) in Node and
// drives w15.4 through the same API the page uses.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import { load } from './pkg.mjs';

const { Kernels, memory } = await load('springs_wasm');

/** An 8-bit RGBA, non-interlaced PNG (what the widgets' goldens are) → { width, height, data }. */
function decodePng(bytes) {
  let at = 8;
  let width = 0;
  let height = 0;
  const idat = [];
  while (at < bytes.length) {
    const len = bytes.readUInt32BE(at);
    const type = bytes.toString('latin1', at + 4, at + 8);
    const body = bytes.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      assert.deepEqual([...body.subarray(8, 13)], [8, 6, 0, 0, 0], 'golden must be 8-bit RGBA');
    } else if (type === 'IDAT') idat.push(body);
    at += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * 4;
  const data = new Uint8Array(stride * height);
  for (let y = 0; y < height; y += 1) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x += 1) {
      const a = x >= 4 ? data[y * stride + x - 4] : 0;
      const b = y > 0 ? data[(y - 1) * stride + x] : 0;
      const c = x >= 4 && y > 0 ? data[(y - 1) * stride + x - 4] : 0;
      const p = a + b - c;
      const [pa, pb, pc] = [Math.abs(p - a), Math.abs(p - b), Math.abs(p - c)];
      const paeth = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      const pred = [0, a, b, (a + b) >> 1, paeth][filter];
      data[y * stride + x] = (line[x] + pred) & 0xff;
    }
  }
  return { width, height, data };
}

const relClose = (got, want, tol, what) =>
  assert.ok(Math.abs(got - want) <= tol * Math.abs(want), `${what}: ${got}, expected ${want}`);

test('exercise 3: at e = 30σ with k = c = 1, w = 1, 1/30, 1/901, 1/901²', () => {
  const k = new Kernels();
  assert.equal(k.e, 30);
  assert.equal(k.param, 1);
  assert.equal(k.weight('l2'), 1);
  relClose(k.weight('huber'), 1 / 30, 1e-12, 'Huber');
  relClose(k.weight('cauchy'), 1 / 901, 1e-12, 'Cauchy');
  relClose(k.weight('gm'), 1 / (901 * 901), 1e-12, 'Geman–McClure');
  // ρ′ = e·w for every kernel, and ρ of L2 is e²/2.
  for (const name of Kernels.kernel_names()) {
    relClose(k.influence(name), 30 * k.weight(name), 1e-12, `influence of ${name}`);
  }
  relClose(k.rho('l2'), 450, 1e-12, 'ρ of L2');
  assert.equal(Kernels.format(1 / (901 * 901)), '1.23×10⁻⁶');
  assert.deepEqual(Kernels.kernel_names(), ['l2', 'huber', 'cauchy', 'gm', 'dcs', 'tls']);
  assert.equal(Kernels.kernel_label('gm'), 'Geman–McClure');
  k.free();
});

test('the marker and the parameter move every readout', () => {
  const k = new Kernels();
  assert.equal(k.set_e(2), 2);
  relClose(k.weight('huber'), 1 / 2, 1e-12, 'Huber at 2σ');
  k.set_param(2);
  assert.equal(k.weight('huber'), 1, 'inside k the weight is 1');
  relClose(k.weight('cauchy'), 1 / (1 + 1), 1e-12, 'Cauchy at e = c');
  k.free();
});

test('Geman–McClure has two minima; IRLS from the bad start stays on the outlier, GNC does not', () => {
  const k = new Kernels();
  assert.equal(k.outlier, 12);
  assert.equal(k.start, 9);
  const gm = k.minima('gm');
  assert.equal(gm.length, 2, `GM minima ${[...gm]}`);
  assert.ok(Math.abs(gm[0]) < 0.5 && Math.abs(gm[1] - 12) < 0.5, `GM minima ${[...gm]}`);
  for (const convex of ['l2', 'huber']) assert.equal(k.minima(convex).length, 1, convex);
  // Cauchy is not convex: a shallow second minimum just short of the outlier.
  const cauchy = k.minima('cauchy');
  assert.equal(cauchy.length, 2, `Cauchy minima ${[...cauchy]}`);
  assert.ok(cauchy[1] > 10 && cauchy[1] < 12, `Cauchy minima ${[...cauchy]}`);
  assert.ok(Math.abs(k.estimate - 12) < 0.1, `IRLS from 9σ: ${k.estimate}`);
  // From a good start the same kernel finds the inliers.
  k.set_start(1);
  assert.ok(Math.abs(k.estimate) < 0.5, `IRLS from 1σ: ${k.estimate}`);
  k.set_start(9);
  assert.equal(k.gnc_frame, undefined);
  let frames = 0;
  while (k.gnc_step()) frames += 1;
  assert.ok(frames > 2, `GNC took ${frames} frames`);
  assert.equal(k.gnc_frame, k.gnc_frames - 1);
  assert.ok(Math.abs(k.estimate) < 0.5, `GNC from 9σ: ${k.estimate}`);
  assert.match(k.describe(), /^Geman–McClure: 2 minima of C\(x\).*GNC frame/);
  k.gnc_off();
  assert.ok(Math.abs(k.estimate - 12) < 0.1);
  k.gnc_finish();
  assert.ok(Math.abs(k.estimate) < 0.5);
  // Moving the start turns GNC's frames off.
  k.set_start(8);
  assert.equal(k.gnc_frame, undefined);
  k.free();
});

test('bad input throws with a message that says what was expected', () => {
  const k = new Kernels();
  assert.throws(() => k.set_param(50), { message: 'param must be between 0.1 and 10 σ, got 50' });
  assert.throws(() => k.set_param(NaN), /param must be between 0.1 and 10 σ, got NaN/);
  assert.throws(() => k.set_e(41), /e must be between 0 and 40 σ, got 41/);
  assert.throws(() => k.set_outlier(0), /outlier must be between 2 and 38 σ, got 0/);
  assert.throws(() => k.set_start(-7), /start must be between -6 and 42 σ, got -7/);
  assert.throws(() => k.set_kernel('tukey', true), /kernel must be one of l2, huber, cauchy, gm, dcs, tls, got 'tukey'/);
  assert.throws(() => k.weight('tukey'), /got 'tukey'/);
  assert.throws(() => k.set_axis('semilog'), /axis must be 'linear' or 'log', got 'semilog'/);
  assert.throws(() => k.nudge('param', 1), /nudge target must be/);
  assert.throws(() => k.render(0, 10, 1), /canvas must be between 1 and/);
  // Still usable, and unchanged, after every refusal.
  assert.equal(k.param, 1);
  assert.equal(k.e, 30);
  k.set_kernel('tls', true);
  assert.ok(k.is_shown('tls'));
  k.free();
});

test('renders straight RGBA into wasm memory; presses, drags and keys move the marker', () => {
  const k = new Kernels();
  k.render(880, 440, 1);
  assert.equal(k.pixels_len(), 880 * 440 * 4);
  const px = new Uint8ClampedArray(memory.buffer, k.pixels_ptr(), k.pixels_len());
  let ink = 0;
  for (let i = 0; i < px.length; i += 4) {
    assert.equal(px[i + 3], 255);
    if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ink += 1;
  }
  assert.ok(ink / (880 * 440) > 0.02, `mostly blank: ${ink} inked pixels`);
  // The weight panel is top right: a press there grabs the marker.
  assert.equal(k.press(700, 100), 'e');
  const e = k.e;
  assert.ok(e > 0 && e < 40 && e !== 30, `marker at ${e}`);
  assert.ok(k.drag(780));
  assert.ok(k.e > e);
  k.release();
  assert.equal(k.drag(600), false);
  assert.equal(k.press(-5, -5), undefined);
  const before = k.e;
  assert.equal(k.nudge('e', -2), before - 1);
  k.set_axis('log');
  assert.equal(k.axis, 'log');
  k.set_e(2);
  relClose(k.nudge('e', 20), 20, 1e-12, 'a decade up on the log axis');
  assert.equal(k.nudge('start', 1), 9.5);
  k.set_axis('linear');
  // Find the outlier's diamond on the location axis by what a press would take.
  let at = null;
  for (let y = 300; y < 440 && !at; y += 1) {
    for (let x = 0; x < 880 && !at; x += 2) if (k.hover(x, y) === 'outlier') at = [x, y];
  }
  assert.ok(at, 'no outlier handle on the canvas');
  assert.equal(k.press(...at), 'outlier');
  assert.ok(k.drag(at[0] + 100));
  assert.ok(k.outlier > 12 + 5, `outlier dragged to ${k.outlier}`);
  k.release();
  assert.equal(k.start, 9.5, 'the start stayed');
  k.free();
});

test('inside wasm the figure is pixel-identical to the native golden PNGs', () => {
  const golden = (name) => decodePng(readFileSync(new URL(`../../widgets/tests/images/kernels/${name}.png`, import.meta.url)));
  const same = (k, name, w, h, dpr) => {
    const g = golden(name);
    assert.deepEqual([g.width, g.height], [w, h], name);
    k.render(w, h, dpr);
    const px = new Uint8Array(memory.buffer, k.pixels_ptr(), k.pixels_len());
    let differ = 0;
    for (let i = 0; i < px.length; i += 1) if (px[i] !== g.data[i]) differ += 1;
    assert.equal(differ, 0, `${name}: ${differ} bytes differ`);
  };
  const k = new Kernels();
  same(k, 'default_dpr1', 760, 600, 1);
  same(k, 'default_dpr2', 1520, 1200, 2);
  // The phone-width golden: marker at 3σ, k = c = 2.
  k.set_e(3);
  k.set_param(2);
  same(k, 'narrow', 360, 640, 1);
  k.free();
  const log = new Kernels();
  log.set_axis('log');
  for (const name of Kernels.kernel_names()) log.set_kernel(name, true);
  same(log, 'log_all', 760, 600, 1);
  log.free();
  // GNC half way (frame count / 2, rounded down), then its last frame.
  const gnc = new Kernels();
  const mid = Math.floor(gnc.gnc_frames / 2);
  while (gnc.gnc_frame === undefined || gnc.gnc_frame < mid) gnc.gnc_step();
  same(gnc, 'gnc_mid', 760, 600, 1);
  gnc.gnc_finish();
  same(gnc, 'gnc_end', 760, 600, 1);
  gnc.free();
});
