#!/usr/bin/env bash
# Makes web/fonts/Hack-Subset.ttf, the monospace face the app ships: Hack Regular (as egui
# bundles it) cut down to the characters pixelstep shows, without hinting (egui does not hint),
# so the wasm is about 130 kB (gzip) smaller. Run it again after adding text with characters
# outside the ranges below; `cargo test --test fonts` says when that is needed.
#
#   bash web/fonts/subset.sh      (needs fontTools: pip install fonttools)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
src=$(cargo metadata --format-version 1 --locked 2>/dev/null |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print(next(p["manifest_path"] for p in d["packages"] if p["name"]=="epaint_default_fonts"))')
fonts="$(dirname "$src")/fonts"
# Every character outside ASCII that the sources use, plus whole blocks for text the app
# builds at run time: Latin-1, Greek, punctuation, super- and subscripts, arrows, box drawing
# and geometric shapes (egui's replacement character ◻ among them).
used=$(grep -rhoP '[^\x00-\x7F]' src | sort -u | tr -d '\n')
python3 -m fontTools.subset "$fonts/Hack-Regular.ttf" \
  --unicodes="U+0020-007E,U+00A0-00FF,U+0370-03FF,U+2000-206F,U+2070-209F,U+2190-21FF,U+2500-257F,U+25A0-25FF" \
  --text="$used" --no-hinting --output-file=web/fonts/Hack-Subset.ttf
cp "$fonts/Hack-Regular.txt" web/fonts/Hack-LICENSE.txt
ls -l web/fonts/Hack-Subset.ttf
