#!/usr/bin/env bash
# Makes sure the wasm toolchain is here: the wasm32-unknown-unknown target,
# and wasm-bindgen-cli (wasm-bindgen, wasm-bindgen-test-runner) at exactly
# the version of the wasm-bindgen crate in Cargo.lock — the CLI refuses
# modules built by any other version.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf '[wasm-tools] %s\n' "$*"; }

as_root() {
  if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
    say "need root for: $*" >&2
    return 1
  fi
}

rustup target list --installed | grep -qx wasm32-unknown-unknown || {
  say "installing the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
}

# The version on the line after `name = "wasm-bindgen"`.
want=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/^version = "|"$/, ""); print; exit }' Cargo.lock)
if [ -z "$want" ]; then
  say "Cargo.lock has no wasm-bindgen entry; run 'cargo generate-lockfile'" >&2
  exit 1
fi
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
runner=$(wasm-bindgen-test-runner --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ] || [ "$runner" != "$want" ]; then
  # Its TLS stack (rustls + ring) compiles a little C.
  if ! command -v cc >/dev/null && command -v apt-get >/dev/null; then
    say "installing a C compiler for wasm-bindgen-cli's dependencies"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq gcc libc6-dev
  fi
  say "installing wasm-bindgen-cli $want (found '${have:-none}'); this takes a few minutes"
  # No --locked: the CLI's own lockfile does not resolve against today's index.
  cargo install wasm-bindgen-cli --version "$want" --force
fi
say "wasm32 target and wasm-bindgen $want ready"
