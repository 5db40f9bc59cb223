#!/usr/bin/env bash
# End-to-end suite of Fluxgate Lab, self-contained: installs what it needs, builds dist/ with
# ../run.sh --build-only, serves it on a free localhost port, runs the Playwright suite in
# headless Chromium on WebGL2 and on WebGPU, and writes screenshots and budget figures to
# web/artifacts/. Exits non-zero on any failure.
#   web/e2e.sh [--skip-build] [--backend webgl2|webgpu|both] [--suite layouts,analysis,...]
set -euo pipefail
cd "$(dirname "$0")"

SKIP_BUILD=0
BACKEND=both
SUITE=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --skip-build) SKIP_BUILD=1 ;;
    --backend) BACKEND="$2"; shift ;;
    --suite) SUITE=(--suite "$2"); shift ;;
    *) echo "unknown argument: $1" >&2; exit 2 ;;
  esac
  shift
done

need_apt=()
[[ -x /usr/bin/chromium ]] || need_apt+=(chromium)
command -v chromedriver >/dev/null || need_apt+=(chromium-driver)
[[ -e /usr/share/vulkan/icd.d/lvp_icd.x86_64.json || -n "$(ls /usr/share/vulkan/icd.d/lvp_icd.* 2>/dev/null)" ]] || need_apt+=(mesa-vulkan-drivers)
if [[ ${#need_apt[@]} -gt 0 ]]; then
  echo "==> apt-get install ${need_apt[*]}"
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO apt-get update
  $SUDO apt-get install -y "${need_apt[@]}"
fi

if [[ ! -d node_modules/playwright-core ]]; then
  echo "==> npm ci"
  npm ci --no-audit --no-fund
fi

if [[ "$SKIP_BUILD" == 0 ]]; then
  ../run.sh --build-only
fi
[[ -f ../dist/index.html && -f ../dist/fluxgate_lab_bg.wasm ]] || { echo "dist/ is missing; run ./run.sh --build-only" >&2; exit 1; }

PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')
python3 -m http.server "$PORT" --bind 127.0.0.1 --directory ../dist >/dev/null 2>&1 &
SERVER=$!
trap 'kill "$SERVER" 2>/dev/null || true' EXIT
for _ in $(seq 50); do
  curl -fsS "http://127.0.0.1:$PORT/" >/dev/null 2>&1 && break
  sleep 0.1
done

# The CLI, to hold the lab's map against `fluxgate sweep` over the same grid.
echo "==> cargo build --release -p fluxgate-cli"
(cd .. && cargo build --release -p fluxgate-cli)
TARGET_DIR="$(cd .. && cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')"

mkdir -p artifacts
node e2e.mjs --base "http://127.0.0.1:$PORT" --backend "$BACKEND" --artifacts artifacts --dist ../dist \
  --fluxgate "$TARGET_DIR/release/fluxgate" "${SUITE[@]}"
