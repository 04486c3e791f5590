// w15.1's file solver, off the main thread: reads a dropped or picked g2o /
// TORO file, solves it one Levenberg–Marquardt trial at a time with the same
// wasm package the page uses (GraphFile), posts progress between trials,
// then draws the solved graph and posts its pixels (transferred, not copied).
//
// In:  { type: 'solve', file, width, height, dpr } · { type: 'render', width, height, dpr }
// Out: { type: 'phase', state, text } · { type: 'parsed', summary, notes }
//      { type: 'progress', progress, iterations, cost, status }
//      { type: 'solved', progress, iterations, cost, status } · { type: 'frame', width, height, pixels }
//      { type: 'error', message }
import init, { GraphFile } from '../pkg/springs_wasm.js';

let wasm = null; // the instance's exports (memory)
let graph = null;

const post = (message, transfer = []) => self.postMessage(message, transfer);

async function solve({ file, width, height, dpr }) {
  post({ type: 'phase', state: 'reading', text: `Reading ${file.name}…` });
  wasm ??= await init();
  const text = await file.text();
  post({ type: 'phase', state: 'parsing', text: `Reading ${file.name}: ${(file.size / 1e6).toFixed(1)} MB…` });
  graph?.free();
  graph = null;
  try {
    graph = new GraphFile(file.name, text);
  } catch (e) {
    post({ type: 'error', message: `${file.name}: ${e.message ?? e}` });
    return;
  }
  post({ type: 'parsed', summary: graph.summary(), notes: graph.notes(), status: graph.status() });
  // One trial per turn; the page cancels by terminating this worker.
  while (graph.step()) {
    post({ type: 'progress', progress: graph.progress, iterations: graph.iterations, cost: graph.cost, status: graph.status() });
  }
  post({ type: 'solved', progress: graph.progress, iterations: graph.iterations, cost: graph.cost, status: graph.status() });
  render({ width, height, dpr });
}

function render({ width, height, dpr }) {
  graph.render(width, height, dpr);
  // A copy out of wasm memory, so its buffer can be transferred.
  const pixels = new Uint8ClampedArray(wasm.memory.buffer, graph.pixels_ptr(), graph.pixels_len()).slice();
  post({ type: 'frame', width, height, pixels }, [pixels.buffer]);
}

self.onmessage = ({ data }) => {
  const job = data.type === 'solve'
    ? solve(data)
    : data.type === 'render' && graph
      ? Promise.resolve(data).then(render)
      : null;
  job?.catch((e) => post({ type: 'error', message: e.message ?? String(e) }));
};
