#!/usr/bin/env bash
# Builds the figures' WebAssembly package into web/pkg/ (git-ignored):
#   springs-wasm for wasm32 with the `figures` profile (release, LTO, one
#   codegen unit, opt-level "z": see the root Cargo.toml) → wasm-bindgen
#   --target web → wasm-opt -Oz (only when npm's binaryen is installed) →
#   prints the .wasm size.
# Installs what is missing (scripts/wasm-tools.sh): the wasm32 target, and
# wasm-bindgen-cli at exactly the version Cargo.lock pins.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf '[build-wasm] %s\n' "$*"; }

bash scripts/wasm-tools.sh

say "cargo build -p springs-wasm --profile figures --target wasm32-unknown-unknown"
cargo build -p springs-wasm --profile figures --target wasm32-unknown-unknown

# Generate beside, then swap, so a running server never sees half a package.
stage="${CARGO_TARGET_DIR:-target}/springs-pkg"
rm -rf "$stage"
wasm-bindgen --target web --out-dir "$stage" \
  "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/figures/springs_wasm.wasm"

wasm=$stage/springs_wasm_bg.wasm
if [ -x node_modules/.bin/wasm-opt ]; then
  # npm's binaryen (Debian's wasm-opt 108 breaks these modules: not used).
  # -Oz --converge: 1 % smaller than -O3 gzipped, no slower in the figures.
  # --enable-simd: the build uses simd128 (.cargo/config.toml).
  say "wasm-opt -Oz --converge (npm binaryen $(node_modules/.bin/wasm-opt --version | awk '{ print $3 }'))"
  node_modules/.bin/wasm-opt -Oz --converge \
    --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    --enable-simd \
    "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
fi

rm -rf web/pkg
mv "$stage" web/pkg
wasm=web/pkg/springs_wasm_bg.wasm
raw=$(wc -c <"$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
printf '[build-wasm] %s: %d bytes raw (%d KiB), %d bytes gzipped (%d KiB)\n' \
  "$wasm" "$raw" $((raw / 1024)) "$gz" $((gz / 1024))
