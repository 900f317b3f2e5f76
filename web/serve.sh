#!/usr/bin/env bash
# Build dist/ (web/build.sh) and serve it on http://127.0.0.1:${PORT:-8080}/ until Ctrl-C.
# SKIP_BUILD=1 serves the existing dist/ as is. PIXELSTEP_ROOT as in build.sh.
set -euo pipefail

WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="${PIXELSTEP_ROOT:-$(dirname "$WEB_DIR")}"
ROOT="$(cd "$ROOT" && pwd)"
PORT="${PORT:-8080}"

if [[ "${SKIP_BUILD:-0}" != 1 ]]; then
  PIXELSTEP_ROOT="$ROOT" "$WEB_DIR/build.sh"
fi
if [[ ! -f "$ROOT/dist/index.html" ]]; then
  echo "serve: $ROOT/dist/index.html is missing: run web/build.sh" >&2
  exit 1
fi

echo
echo "serve: pixelstep at  http://127.0.0.1:$PORT/  (Ctrl-C to stop)"
echo
exec python3 -m http.server --bind 127.0.0.1 "$PORT" -d "$ROOT/dist"
