#!/usr/bin/env bash
# Runs a command in a session of its own, with a time limit, and when it ends — passed, failed,
# timed out or interrupted — kills whatever it left running in that session: the browser and
# the webdriver a browser test starts (wasm-bindgen-test-runner kills chromedriver with SIGKILL
# when a test fails, and the Chromium it started lives on, busy). Only that session's
# processes are touched, never another user's browser.
#   scripts/contained.sh SECONDS COMMAND [ARGS...]
# Exit status: the command's; 124 if it ran out of time.
set -uo pipefail
set +m  # no job control: a background job then shares this group, and setsid need not fork

limit=${1:?usage: contained.sh SECONDS COMMAND [ARGS...]}
shift

# In a script (no job control) a background job is not a process-group leader, so setsid
# makes it a session leader without forking: its pid is the session's id. `timeout` signals
# its child's process group when the time is up; the sweep below catches what left it.
setsid timeout --kill-after=10 "$limit" "$@" &
session=$!

# The session's live processes (not zombies, which only wait for their parent to reap them).
members() {
  ps -e -o pid=,sid=,stat= | awk -v s="$session" '$2 == s && $3 !~ /^Z/ { print $1 }'
}

sweep() {
  local left
  left=$(members)
  [ -n "$left" ] || return 0
  echo "contained.sh: stopping what the step left running: $(ps -o pid=,comm= -p "${left//$'\n'/,}" | awk '{ printf "%s%s(%s)", sep, $2, $1; sep = ", " }')"
  # shellcheck disable=SC2086 # one pid a word
  kill -TERM $left 2>/dev/null
  for _ in $(seq 30); do
    sleep 0.1
    left=$(members)
    [ -n "$left" ] || return 0
  done
  # shellcheck disable=SC2086
  kill -KILL $left 2>/dev/null
  return 0
}

interrupted() {
  trap - INT TERM HUP
  kill -TERM "$session" 2>/dev/null
  sweep
  exit 130
}
trap interrupted INT TERM HUP

wait "$session"
status=$?
[ "$status" -eq 124 ] && echo "contained.sh: timed out after $limit s: $*"
sweep
exit "$status"
