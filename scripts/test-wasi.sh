#!/usr/bin/env bash
# Runs the solver's and the scenes' own #[test]s inside WebAssembly: they are
# compiled for wasm32-wasip1 and executed by Node's WASI (scripts/wasi-run.mjs),
# so "passes natively and in wasm" is the same test code, twice.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup target list --installed | grep -qx wasm32-wasip1 || rustup target add wasm32-wasip1
export CARGO_TARGET_WASM32_WASIP1_RUNNER="node --no-warnings $PWD/scripts/wasi-run.mjs"

# g2o_datasets (parse timings of both benchmark files through a buffered
# reader) crashes Node 20's WASI with SIGSEGV now and then, outside our code;
# datasets_solve reads and solves the same files inside wasm and stays in.
scene_tests=()
for f in scenes/tests/*.rs; do
  name=$(basename "$f" .rs)
  [ "$name" = g2o_datasets ] || scene_tests+=(--test "$name")
done
cargo test --no-fail-fast --target wasm32-wasip1 -p springs-solver --lib --tests -- --test-threads=1
cargo test --no-fail-fast --target wasm32-wasip1 -p springs-scenes --lib "${scene_tests[@]}" -- --test-threads=1
