#!/usr/bin/env bash
# Makes the two faces the app ships, egui's own cut down to the characters pixelstep shows,
# without hinting (egui does not hint): web/fonts/Hack-Subset.ttf, the monospace face (about
# 125 kB gzip smaller than egui's whole Hack), and web/fonts/Ubuntu-Light-Subset.ttf, the
# proportional one (about 146 kB gzip smaller than the whole Ubuntu Light). Run it again after
# adding text with characters outside the ranges below; `cargo test --test fonts` says when
# that is needed.
#
#   bash web/fonts/subset.sh      (needs fontTools: pip install fonttools)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
src=$(cargo metadata --format-version 1 --locked 2>/dev/null |
  python3 -c 'import json,sys; d=json.load(sys.stdin); print(next(p["manifest_path"] for p in d["packages"] if p["name"]=="epaint_default_fonts"))')
fonts="$(dirname "$src")/fonts"
# Every character outside ASCII that the sources use, and egui's replacement character ◻
# (U+25FB). Hack, for the listings, variables and students' code: ASCII, Latin-1 and the Greek
# letters, for text the app builds at run time. Ubuntu, for the rest of the text: also Latin
# Extended-A, all of Greek and the general punctuation, for what students and instructors
# write (exercise files, notes).
used=$(grep -rhoP '[^\x00-\x7F]' src | sort -u | tr -d '\n')
python3 -m fontTools.subset "$fonts/Hack-Regular.ttf" \
  --unicodes="U+0020-007E,U+00A0-00FF,U+0391-03A9,U+03B1-03C9,U+25FB" \
  --text="$used" --no-hinting --output-file=web/fonts/Hack-Subset.ttf
python3 -m fontTools.subset "$fonts/Ubuntu-Light.ttf" \
  --unicodes="U+0020-007E,U+00A0-017F,U+0370-03FF,U+2000-206F,U+25FB" \
  --text="$used" --no-hinting --output-file=web/fonts/Ubuntu-Light-Subset.ttf
cp "$fonts/Hack-Regular.txt" web/fonts/Hack-LICENSE.txt
cp "$fonts/UFL.txt" web/fonts/Ubuntu-LICENSE.txt
ls -l web/fonts/*.ttf
