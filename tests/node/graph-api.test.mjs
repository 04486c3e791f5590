// What crosses into JavaScript as plain objects (serde-wasm-bindgen), from
// the built package (web/pkg, scripts/build-wasm.sh): w15.1's readouts, one
// object per frame, and an author's graph in the JSON graph format's schema
// (GraphFile.fromGraph, the files module w15.1's worker loads), with each
// wrong field refused by its path.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PKG, load } from './pkg.mjs';

const chapter = await load('springs_wasm');
const files = await load('springs_files');
const { Smoother } = chapter;
const { GraphFile } = files;

const TILES = ['rmse', 'landmark-rmse', 'drift', 'cost', 'iterations', 'switched-off', 'false-weight', 'false-sigma'];

test('readouts() is one plain object with the getters\' numbers and the tiles\' text', () => {
  const s = new Smoother('apartment', 42);
  s.set_inject(true);
  const { row, bad } = s.readouts();
  assert.equal(Object.getPrototypeOf(row), Object.prototype);
  assert.deepEqual(
    [row.rmse, row.landmarkRmse, row.drift, row.cost, row.iterations, row.switchedOff, row.falseWeight, row.falseSigma],
    [s.rmse, s.landmark_rmse, s.drift, s.cost, s.iterations, s.switched_off, s.false_weight, s.false_sigma]);
  assert.ok(Number.isFinite(row.falseWeight), 'the injected closure has a weight');
  for (const id of TILES) assert.equal(row.text[id], s.readout_text(id), id);
  assert.equal(bad.cost, s.bad_cost);
  for (const id of TILES) assert.equal(bad.text[id], s.bad_readout_text(id), id);
  s.set_inject(false);
  const off = s.readouts().row;
  assert.equal(off.falseWeight, undefined);
  assert.equal(off.text['false-weight'], undefined);
  s.free();
});

test('readouts() has no bad row while it is solving', () => {
  const s = Smoother.deferred('apartment', 42);
  assert.equal(s.readouts().bad, undefined);
  s.solve_bad_row();
  assert.equal(s.readouts().bad.cost, s.bad_cost);
  s.free();
});

const info3 = (a, b, c) => [[a, 0, 0], [0, b, 0], [0, 0, c]];
const square = () => ({
  version: 1,
  poses: [
    { id: 0, x: 0, y: 0, theta: 0 }, { id: 1, x: 1.1, y: 0.1, theta: 1.5 },
    { id: 2, x: 1, y: 1.2, theta: 3.1 }, { id: 3, x: -0.1, y: 0.9, theta: -1.6 },
  ],
  landmarks: [{ id: 10, x: 0.5, y: 0.4 }],
  factors: [
    { type: 'between', from: 0, to: 1, measurement: [1, 0, Math.PI / 2], information: info3(100, 100, 400) },
    { type: 'between', from: 1, to: 2, measurement: [1, 0, Math.PI / 2], information: info3(100, 100, 400) },
    { type: 'between', from: 2, to: 3, measurement: [1, 0, Math.PI / 2], information: info3(100, 100, 400) },
    { type: 'between', from: 3, to: 0, measurement: [1, 0, Math.PI / 2], information: info3(100, 100, 400) },
    { type: 'point', pose: 0, landmark: 10, measurement: [0.5, 0.5], information: [[50, 0], [0, 50]] },
    { type: 'prior', pose: 0, measurement: [0, 0, 0], information: info3(1e6, 1e6, 1e6) },
  ],
});

/** The same graph as g2o text, for the file reader. */
function asG2o(g) {
  const upper = (m) => m.flatMap((r, i) => r.slice(i));
  const lines = g.poses.map((p) => `VERTEX_SE2 ${p.id} ${p.x} ${p.y} ${p.theta}`);
  lines.push(...g.landmarks.map((l) => `VERTEX_XY ${l.id} ${l.x} ${l.y}`));
  for (const f of g.factors) {
    if (f.type === 'between') lines.push(`EDGE_SE2 ${f.from} ${f.to} ${f.measurement.join(' ')} ${upper(f.information).join(' ')}`);
    if (f.type === 'point') lines.push(`EDGE_SE2_XY ${f.pose} ${f.landmark} ${f.measurement.join(' ')} ${upper(f.information).join(' ')}`);
    if (f.type === 'prior') lines.push(`EDGE_PRIOR_SE2 ${f.pose} ${f.measurement.join(' ')} ${upper(f.information).join(' ')}`);
  }
  return `${lines.join('\n')}\n`;
}

test('fromGraph solves an author\'s object to the J of the same graph read as g2o', () => {
  const g = GraphFile.fromGraph(square());
  assert.deepEqual([g.poses, g.landmarks, g.factors], [4, 1, 6]);
  while (g.step());
  const f = new GraphFile('square.g2o', asG2o(square()));
  while (f.step());
  assert.ok(g.is_done && f.is_done);
  assert.ok(g.cost < g.initial_cost, `J ${g.initial_cost} → ${g.cost}`);
  assert.equal(g.cost, f.cost);
  g.render(64, 48, 1);
  assert.equal(g.pixels_len(), 64 * 48 * 4);
  g.free();
  f.free();
});

test('a wrong field is a JsError naming its path', () => {
  const refuses = (edit, pattern) => {
    const g = square();
    edit(g);
    assert.throws(() => GraphFile.fromGraph(g), (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  };
  refuses((g) => { g.factors[3].information[0][1] = 5; }, /^factors\[3\]\.information: not symmetric \(\[0\]\[1\] ≠ \[1\]\[0\]\)/);
  refuses((g) => { g.factors[1].information = info3(100, -1, 100); }, /^factors\[1\]\.information: not positive definite/);
  refuses((g) => { delete g.poses[2].theta; }, /^poses\[2\]: missing field `theta`/);
  refuses((g) => { g.landmarks[0].x = 'east'; }, /^landmarks\[0\]: /);
  refuses((g) => { g.factors[0].type = 'range'; }, /^factors\[0\]: unknown variant `range`/);
  refuses((g) => { g.factors[2].measurement = [1, 0]; }, /^factors\[2\]: /);
  refuses((g) => { g.factors[4].landmark = 99; }, /^factors\[4\]\.landmark: 99 is not the id of any landmark/);
  refuses((g) => { g.poses.push({ id: 1, x: 0, y: 0, theta: 0 }); }, /^poses\[4\]\.id: id 1 is defined twice/);
  refuses((g) => { g.version = 2; }, /^version: version 2 is not one this reader speaks/);
  refuses((g) => { delete g.poses; }, /^graph: missing field `poses`/);
  for (const bad of [null, 42, 'poses', [], undefined]) {
    assert.throws(() => GraphFile.fromGraph(bad), (e) => e instanceof Error && /^graph: /.test(e.message), String(bad));
  }
});

test('the .d.ts types the objects', () => {
  const chapterTypes = readFileSync(new URL('springs_wasm.d.ts', PKG), 'utf8');
  assert.match(chapterTypes, /export interface SmootherReadouts \{ row: SmootherRow; bad\?: SmootherRow; \}/);
  assert.match(chapterTypes, /readouts\(\): SmootherReadouts;/);
  const fileTypes = readFileSync(new URL('springs_files.d.ts', PKG), 'utf8');
  assert.match(fileTypes, /export interface GraphObject \{/);
  assert.match(fileTypes, /static fromGraph\(graph: GraphObject\): GraphFile;/);
});
