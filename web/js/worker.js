// w15.1's file solver, off the main thread: reads a dropped or picked g2o /
// TORO file, solves it one Levenberg–Marquardt trial at a time with
// Springs' files module (pkg/springs_files: GraphFile), posts progress between trials,
// then draws the solved graph and posts it as an ImageBitmap (transferred).
//
// In:  { type: 'solve', file, width, height, dpr, theme } · { type: 'render', width, height, dpr, theme }
// Out: { type: 'phase', state, text } · { type: 'parsed', summary, notes }
//      { type: 'progress', progress, iterations, cost, status }
//      { type: 'solved', progress, iterations, cost, status } · { type: 'certified', kind, text }
//      { type: 'frame', width, height, theme, bitmap }
//      { type: 'error', message }
import init, { GraphFile, last_panic } from '../pkg/springs_files.js';

let wasm = null; // the instance's exports (memory)
let graph = null;

const post = (message, transfer = []) => self.postMessage(message, transfer);

async function solve({ file, width, height, dpr, theme }) {
  post({ type: 'phase', state: 'reading', text: `Reading ${file.name}…` });
  wasm ??= await init();
  const text = await file.text();
  post({ type: 'phase', state: 'parsing', text: `Reading ${file.name}: ${(file.size / 1e6).toFixed(1)} MB…` });
  graph?.free();
  graph = null;
  try {
    graph = new GraphFile(file.name, text);
  } catch (e) {
    post({ type: 'error', message: `${file.name}: ${failure(e)}` });
    return;
  }
  post({ type: 'parsed', summary: graph.summary(), notes: graph.notes(), status: graph.status() });
  // One trial per turn; the page cancels by terminating this worker.
  while (graph.step()) {
    post({ type: 'progress', progress: graph.progress, iterations: graph.iterations, cost: graph.cost, status: graph.status() });
  }
  post({ type: 'solved', progress: graph.progress, iterations: graph.iterations, cost: graph.cost, status: graph.status() });
  // The certificate of global optimality for the solved map (Rust: the
  // refinement and a sparse Cholesky of S; the verdict's words too).
  post({ type: 'phase', state: 'certifying', text: `${graph.summary()} · ${graph.status()} · certifying…` });
  const kind = graph.certify();
  post({ type: 'certified', kind, text: graph.certificate() });
  await render({ width, height, dpr, theme });
}

async function render({ width, height, dpr, theme = 'light' }) {
  graph.set_theme(theme);
  graph.render(width, height, dpr);
  // An ImageBitmap made here and transferred: the page only draws it, so
  // not even converting a 6 MB frame to the canvas's format happens on the
  // main thread. The view over wasm memory is read before any await.
  const pixels = new Uint8ClampedArray(wasm.memory.buffer, graph.pixels_ptr(), graph.pixels_len());
  const bitmap = await createImageBitmap(new ImageData(pixels.slice(), width, height));
  post({ type: 'frame', width, height, theme, bitmap }, [bitmap]);
}

// A panic in the solver traps ("unreachable"); the panic hook recorded its
// words just before, so the page can say what went wrong. The instance is
// dead after a trap: the page starts a new worker for the next file.
const failure = (e) => (wasm && last_panic()) || e.message || String(e);

self.onmessage = ({ data }) => {
  const job = data.type === 'solve'
    ? solve(data)
    : data.type === 'render' && graph
      ? Promise.resolve(data).then(render)
      : null;
  job?.catch((e) => post({ type: 'error', message: failure(e) }));
};
