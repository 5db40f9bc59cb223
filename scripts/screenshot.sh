#!/usr/bin/env bash
# Takes a picture of the lab in headless Chromium (WebGL2 on SwiftShader), 1440×900, at an
# address, from the dist/ that `./run.sh --build-only` writes.
#
# Usage: scripts/screenshot.sh OUT.png 'ADDRESS'   (ADDRESS without the leading #)
# The README's picture:
#   scripts/screenshot.sh docs/screenshot.png "$(cat docs/screenshot.address)"
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
address=${2:-}
[ -f dist/index.html ] || { echo "screenshot.sh: no dist/: run ./run.sh --build-only first" >&2; exit 2; }
port=$((20000 + RANDOM % 20000))
profile=$(mktemp -d)
python3 -m http.server "$port" --bind 127.0.0.1 --directory dist >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null; rm -rf "$profile"' EXIT
sleep 1
timeout 120 chromium --headless --no-sandbox --disable-gpu --use-gl=angle --use-angle=swiftshader \
  --enable-unsafe-swiftshader --disable-quic --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --user-data-dir="$profile" --hide-scrollbars \
  --window-size=1440,900 --virtual-time-budget=20000 --screenshot="$(realpath -m "$out")" \
  "http://127.0.0.1:$port/#$address" 2>/dev/null
echo "screenshot.sh: $out"
