#!/usr/bin/env bash
# Rebuilds assets/fonts/*-subset.ttf from egui's bundled fonts (epaint_default_fonts 0.37.0), kept
# to the characters the lab can show (see scripts/subset-fonts.py and assets/fonts/README.md).
# The subsets are committed: a build needs neither Python nor this script. Run it after adding
# text with characters outside the subsets (tests/glyphs.rs says which).
# Usage: scripts/subset-fonts.sh
set -euo pipefail
cd "$(dirname "$0")/.."

FONTTOOLS=4.68.0
VENV=target/fonttools-$FONTTOOLS
REG="${CARGO_HOME:-$HOME/.cargo}/registry/src"

if [ ! -x "$VENV/bin/python" ]; then
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install --quiet "fonttools==$FONTTOOLS"
fi

find_crate() { find "$REG" -maxdepth 2 -type d -name "$1" 2>/dev/null | sort | head -n 1; }

FONTS=$(find_crate epaint_default_fonts-0.37.0)
if [ -z "$FONTS" ]; then
    # The app no longer depends on the crate: fetch it with cargo into the registry.
    tmp=$(mktemp -d)
    mkdir -p "$tmp/src" && touch "$tmp/src/lib.rs"
    printf '[package]\nname = "fetch-fonts"\nversion = "0.0.0"\nedition = "2024"\n[dependencies]\nepaint_default_fonts = "=0.37.0"\n' >"$tmp/Cargo.toml"
    (cd "$tmp" && cargo fetch --quiet)
    rm -rf "$tmp"
    FONTS=$(find_crate epaint_default_fonts-0.37.0)
fi

CRATES=()
for c in egui-0.37.0 epaint-0.37.0 eframe-0.37.0 egui_plot-0.38.0; do
    d=$(find_crate "$c")
    [ -n "$d" ] || { echo "$c not in $REG: run cargo fetch first" >&2; exit 1; }
    CRATES+=("$d/src")
done

"$VENV/bin/python" scripts/subset-fonts.py "$FONTS/fonts" "${CRATES[@]}"
cp "$FONTS/fonts/egui-icons.ttf" "$FONTS/fonts/UFL.txt" "$FONTS/fonts/Hack-Regular.txt" \
    "$FONTS/fonts/emoji-icon-font-mit-license.txt" "$FONTS/fonts/egui-icons.txt" assets/fonts/
