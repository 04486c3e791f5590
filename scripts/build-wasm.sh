#!/usr/bin/env bash
# Builds the figures' WebAssembly package into web/pkg/ (git-ignored):
#   springs-wasm for wasm32 in release → wasm-bindgen --target web → wasm-opt
#   (only when npm's binaryen is installed) → prints the .wasm size.
# Installs what is missing: the wasm32 target, and wasm-bindgen-cli at
# exactly the version Cargo.lock pins (the CLI and the crate must match).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf '[build-wasm] %s\n' "$*"; }

rustup target list --installed | grep -qx wasm32-unknown-unknown || {
  say "installing the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
}

# The version of the wasm-bindgen crate in Cargo.lock: the line after its name.
want=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/^version = "|"$/, ""); print; exit }' Cargo.lock)
if [ -z "$want" ]; then
  say "Cargo.lock has no wasm-bindgen entry; run 'cargo generate-lockfile'" >&2
  exit 1
fi
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-cli $want (found '${have:-none}'); this takes a few minutes"
  # No --locked: the CLI's own lockfile does not resolve against today's index.
  cargo install wasm-bindgen-cli --version "$want" --force
fi

say "cargo build -p springs-wasm --release --target wasm32-unknown-unknown"
cargo build -p springs-wasm --release --target wasm32-unknown-unknown

rm -rf web/pkg
wasm-bindgen --target web --out-dir web/pkg \
  target/wasm32-unknown-unknown/release/springs_wasm.wasm

wasm=web/pkg/springs_wasm_bg.wasm
if [ -x node_modules/.bin/wasm-opt ]; then
  # npm's binaryen (Debian's wasm-opt 108 breaks these modules: not used).
  say "wasm-opt -O3 (npm binaryen $(node_modules/.bin/wasm-opt --version | awk '{ print $3 }'))"
  node_modules/.bin/wasm-opt -O3 \
    --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
fi

raw=$(wc -c <"$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
printf '[build-wasm] %s: %d bytes raw (%d KiB), %d bytes gzipped (%d KiB)\n' \
  "$wasm" "$raw" $((raw / 1024)) "$gz" $((gz / 1024))
