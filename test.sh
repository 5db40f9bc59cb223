#!/usr/bin/env bash
# Runs every check: formatting, clippy (native and wasm32), all native tests (model, review
# engine, CLI, app UI), the model's no_std build for a microcontroller, the model's and the
# review engine's tests in headless Chromium, and the app's end-to-end suite.
# Installs what it needs first.
# Every step runs even after a failure; the exit status is non-zero if any failed.
set -uo pipefail
cd "$(dirname "$0")"
export PATH="$HOME/.cargo/bin:$PATH"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# One pass over a clean clone gains nothing from incremental state, which is gigabytes on disk.
export CARGO_INCREMENTAL="${CARGO_INCREMENTAL:-0}"

scripts/ensure-tools.sh --browser || { echo "test.sh: could not install the tools"; exit 2; }

passed=0; failed=0; failures=()
step() {
  local name=$1; shift
  printf '\n\033[1m== %s\033[0m\n$ %s\n' "$name" "$*"
  local start=$SECONDS
  if "$@"; then
    passed=$((passed + 1)); echo "-- $name: ok ($((SECONDS - start)) s)"
  else
    failed=$((failed + 1)); failures+=("$name"); echo "-- $name: FAILED ($((SECONDS - start)) s)"
  fi
}

step "format" cargo fmt --all --check
step "clippy (native)" cargo clippy --workspace --all-targets -- -D warnings
step "clippy (wasm32)" scripts/clippy-wasm.sh
step "native tests" cargo test --workspace
step "docs (no broken links)" env RUSTDOCFLAGS="-D warnings" \
  cargo doc -p fluxgate-model -p fluxgate-review -p fluxgate-lab -p fluxgate-cli --no-deps
step "no_std build (thumbv7em)" \
  cargo build -p fluxgate-model --no-default-features --target thumbv7em-none-eabihf
# Optimised, with a time limit, and leaving no browser behind (see the script).
step "model tests in headless Chromium" scripts/browser-tests.sh model
step "review engine tests in headless Chromium (same bits as native)" scripts/browser-tests.sh review
if [ -x web/e2e.sh ]; then
  # Timing budgets are reported here, not failed on (a loaded machine would fail them);
  # web/budgets.sh enforces them.
  step "app end-to-end (headless Chromium, WebGL2 and WebGPU)" \
    env FLUXGATE_TIMING_BUDGETS=report web/e2e.sh
fi

echo
[ $failed -eq 0 ] || printf 'failed steps: %s\n' "${failures[*]}"
echo "steps: $passed passed, $failed failed"
[ $failed -eq 0 ]
