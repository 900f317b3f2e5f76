#!/usr/bin/env bash
# Sourced by the commands that measure the bundle (web/budgets.sh, web/speed.sh): builds dist/
# (web/build.sh, with wasm-opt) unless SKIP_BUILD=1, and installs headless Chromium if it is
# missing (web/setup.sh --browser). Sets WEB_DIR.
WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  bash "$WEB_DIR/build.sh"
fi
bash "$WEB_DIR/setup.sh" --browser >/dev/null
