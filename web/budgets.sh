#!/usr/bin/env bash
# Builds the web bundle (web/build.sh, with wasm-opt) and prints the web budgets: the wasm's
# size raw and gzip, the whole bundle's gzip size against the 1.5 MB aim, and the time from
# page load to the first frame in headless Chromium. SKIP_BUILD=1 measures dist/ as it is.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/ready.sh"
node "$WEB_DIR/budgets.mjs"
