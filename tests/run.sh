#!/usr/bin/env bash
# Every test pixelstep has, as CI runs them (`.ci/run` calls exactly this). On a fresh machine
# it first installs what it needs (web/setup.sh --browser --firefox): the wasm32 target,
# wasm-bindgen-cli (= Cargo.lock's version), binaryen and playwright-core from npm, Debian's
# chromium, and for the Firefox tour Debian's firefox-esr, xvfb and Mesa, geckodriver 0.37.1
# (cargo install --locked) and Selenium (web/e2e/requirements.txt, in web/e2e/.venv).
# Then: format, clippy, cargo test, the web bundle, and in the browser: the end-to-end test in
# headless Chromium, students' code (Your code) in headless Chromium, stepping like a debugger in
# headless Chromium, the page without WebGL (headless Chromium with WebGL off), the screen
# matrix (headless Chromium), a tour of every lesson in Firefox ESR under Xvfb (WebDriver), and
# the web budgets (the main wasm fails above its ceiling; the first frame is a figure, never
# pass/fail on time). The vendored crates are checked against crates.io's (vendor/check.sh). The speed figures (each lesson's drag, step
# and first frame) are their own command, `bash web/speed.sh`: figures, not checks.
# At the end (or where a phase fails) it prints each phase's time.
#
#   bash tests/run.sh           # everything, as CI runs it
#   bash tests/run.sh --quick   # the edit loop: format, clippy (native), and the core's and the
#                               # lessons' tests without egui or the script engine
set -euo pipefail
quick=0
case "${1:-}" in
  --quick) quick=1 ;;
  "") ;;
  *) echo "usage: bash tests/run.sh [--quick]" >&2; exit 2 ;;
esac
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/pixelstep-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
# One clean build: incremental data would only take disk (about 1 GB) and time.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"
start=$SECONDS
# Each phase's name and the second it began, for the table at the end.
names=()
began=()
phase() {
  echo
  echo "=== $* ($((SECONDS - start)) s so far)"
  names+=("$*")
  began+=("$SECONDS")
}
times() {
  local status=$?
  echo
  echo "=== phase times (s)"
  local k end
  for k in "${!names[@]}"; do
    end=${began[$((k + 1))]:-$SECONDS}
    printf '%6d  %s\n' "$((end - began[k]))" "${names[k]}"
  done
  printf '%6d  total%s\n' "$((SECONDS - start))" "$([[ $status == 0 ]] || echo ", stopped by a failure in the last phase")"
}
trap times EXIT
disk() { echo "disk: $(df -h --output=avail . | tail -1 | tr -d ' ') free here; target/ $(du -sh target 2>/dev/null | cut -f1)"; }
disk

if [[ $quick == 1 ]]; then
  phase "format"
  cargo fmt --all -- --check
  phase "vendored crates: each is crates.io's release plus its diff (vendor/check.sh)"
  bash vendor/check.sh
  phase "clippy: native, all targets"
  cargo clippy --all-targets --locked -- -D warnings
  phase "cargo test: the core and the lessons (without egui and the script engine)"
  cargo test --locked --no-default-features --lib --tests
  phase "quick checks passed (the full run: bash tests/run.sh)"
  exit 0
fi

phase "set-up"
bash web/setup.sh --browser --firefox

phase "format"
cargo fmt --all -- --check

phase "vendored crates: each is crates.io's release plus its diff (vendor/check.sh)"
bash vendor/check.sh

phase "clippy: native, all targets"
cargo clippy --all-targets --locked -- -D warnings
phase "clippy: the core and the command line without the app feature (no egui)"
cargo clippy --lib --bins --no-default-features --locked -- -D warnings
phase "clippy: the web build (the app and the script module)"
cargo clippy --target wasm32-unknown-unknown --bins --locked -- -D warnings

phase "cargo test (core, lessons, command line, UI)"
cargo test --locked
disk

phase "web bundle"
bash web/build.sh

phase "browser end-to-end test (headless Chromium)"
node web/e2e/e2e.mjs

phase "Your code in the browser: type, run, first difference, reload (headless Chromium)"
node web/e2e/your_code.mjs

phase "stepping like a debugger in the browser: breakpoint, run to it, out, why this pixel (headless Chromium)"
node web/e2e/stepping.mjs

phase "no WebGL: the page explains, the wasm is not loaded (headless Chromium)"
node web/e2e/nowebgl.mjs

phase "screen matrix (headless Chromium)"
node web/e2e/screens.mjs

phase "Firefox tour (Firefox ESR under Xvfb, WebDriver)"
xvfb-run -a -s "-screen 0 1400x900x24" web/e2e/.venv/bin/python web/e2e/firefox.py

phase "web budgets (the main wasm's ceiling; the first frame a figure, not pass/fail on time)"
SKIP_BUILD=1 bash web/budgets.sh

phase "all tests passed"
disk
