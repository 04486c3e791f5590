#!/usr/bin/env bash
# Runs the solver's and the scenes' own #[test]s inside WebAssembly: they are
# compiled for wasm32-wasip1 and executed by Node's WASI (scripts/wasi-run.mjs),
# so "passes natively and in wasm" is the same test code, twice.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup target list --installed | grep -qx wasm32-wasip1 || rustup target add wasm32-wasip1
export CARGO_TARGET_WASM32_WASIP1_RUNNER="node --no-warnings $PWD/scripts/wasi-run.mjs"
cargo test --no-fail-fast --target wasm32-wasip1 -p springs-solver -p springs-scenes --tests -- --test-threads=1
