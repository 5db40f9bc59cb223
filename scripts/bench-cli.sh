#!/usr/bin/env bash
# Times the `fluxgate` CLI end to end: builds it (release), makes ROWS rows of angles,
# turns them into readings with `fluxgate simulate`, then times `fluxgate solve` on them for
# every method, CSV file in, CSV file out. Uses hyperfine when installed, else /usr/bin/time.
#
#   scripts/bench-cli.sh              # 1 000 000 rows
#   ROWS=100000 RUNS=3 scripts/bench-cli.sh
#
# Prints the figures; leaves nothing behind but the release build.
set -euo pipefail
cd "$(dirname "$0")/.."

ROWS=${ROWS:-1000000}
RUNS=${RUNS:-5}
METHODS=${METHODS:-"exact paper nominal orthogonal"}

cargo build --release --quiet -p fluxgate-cli
BIN="${CARGO_TARGET_DIR:-$PWD/target}/release/fluxgate"

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# Tilted, with every small deviation: the paper's case, and the most work for `exact`.
cat > "$WORK/layout.json" <<'JSON'
{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "dbeta2": -0.3,
 "delta_x": 0.2, "delta_y": -0.4, "lambda": 0.15, "epsilon": -0.25}
JSON

# Deterministic angles: alpha, phi over the full turn, theta in [1, 179], dip in [-85, 85].
awk -v n="$ROWS" 'BEGIN {
  srand(1); print "alpha,theta,phi,dip"
  for (i = 0; i < n; i++)
    printf "%.17g,%.17g,%.17g,%.17g\n", 360 * rand(), 1 + 178 * rand(), 360 * rand(), -85 + 170 * rand()
}' > "$WORK/angles.csv"

echo "== $ROWS rows, $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ), load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "-- fluxgate simulate (angles -> readings)"
/usr/bin/time -f "   %e s wall, %U s user, max RSS %M KB" \
  "$BIN" simulate --layout "$WORK/layout.json" < "$WORK/angles.csv" > "$WORK/readings.csv"
echo "   readings.csv: $(wc -l < "$WORK/readings.csv") lines, $(du -m "$WORK/readings.csv" | cut -f1) MB"

echo "-- fluxgate solve (readings -> angles), file in, file out"
for method in $METHODS; do
  cmd="$BIN solve --layout $WORK/layout.json --method $method < $WORK/readings.csv > $WORK/solved-$method.csv"
  if command -v hyperfine > /dev/null; then
    hyperfine --style basic --warmup 1 --runs "$RUNS" --command-name "solve --method $method" "$cmd" \
      | grep -E 'Benchmark|Time|Range'
  else
    echo "solve --method $method (no hyperfine: one run of /usr/bin/time)"
    /usr/bin/time -f "   %e s wall, %U s user" bash -c "$cmd"
  fi
  /usr/bin/time -f "   max RSS %M KB (streaming: independent of ROWS)" bash -c "$cmd"
  lines=$(wc -l < "$WORK/solved-$method.csv")
  errors=$(awk -F, 'NR > 1 && $NF != "" { e++ } END { print e + 0 }' "$WORK/solved-$method.csv")
  echo "   $((lines - 1)) rows out, $errors with an error"
done
