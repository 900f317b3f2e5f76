#!/usr/bin/env bash
# Install what the web build and its browser test need. Idempotent; quiet when all is present.
#
#   web/setup.sh            rustup wasm32 target, wasm-bindgen-cli (= Cargo.lock's wasm-bindgen),
#                           npm packages in web/e2e (binaryen's wasm-opt, playwright-core)
#   web/setup.sh --browser  also Debian's chromium + chromium-driver when /usr/bin/chromium is missing
#   web/setup.sh --firefox  also the Firefox tour's: Debian's firefox-esr, xvfb, xauth and Mesa
#                           (libgl1-mesa-dri, libegl1), geckodriver 0.37.1 (cargo install --locked)
#                           and Selenium (web/e2e/requirements.txt) in the virtualenv web/e2e/.venv
#
# PIXELSTEP_ROOT: the Cargo project to build (default: this script's parent directory).
set -euo pipefail

WEB_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="${PIXELSTEP_ROOT:-$(dirname "$WEB_DIR")}"
ROOT="$(cd "$ROOT" && pwd)"

want_browser=0
want_firefox=0
for arg in "$@"; do
  case "$arg" in
    --browser) want_browser=1 ;;
    --firefox) want_firefox=1 ;;
    -h|--help) sed -n '2,12p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "setup.sh: unknown argument: $arg" >&2; exit 2 ;;
  esac
done

say() { echo "setup: $*"; }

# apt-get install, with `apt-get update` only when the first try fails (stale/missing lists).
apt_install() {
  export DEBIAN_FRONTEND=noninteractive
  if ! apt-get install -y -q "$@"; then
    say "apt-get install failed; running apt-get update and retrying"
    apt-get update -q
    apt-get install -y -q "$@"
  fi
}

# --- Rust: wasm32 target -------------------------------------------------------------------
if ! rustup target list --installed | grep -qx 'wasm32-unknown-unknown'; then
  say "adding rustup target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

# --- wasm-bindgen-cli, the exact version of the wasm-bindgen crate in Cargo.lock -------------
if [[ ! -f "$ROOT/Cargo.lock" ]]; then
  say "no Cargo.lock in $ROOT: generating it"
  (cd "$ROOT" && cargo generate-lockfile)
fi
WB_VERSION="$(awk '
  /^\[\[package\]\]/ { in_wb = 0; next }
  /^name = "wasm-bindgen"$/ { in_wb = 1; next }
  in_wb && /^version = / { gsub(/"/, "", $3); print $3; exit }
' "$ROOT/Cargo.lock")"
if [[ -z "$WB_VERSION" ]]; then
  echo "setup: no wasm-bindgen package in $ROOT/Cargo.lock" >&2
  exit 1
fi
if [[ "$(wasm-bindgen --version 2>/dev/null || true)" != "wasm-bindgen $WB_VERSION" ]]; then
  say "installing wasm-bindgen-cli $WB_VERSION (takes a few minutes)"
  cargo install wasm-bindgen-cli --version "$WB_VERSION" --locked --force
fi

# --- Node packages: binaryen (wasm-opt) and playwright-core ------------------------------------
if ! command -v npm >/dev/null 2>&1; then
  say "installing nodejs and npm from Debian"
  apt_install nodejs npm
fi
E2E_DIR="$WEB_DIR/e2e"
STAMP="$E2E_DIR/node_modules/.pixelstep-installed-lock.json"
if [[ -f "$E2E_DIR/package-lock.json" ]]; then
  if [[ ! -x "$E2E_DIR/node_modules/.bin/wasm-opt" ]] \
    || [[ ! -d "$E2E_DIR/node_modules/playwright-core" ]] \
    || ! cmp -s "$E2E_DIR/package-lock.json" "$STAMP"; then
    say "npm ci in web/e2e"
    (cd "$E2E_DIR" && npm ci --no-audit --no-fund --loglevel=error)
    cp "$E2E_DIR/package-lock.json" "$STAMP"
  fi
elif [[ ! -x "$E2E_DIR/node_modules/.bin/wasm-opt" || ! -d "$E2E_DIR/node_modules/playwright-core" ]]; then
  say "npm install in web/e2e (no package-lock.json)"
  (cd "$E2E_DIR" && npm install --no-audit --no-fund --loglevel=error)
fi

# --- Optional: headless Chromium for the e2e test ---------------------------------------------
if [[ "$want_browser" == 1 ]]; then
  if [[ ! -x /usr/bin/chromium ]]; then
    say "installing Debian chromium"
    apt_install chromium chromium-driver
  elif [[ ! -x /usr/bin/chromedriver ]]; then
    say "installing Debian chromium-driver"
    apt_install chromium-driver
  fi
fi

# --- Optional: Firefox ESR under Xvfb, driven through WebDriver, for web/e2e/firefox.py ---------
if [[ "$want_firefox" == 1 ]]; then
  # Not headless (headless Firefox finds no GL driver here): a virtual X server and Mesa.
  missing=()
  for pkg in firefox-esr xvfb xauth libgl1-mesa-dri libegl1; do
    if [[ "$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)" != "install ok installed" ]]; then
      missing+=("$pkg")
    fi
  done
  if [[ ${#missing[@]} -gt 0 ]]; then
    say "installing Debian ${missing[*]}"
    apt_install "${missing[@]}"
  fi

  GECKODRIVER_VERSION=0.37.1
  if [[ "$(geckodriver --version 2>/dev/null | head -n 1 || true)" != "geckodriver $GECKODRIVER_VERSION"* ]]; then
    say "installing geckodriver $GECKODRIVER_VERSION (takes a few minutes)"
    cargo install geckodriver --version "$GECKODRIVER_VERSION" --locked --force
  fi

  # Selenium, pinned in web/e2e/requirements.txt (4.52 and later need a certifi newer than the
  # registry serves), in a virtualenv of its own.
  VENV="$E2E_DIR/.venv"
  REQS="$E2E_DIR/requirements.txt"
  PY_STAMP="$VENV/.pixelstep-installed-requirements.txt"
  if [[ ! -x "$VENV/bin/python" ]] || ! cmp -s "$REQS" "$PY_STAMP"; then
    if [[ ! -x "$VENV/bin/python" ]]; then
      say "creating the virtualenv web/e2e/.venv"
      rm -rf "$VENV"
      if ! python3 -m venv "$VENV" >/dev/null 2>&1; then
        # Debian's python3 has no venv/ensurepip without python3-venv.
        say "python3 -m venv failed: installing Debian python3-venv"
        rm -rf "$VENV"
        apt_install python3-venv
        python3 -m venv "$VENV"
      fi
    fi
    say "pip install -r web/e2e/requirements.txt into web/e2e/.venv"
    "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-input -r "$REQS"
    cp "$REQS" "$PY_STAMP"
  fi
fi
