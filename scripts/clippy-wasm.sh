#!/usr/bin/env bash
# clippy for wasm32 on the crates that run in the browser (the CLI is native-only).
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(-p fluxgate-model -p fluxgate-review)
if grep -q '^name = "fluxgate-lab"' Cargo.toml; then packages+=(-p fluxgate-lab); fi
cargo clippy "${packages[@]}" --all-targets --target wasm32-unknown-unknown -- -D warnings
