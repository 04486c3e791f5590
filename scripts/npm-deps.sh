#!/usr/bin/env bash
# Installs the npm packages (playwright-core for the browser tests, binaryen
# for wasm-opt) only when node_modules is missing or package-lock.json changed.
set -euo pipefail
cd "$(dirname "$0")/.."
if cmp -s package-lock.json node_modules/.springs-package-lock.json; then
  echo "[npm-deps] node_modules matches package-lock.json"
else
  npm ci --no-audit --no-fund
  cp package-lock.json node_modules/.springs-package-lock.json
fi
