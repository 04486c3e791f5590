#!/usr/bin/env bash
# Rebuilds the embedded font: a subset of DejaVu Sans (Debian: fonts-dejavu-core)
# holding what the chapter's figure labels use: ASCII, Latin-1, the Greek
# alphabet, the typographic spaces (thin, narrow no-break), super- and subscripts, and the symbols in subset.chars (the ones
# the figures draw, found by grepping widgets/ and wasm/, plus a few common
# mathematical symbols). Every glyph costs bundle bytes: add to subset.chars
# when a label needs a new symbol (a missing glyph draws as nothing, and the
# golden PNGs notice). Hinting is dropped (tiny-skia rasterizes outlines
# unhinted) and so is OpenType layout (labels are laid out with advances and
# the legacy `kern` table).
# Needs: apt-get install fonts-dejavu-core; pip install fonttools
set -euo pipefail
cd "$(dirname "$0")"
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
pyftsubset "$src" \
  --unicodes="U+0020-007E,U+00A0-00FF,U+0391-03A9,U+03B1-03C9,U+2000-200B,U+202F,U+205F,U+2070-209F,U+FFFD" \
  --text-file=subset.chars \
  --no-hinting \
  --legacy-kern \
  --layout-features='' \
  --drop-tables+=GSUB,GPOS,GDEF,MATH,FFTM \
  --name-IDs='*' \
  --output-file=DejaVuSans-Springs.ttf
ls -l DejaVuSans-Springs.ttf
