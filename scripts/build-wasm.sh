#!/usr/bin/env bash
# Builds the figures' WebAssembly package into web/pkg/ (git-ignored):
#   springs-wasm for wasm32 with the `figures` profile (release, LTO, one
#   codegen unit, opt-level "z": see the root Cargo.toml), three times: the
#   chapter's figures (springs_wasm*), the incremental figure
#   (springs_incremental*) and w15.1's file reader (springs_files*) → wasm-bindgen --target web → wasm-opt -O1 (only
#   when npm's binaryen is installed) → prints each .wasm's size (the
#   chapter's is the page's download: issue 19 keeps it ≤ 401,650 B gzipped).
# Installs what is missing (scripts/wasm-tools.sh): the wasm32 target, and
# wasm-bindgen-cli at exactly the version Cargo.lock pins.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf '[build-wasm] %s\n' "$*"; }

bash scripts/wasm-tools.sh

# One crate, three modules (wasm/Cargo.toml's features): the chapter's four
# figures; the incremental figure beyond the chapter, which only its element
# loads; w15.1's files (a reader's file, an author's graph object), which only
# w15.1's worker loads. MODULE FEATURE: build, bind and shrink one into $stage.
stage="${CARGO_TARGET_DIR:-target}/springs-pkg"
rm -rf "$stage"
module() {
  say "cargo build -p springs-wasm --profile figures --target wasm32-unknown-unknown --no-default-features --features $2"
  cargo build -p springs-wasm --profile figures --target wasm32-unknown-unknown \
    --no-default-features --features "$2"
  # Generate beside, then swap, so a running server never sees half a package.
  wasm-bindgen --target web --out-dir "$stage" --out-name "$1" \
    "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/figures/springs_wasm.wasm"
  local wasm=$stage/$1_bg.wasm
  if [ -x node_modules/.bin/wasm-opt ]; then
    # npm's binaryen (Debian's wasm-opt 108 breaks these modules: not used).
    # -O1, not -Oz: LLVM has already optimised for size, and on the chapter's
    # module (gzip -9) -Oz --converge was 1.0 KB larger than no pass at all
    # and took 8 minutes; -O1 is 3.0 KB smaller than no pass, in seconds.
    # It also strips the names section (230 KB raw); --strip-producers and
    # --strip-target-features drop two custom sections no engine reads, the
    # toolchain's names and wasm-ld's feature list (248 B gzipped).
    # --enable-simd: the build uses simd128 (.cargo/config.toml).
    say "wasm-opt -O1 (npm binaryen $(node_modules/.bin/wasm-opt --version | awk '{ print $3 }')) $1"
    node_modules/.bin/wasm-opt -O1 --strip-producers --strip-target-features \
      --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
      --enable-mutable-globals --enable-reference-types --enable-multivalue \
      --enable-simd \
      "$wasm" -o "$wasm.opt"
    mv "$wasm.opt" "$wasm"
  fi
}
module springs_wasm chapter
module springs_incremental incremental
module springs_files files

rm -rf web/pkg
mv "$stage" web/pkg
for name in springs_wasm springs_incremental springs_files; do
  wasm=web/pkg/${name}_bg.wasm
  raw=$(wc -c <"$wasm")
  gz=$(gzip -9 -c "$wasm" | wc -c)
  printf '[build-wasm] %s: %d bytes raw (%d KiB), %d bytes gzipped (%d KiB)\n' \
    "$wasm" "$raw" $((raw / 1024)) "$gz" $((gz / 1024))
done
