#!/usr/bin/env bash
# Build the web bundle into dist/: wasm (the `web` profile: release, optimised for size) ->
# wasm-bindgen -> wasm-opt -Oz -> index.html + assets.
# Works from any directory. PIXELSTEP_ROOT: the Cargo project to build (default: this script's
# parent directory); dist/ is created there. WASM_OPT=0 skips wasm-opt (quicker, bigger bundle).
set -euo pipefail

WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SITE_DIR="$(dirname "$WEB_DIR")"          # where index.html and web/*.css live
ROOT="${PIXELSTEP_ROOT:-$SITE_DIR}"
ROOT="$(cd "$ROOT" && pwd)"
export PIXELSTEP_ROOT="$ROOT"
cd "$ROOT"

TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
DIST="$ROOT/dist"
BIN=pixelstep

t0=$SECONDS
step_start=$SECONDS
timed() { echo "build: $1 took $((SECONDS - step_start)) s"; step_start=$SECONDS; }

"$WEB_DIR/setup.sh"
timed "setup"

# The main bundle has no script engine (feature `script`): students' code runs in a module of
# its own (SCRIPT_BIN, loaded by script-worker.js in a Web Worker when a student opens Your
# code), so the first load stays small.
SCRIPT_BIN=pixelstep-script
echo "build: cargo build --profile web --target wasm32-unknown-unknown --bin $BIN --no-default-features --features app"
cargo build --profile web --target wasm32-unknown-unknown --bin "$BIN" --no-default-features --features app
timed "cargo build"
echo "build: cargo build --profile web --target wasm32-unknown-unknown --bin $SCRIPT_BIN --no-default-features --features script"
cargo build --profile web --target wasm32-unknown-unknown --bin "$SCRIPT_BIN" --no-default-features --features script
timed "cargo build (script module)"

rm -rf "$DIST"
mkdir -p "$DIST"
wasm-bindgen --target web --no-typescript --out-dir "$DIST" --out-name "$BIN" \
  "$TARGET_DIR/wasm32-unknown-unknown/web/$BIN.wasm"
timed "wasm-bindgen"

wasm-bindgen --target web --no-typescript --out-dir "$DIST" --out-name "$SCRIPT_BIN" \
  "$TARGET_DIR/wasm32-unknown-unknown/web/$SCRIPT_BIN.wasm"
timed "wasm-bindgen (script module)"

WASM="$DIST/${BIN}_bg.wasm"
SCRIPT_WASM="$DIST/${SCRIPT_BIN}_bg.wasm"
if [[ "${WASM_OPT:-1}" != 0 ]]; then
  # binaryen 132 from npm (Debian's binaryen 108 produces a bundle that fails at run time).
  WASM_OPT_BIN="$WEB_DIR/e2e/node_modules/.bin/wasm-opt"
  for w in "$WASM" "$SCRIPT_WASM"; do
    # Features rustc 1.95 enables by default for wasm32-unknown-unknown (its "generic" CPU).
    "$WASM_OPT_BIN" -Oz \
      --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
      --enable-mutable-globals --enable-reference-types --enable-multivalue \
      "$w" -o "$w.opt"
    mv "$w.opt" "$w"
  done
  timed "wasm-opt -Oz (both modules)"
fi

cp "$SITE_DIR/index.html" "$DIST/"
shopt -s nullglob
for f in "$WEB_DIR"/*.css "$WEB_DIR"/boot.js "$WEB_DIR"/script-worker.js "$WEB_DIR"/*.png "$WEB_DIR"/*.ico "$WEB_DIR"/*.svg "$WEB_DIR"/*.webmanifest; do
  cp "$f" "$DIST/"
done
shopt -u nullglob
# The service worker, its cache named after this bundle so that a new build replaces it.
stamp=$(cat "$DIST/pixelstep.js" "$DIST/boot.js" "$WASM" "$DIST/index.html" "$DIST"/*.css \
  "$DIST/script-worker.js" "$DIST/$SCRIPT_BIN.js" "$SCRIPT_WASM" | sha256sum | cut -c1-12)
sed "s/const VERSION = 'pixelstep-dev';/const VERSION = 'pixelstep-$stamp';/" "$WEB_DIR/sw.js" > "$DIST/sw.js"

for w in "$WASM" "$SCRIPT_WASM"; do
  raw=$(stat -c %s "$w")
  gz=$(gzip -9 -c "$w" | wc -c)
  awk -v r="$raw" -v g="$gz" -v f="${w#"$ROOT"/}" \
    'BEGIN { printf "build: %s: %d bytes raw (%.2f MB), %d bytes gzip -9 (%.2f MB)\n", f, r, r / 1e6, g, g / 1e6 }'
done
echo "build: dist/ ready in $((SECONDS - t0)) s: $(cd "$DIST" && echo *)"
