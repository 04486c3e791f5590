// Runs a wasm32-wasip1 test binary under Node's WASI: cargo's runner for
// `cargo test --target wasm32-wasip1`, so the solver's own #[test]s run
// unchanged inside WebAssembly.
//
// Node 20's WASI now and then dies of SIGSEGV while the process tears down,
// after the module has exited and every test has reported. So the module
// runs in a child process that writes the module's exit code to a file the
// moment `wasi.start` returns; a crash after that point does not change the
// verdict (it is reported on stderr), and a crash before it fails the run.
import { readFileSync, rmSync, writeFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { WASI } from 'node:wasi';
import { argv, env, execPath, exit, pid } from 'node:process';

const STATUS = 'SPRINGS_WASI_STATUS';
const [, , wasmPath, ...args] = argv;

if (env[STATUS]) {
  // The child: run the module, record how it exited.
  const wasi = new WASI({
    version: 'preview1',
    args: [wasmPath, ...args],
    env,
    preopens: { '/': '/' },
    returnOnExit: true,
  });
  const module = await WebAssembly.compile(await readFile(wasmPath));
  const instance = await WebAssembly.instantiate(module, wasi.getImportObject());
  const code = wasi.start(instance);
  writeFileSync(env[STATUS], String(code));
  exit(code);
} else {
  const status = join(tmpdir(), `springs-wasi-${pid}-${Date.now()}.status`);
  const child = spawnSync(execPath, ['--no-warnings', fileURLToPath(import.meta.url), wasmPath, ...args], {
    stdio: 'inherit',
    env: { ...env, [STATUS]: status },
  });
  let recorded = null;
  try {
    recorded = Number(readFileSync(status, 'utf8'));
    rmSync(status);
  } catch {
    // No status file: the module never returned.
  }
  if (recorded === null || !Number.isInteger(recorded)) {
    console.error(`wasi-run: ${wasmPath} did not finish (${child.signal ?? `exit code ${child.status}`})`);
    exit(child.status || 1);
  }
  if (child.signal) {
    console.error(`wasi-run: Node's WASI crashed (${child.signal}) after the module exited with ${recorded}; its exit code stands`);
  }
  exit(recorded);
}
