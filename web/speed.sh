#!/usr/bin/env bash
# The speed figures: each lesson's drag, step and first frame in headless Chromium
# (web/e2e/speed.mjs; about ten minutes), as a table of medians and worsts. Figures, not
# pass/fail on time: it fails only where a lesson does not open, its drag moves nothing or no
# frame was measured. Run it in the note of any change that can affect speed; CI does not (the
# test command's time is spent on checks). Builds the web bundle first (web/build.sh);
# SKIP_BUILD=1 measures dist/ as it is. PIXELSTEP_SPEED_LESSONS=a,b for some lessons only.
#
#   bash web/speed.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/ready.sh"
node "$WEB_DIR/e2e/speed.mjs"
