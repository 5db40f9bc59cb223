#!/usr/bin/env bash
# Builds Fluxgate Lab for the browser into dist/ and serves it on http://127.0.0.1:8080.
#   ./run.sh               build and serve (PORT=... to change the port)
#   ./run.sh --build-only  build dist/ and exit
# Installs what is missing: the wasm32 target and wasm-bindgen-cli 0.2.130 (matching the
# pinned wasm-bindgen crate). No trunk, no wasm-opt (see TOOLCHAIN.md).
set -euo pipefail
cd "$(dirname "$0")"

BUILD_ONLY=0
for arg in "$@"; do
  case "$arg" in
    --build-only) BUILD_ONLY=1 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "unknown argument: $arg" >&2; exit 2 ;;
  esac
done

WASM_BINDGEN_VERSION=0.2.130
PORT="${PORT:-8080}"

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  echo "==> installing the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi
if ! command -v wasm-bindgen >/dev/null || [[ "$(wasm-bindgen --version)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]]; then
  echo "==> installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (a few minutes, once)"
  # Without --locked: the CLI's own lockfile asks for crates the registry mirror lacks.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi

echo "==> building the wasm (profile wasm-release)"
cargo build --bin fluxgate-lab --target wasm32-unknown-unknown --profile wasm-release

TARGET_DIR="$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')"
WASM="$TARGET_DIR/wasm32-unknown-unknown/wasm-release/fluxgate-lab.wasm"

echo "==> wasm-bindgen"
rm -rf dist.tmp
mkdir -p dist.tmp
wasm-bindgen "$WASM" --out-dir dist.tmp --out-name fluxgate_lab --target web \
  --no-typescript --remove-name-section --remove-producers-section
cp index.html dist.tmp/index.html
cp web/loader.js dist.tmp/loader.js
rm -rf dist
mv dist.tmp dist

RAW=$(stat -c %s dist/fluxgate_lab_bg.wasm)
GZ=$(gzip -9 -c dist/fluxgate_lab_bg.wasm | wc -c)
echo "==> dist/ ready: fluxgate_lab_bg.wasm $RAW bytes, $GZ bytes after gzip -9"

if [[ "$BUILD_ONLY" == 1 ]]; then
  exit 0
fi
echo "==> serving dist/ on http://127.0.0.1:$PORT  (Ctrl-C to stop)"
cd dist
exec python3 -m http.server "$PORT" --bind 127.0.0.1
