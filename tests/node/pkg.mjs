// The built package (web/pkg, from scripts/build-wasm.sh), loaded as Node
// can: the .wasm read from disk and instantiated synchronously. A missing
// build fails the test file with the command that makes it, never skips it.
import { existsSync, readFileSync } from 'node:fs';

/** web/pkg/, as a URL. */
export const PKG = new URL('../../web/pkg/', import.meta.url);

/**
 * One module of the package, initialised: `name` is `springs_wasm` (the
 * chapter's figures), `springs_incremental` or `springs_files`. Returns its
 * exports with `memory`, the module's own wasm memory, beside them.
 */
export async function load(name) {
  const wasm = new URL(`${name}_bg.wasm`, PKG);
  if (!existsSync(wasm)) {
    throw new Error(`no ${wasm.pathname}: run bash scripts/build-wasm.sh first`);
  }
  const exports = await import(new URL(`${name}.js`, PKG));
  const { memory } = exports.initSync({ module: readFileSync(wasm) });
  return { ...exports, memory };
}
