#!/usr/bin/env bash
# Rebuilds docs/examples/survey.csv, the README's example MWD survey, byte for byte:
# `fluxgate simulate` reads the well's plan (docs/examples/survey-plan.csv) with the sensor as
# built (mwd-built.json: MWD-grade deviations, biases and scales), MWD-grade reading noise,
# and writes it as the tool does (mwd-profile.json: mg and nT, y axes inverted) at the place
# (58.4 N 1.9 E, North Sea, 2026-06-01). Stations 18-20 were read with a magnetised collar
# in the string, taken here as a fixed offset of 0.012 |M| (611 nT) on the axial fluxgate
# F_z. `cargo test -p fluxgate-cli --test example_survey` checks the file against this.
#
# usage: scripts/example-survey.sh [OUT_DIR]   (FLUXGATE: the binary; default: cargo run)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
ex="$here/docs/examples"
out="${1:-$ex}"
fluxgate=("${FLUXGATE:-}")
if [[ -z "${fluxgate[0]}" ]]; then
  fluxgate=(cargo run -q --manifest-path "$here/Cargo.toml" -p fluxgate-cli --)
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The collar: the build with F_z's bias raised by 0.012.
sed 's/"bias_z": 0.0006/"bias_z": 0.0126/' "$ex/mwd-built.json" > "$tmp/collar.json"
common=(--profile "$ex/mwd-profile.json" --place 58.4,1.9,0,2026-06-01
        --noise-g 5e-5 --noise-m 1e-4 --seed 2026)
"${fluxgate[@]}" simulate --layout "$ex/mwd-built.json" "${common[@]}" \
  < "$ex/survey-plan.csv" > "$tmp/clean.csv"
"${fluxgate[@]}" simulate --layout "$tmp/collar.json" "${common[@]}" \
  < "$ex/survey-plan.csv" > "$tmp/collar.csv"
# Stations 18-20 (lines 19-21) from the collar run, every other line from the clean one. The
# plan's angles are not written (simulate copies only the columns it does not read).
paste -d '\n' "$tmp/clean.csv" "$tmp/collar.csv" \
  | awk 'NR % 2 == 1 { line = (NR + 1) / 2; if (line < 19 || line > 21) print }
         NR % 2 == 0 { line = NR / 2; if (line >= 19 && line <= 21) print }' \
  > "$out/survey.csv"
