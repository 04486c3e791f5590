#!/usr/bin/env bash
# Rebuilds the embedded font: a subset of DejaVu Sans (Debian: fonts-dejavu-core)
# holding what the chapter's figure labels use: ASCII, Latin-1, Greek (with
# polytonic-free Coptic block), general punctuation (′ ‖ – — …), super- and
# subscripts, and a hand-picked list of arrows, mathematical operators,
# letterlike symbols and geometric shapes (subset.chars). Hinting is dropped
# (tiny-skia rasterizes outlines unhinted) and so is OpenType layout (labels
# are laid out with advances and the legacy `kern` table).
# Needs: apt-get install fonts-dejavu-core fonttools
set -euo pipefail
cd "$(dirname "$0")"
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
pyftsubset "$src" \
  --unicodes="U+0020-007E,U+00A0-00FF,U+0370-03FF,U+2000-206F,U+2070-209F" \
  --text-file=subset.chars \
  --no-hinting \
  --legacy-kern \
  --layout-features='' \
  --drop-tables+=GSUB,GPOS,GDEF,MATH,FFTM \
  --name-IDs='*' \
  --output-file=DejaVuSans-Springs.ttf
ls -l DejaVuSans-Springs.ttf
