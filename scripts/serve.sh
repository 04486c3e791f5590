#!/usr/bin/env bash
# `npm start`: builds what the figures page needs and serves web/ at
# http://127.0.0.1:${PORT:-8000}/ (loopback only).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/npm-deps.sh # binaryen, for wasm-opt
bash scripts/build-wasm.sh
bash scripts/build-figures.sh
exec node scripts/serve.mjs web
