#!/usr/bin/env bash
# A crate's tests in headless Chromium (wasm-pack test), as ./test.sh runs them:
#   scripts/browser-tests.sh model|review
# - Optimised (--release): in a debug build a long test holds the page for over 20 s, and
#   the runner, which polls the page, gives up (issue 15). Debug assertions and overflow
#   checks stay on, as in the native tests.
# - Built first, with no time limit (a cold build on a busy machine is slow); then run with
#   one (BROWSER_TESTS_TIMEOUT seconds, default 300; the tests take about 10), in a session
#   of its own that is swept when it ends, so a failed or hung run leaves no browser behind
#   (scripts/contained.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

crate=${1:?usage: scripts/browser-tests.sh model|review}
case "$crate" in
  model) package=fluxgate-model ;;
  review) package=fluxgate-review ;;
  *) echo "browser-tests.sh: unknown crate $crate" >&2; exit 2 ;;
esac

export CARGO_PROFILE_RELEASE_DEBUG_ASSERTIONS=true
export CARGO_PROFILE_RELEASE_OVERFLOW_CHECKS=true
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"
# The runner gives the whole suite WASM_BINDGEN_TEST_TIMEOUT seconds (its default, 20, is the
# review suite's time on a loaded machine: it timed out there at load 6); the outer limit
# below stays the one that ends a hung run.
export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-240}"

cargo test --release --target wasm32-unknown-unknown -p "$package" --no-run
scripts/contained.sh "${BROWSER_TESTS_TIMEOUT:-300}" wasm-pack test --release --headless --chrome "$crate"
