#!/usr/bin/env bash
# Measures Fluxgate Lab's budgets and prints the figures (wasm size after gzip -9, navigation →
# first frame, CPU time per frame while dragging a slider, on WebGL2 and WebGPU). It is the
# end-to-end suite, whose last lines are the figures; they are also in web/artifacts/budgets.json.
set -euo pipefail
unset FLUXGATE_TIMING_BUDGETS   # enforce the timing budgets here
exec "$(dirname "$0")/e2e.sh" "$@"
