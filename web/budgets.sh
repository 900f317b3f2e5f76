#!/usr/bin/env bash
# Builds the web bundle (web/build.sh, with wasm-opt) and prints the web budgets: the wasm's
# size raw and gzip, the whole bundle's gzip size against the 1.5 MB aim, and the time from
# page load to the first frame in headless Chromium. SKIP_BUILD=1 measures dist/ as it is.
set -euo pipefail
WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  bash "$WEB_DIR/build.sh"
fi
bash "$WEB_DIR/setup.sh" --browser >/dev/null
node "$WEB_DIR/budgets.mjs"
