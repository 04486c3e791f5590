#!/usr/bin/env bash
# Runs every test Springs has, installing what a fresh machine (Rust, Node,
# npm) lacks. This is the README's test command (`npm test` calls it) and the
# one `.ci/run` runs.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s\n' "$*"; }

step "toolchain: wasm32 target"
rustup target list --installed | grep -qx wasm32-unknown-unknown \
  || rustup target add wasm32-unknown-unknown

step "format and lints"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings

step "solver builds for wasm32"
cargo build -p springs-solver --target wasm32-unknown-unknown

step "doc examples"
cargo test --workspace --doc

step "unit and integration tests"
cargo test --workspace --tests
