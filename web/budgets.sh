#!/usr/bin/env bash
# Builds the web bundle (web/build.sh, with wasm-opt) and prints the web budgets: the main
# wasm weighed by crate and function (web/weigh.py, on cargo's module before wasm-bindgen and
# wasm-opt), its size raw, gzip and brotli, which fails above its ceiling (web/budgets.mjs),
# the first load's gzip size, and the time from page load to the first frame in headless
# Chromium with its phases. SKIP_BUILD=1 measures dist/ as it is; BEFORE=other/dist loads that
# bundle too, in turn with this one (see web/budgets.mjs).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/ready.sh"
module="${CARGO_TARGET_DIR:-$(dirname "$WEB_DIR")/target}/wasm32-unknown-unknown/web/pixelstep.wasm"
if [[ -f "$module" ]]; then
  python3 "$WEB_DIR/weigh.py" "$module" --top 20
else
  echo "budgets: $module is missing: no weighing by crate"
fi
node "$WEB_DIR/budgets.mjs"
