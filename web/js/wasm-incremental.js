// The incremental figure's own wasm module (pkg/springs_incremental*): built
// from the same crate with only its figure (scripts/build-wasm.sh), fetched
// the first time a <springs-incremental> starts.

import init, * as incremental from '../pkg/springs_incremental.js';
import { WasmModule } from './wasm.js';

export { incremental };

export const incrementalWasm = new WasmModule(init, incremental);
