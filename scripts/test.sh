#!/usr/bin/env bash
# Runs every test Springs has, installing what a fresh machine (Rust, Node,
# npm) lacks: the wasm32 target, wasm-bindgen-cli at the Cargo.lock version,
# the npm packages, Debian's chromium. This is the README's test command
# (`npm test` calls it) and the one `.ci/run` runs. The Node and browser
# tests run last, so their summary is the closing line.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

step() { printf '\n== %s\n' "$*"; }
as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
    echo "need root for: $*" >&2
    return 1
  fi
}
started=$(date +%s)

# A clean clone builds every target from nothing, so nothing is gained by
# incremental caches or full debug info, and together they took about 20 of
# the ~25 GB the run needs: CI once died of "No space left on device".
export CARGO_INCREMENTAL=0
export CARGO_PROFILE_DEV_DEBUG=line-tables-only
disk() { df -h --output=avail,target "${CARGO_TARGET_DIR:-target}" 2>/dev/null | tail -1 ||
  df -h --output=avail,target . | tail -1; }
printf 'disk free at start: %s\n' "$(disk)"

step "toolchain: wasm32 target, wasm-bindgen-cli"
bash scripts/wasm-tools.sh

step "format and lints"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy -p springs-wasm --no-deps --all-targets --target wasm32-unknown-unknown -- -D warnings

step "solver builds for wasm32"
cargo build -p springs-solver --target wasm32-unknown-unknown

step "doc examples, and the API docs build without a broken link"
cargo test --workspace --doc
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet

step "unit and integration tests"
cargo test --workspace --tests

step "fuzz targets: corpus replay, and a short libFuzzer run where nightly and cargo-fuzz exist"
bash scripts/fuzz-short.sh

step "the solver's and scenes' tests inside wasm (wasm32-wasip1 under Node's WASI)"
bash scripts/test-wasi.sh

step "the chapter's self-checks inside wasm (Node, wasm-bindgen-test)"
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
  cargo test --target wasm32-unknown-unknown -p springs-wasm --tests

step "npm packages"
bash scripts/npm-deps.sh

step "the figures' wasm package and fallback PNGs"
bash scripts/build-wasm.sh
bash scripts/build-figures.sh

step "headless Chromium"
if [ ! -x /usr/bin/chromium ]; then
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium
fi
/usr/bin/chromium --version

step "Node and browser tests ($(($(date +%s) - started)) s so far, disk free: $(disk))"
node --test tests/node tests/browser
