#!/usr/bin/env bash
# Renders the figures page's no-JS fallback PNGs into web/figures/ (git-ignored)
# with `springs render`, the same Rust renderer that draws the live canvases.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
out=web/figures
mkdir -p "$out"

cargo build -q -p springs-cli
springs="${CARGO_TARGET_DIR:-target}/debug/springs"
# CSS sizes of the figures on the page, at 2× for sharp screens.
render() { # FIGURE FILE WIDTH HEIGHT [OPTIONS…]: the still each element opens on
  "$springs" render "$1" --width "$3" --height "$4" --dpr 2 --out "$out/$2" "${@:5}" >/dev/null
  echo "[build-figures] springs render $1 → $out/$2"
}
render smoother w15-1.png 880 420
render sparsity w15-2.png 880 440 --scene loop
render orderings w15-3.png 880 440 --scene apartment
render kernels w15-4.png 880 440
render incremental beyond-incremental.png 880 440
