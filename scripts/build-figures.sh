#!/usr/bin/env bash
# Renders the figures page's no-JS fallback PNGs into web/figures/ (git-ignored).
# Uses `springs render` when the CLI has it, else the facade's example.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
out=web/figures
mkdir -p "$out"
# CSS size of the figure's canvas on the page, rendered at 2× for sharp screens.
W=880 H=500 DPR=2

if cargo run -q -p springs-cli -- render --help >/dev/null 2>&1; then
  echo "[build-figures] springs render smoother → $out/w15-1.png"
  cargo run -q -p springs-cli -- render smoother --scene apartment --seed 42 \
    --width $((W * DPR)) --height $((H * DPR)) --out "$out/w15-1.png"
else
  # TODO(integration): drop this branch once `springs render` exists.
  echo "[build-figures] (no 'springs render' yet) render_figure example → $out/w15-1.png"
  cargo run -q -p springs-wasm --example render_figure -- "$out/w15-1.png" $W $H $DPR
fi
