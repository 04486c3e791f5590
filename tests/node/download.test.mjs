// Taking the graph home: w15.1's export (Rust writes the text the page
// offers for download) read back by the Rust readers of the files module —
// the g2o text by the file reader, the JSON by GraphFile.fromGraph after
// JSON.parse. Both downloads give the same J, bit for bit. Neither format
// has the Apartment's range–bearing sightings, so each is written as a
// body-frame point with its information carried through the polar →
// Cartesian Jacobian (scenes' g2o export): exact at the measurement, first
// order away from it, so J read back is near the figure's, not equal
// (seed 42, at the estimate: 116.22 against 113.17, 2.7 %; with the false
// closure 180.47 against 181.27, 0.4 %: the sensor reaches 27 m, and the
// farther the reflector the more first order misses, here and there in
// either direction; each run prints its own as a diagnostic).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from './pkg.mjs';

const chapter = await load('springs_wasm');
const files = await load('springs_files');
const { Smoother } = chapter;
const { GraphFile } = files;

for (const inject of [false, true]) {
  test(`the downloads read back to w15.1's J (${inject ? 'with' : 'without'} the false closure)`, (t) => {
    const s = new Smoother('apartment', 42);
    s.set_inject(inject);
    const shown = s.cost;
    const n = s.readouts().row.iterations;
    for (const values of ['estimate', 'start']) {
      const g2o = new GraphFile('apartment.g2o', s.export('g2o', values));
      const json = GraphFile.fromGraph(JSON.parse(s.export('json', values)));
      assert.equal(g2o.factors, inject ? 233 : 232, 'every factor, and no anchor added');
      assert.equal(json.factors, g2o.factors);
      assert.equal(json.initial_cost, g2o.initial_cost, `${values}: the two downloads' J`);
      if (values === 'estimate') {
        const off = Math.abs(g2o.initial_cost - shown) / shown;
        t.diagnostic(`J read back ${g2o.initial_cost.toFixed(2)} against ${shown.toFixed(2)} shown (${(100 * off).toFixed(1)} %)`);
        assert.ok(off < 0.08, `J read back ${g2o.initial_cost}, shown ${shown}: first-order sightings`);
        // Solved again from the download, it is already (near) the minimum.
        while (g2o.step());
        assert.ok(g2o.cost <= g2o.initial_cost && g2o.cost > 0.9 * g2o.initial_cost, `${g2o.initial_cost} → ${g2o.cost}`);
      }
      g2o.free();
      json.free();
    }
    assert.equal(s.readouts().row.iterations, n, 'exporting changes nothing');
    s.free();
  });
}

test('the g2o file names the kernel it cannot store; wrong names are refused', () => {
  const s = new Smoother('apartment', 42);
  s.set_kernel('huber');
  assert.match(s.export('g2o', 'start'), /^# Springs w15\.1: the Apartment, no false loop closure, start; kernel huber \(k 1\)/);
  assert.throws(() => s.export('png', 'start'), /format must be 'g2o' or 'json', got 'png'/);
  assert.throws(() => s.export('g2o', 'truth'), /values must be 'start' or 'estimate', got 'truth'/);
  assert.throws(() => s.export(3, 'start'), /format must be a string, got the number 3/);
  s.free();
});
