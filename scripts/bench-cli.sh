#!/usr/bin/env bash
# Times the `fluxgate` CLI end to end: builds it (release), makes ROWS rows of angles,
# turns them into readings with `fluxgate simulate`, then times `fluxgate solve` on them for
# every method, CSV file in, CSV file out, and in the same run the planners' Python route on
# the same file (pandas `read_csv`, welleng's `sensor_to_survey`, `to_csv`:
# scripts/bench-welleng.py), and prints the medians and their ratio. Uses hyperfine when
# installed (`apt-get install hyperfine`), else one run of /usr/bin/time each. pandas and
# welleng are installed with pip when missing (PYTHON_ROUTE=0 skips the Python route).
#
#   scripts/bench-cli.sh              # 1 000 000 rows
#   ROWS=100000 RUNS=3 scripts/bench-cli.sh
#
# Prints the figures; leaves nothing behind but the release build (and pandas and welleng).
set -euo pipefail
cd "$(dirname "$0")/.."

ROWS=${ROWS:-1000000}
RUNS=${RUNS:-5}
METHODS=${METHODS:-"exact paper nominal orthogonal"}
PYTHON_ROUTE=${PYTHON_ROUTE:-1}
PYTHON=${PYTHON:-python3}

cargo build --release --quiet -p fluxgate-cli
BIN="${CARGO_TARGET_DIR:-$PWD/target}/release/fluxgate"

# The files live in memory (/dev/shm) where there is one, so that the figures are the
# programs' and not the disk's: on this machine's virtual disk, writing the 60 MB of output
# added about 0.25 s of waiting to each run. BENCH_DIR=DIR puts them elsewhere.
BENCH_DIR=${BENCH_DIR:-$([ -d /dev/shm ] && [ -w /dev/shm ] && echo /dev/shm || echo "${TMPDIR:-/tmp}")}
WORK=$(mktemp -d -p "$BENCH_DIR")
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

echo "== $ROWS rows, files in $BENCH_DIR, $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ), load: $(cut -d' ' -f1-3 /proc/loadavg)"

# Times "$2" (a shell command) as "$1"; prints hyperfine's lines and leaves the median wall
# time in seconds in $WORK/$1.median.
time_it() {
  local name=$1 cmd=$2
  if command -v hyperfine > /dev/null; then
    hyperfine --style basic --warmup 1 --runs "$RUNS" --command-name "$name" \
      --export-json "$WORK/$name.json" "$cmd" | grep -E 'Benchmark|Time|Range'
    "$PYTHON" -c 'import json, sys; print(json.load(open(sys.argv[1]))["results"][0]["median"])' \
      "$WORK/$name.json" > "$WORK/$name.median"
  else
    echo "$name (no hyperfine: one run of /usr/bin/time)"
    /usr/bin/time -o "$WORK/$name.time" -f "%e" bash -c "$cmd"
    cat "$WORK/$name.time"
    tail -n 1 "$WORK/$name.time" > "$WORK/$name.median"
  fi
  echo "   median $(cat "$WORK/$name.median") s"
}

echo "-- fluxgate simulate (angles -> readings)"
time_it simulate "$BIN simulate --layout $WORK/layout.json < $WORK/angles.csv > $WORK/readings.csv"
/usr/bin/time -f "   max RSS %M KB (streaming: independent of ROWS)" \
  "$BIN" simulate --layout "$WORK/layout.json" < "$WORK/angles.csv" > "$WORK/readings.csv"
echo "   readings.csv: $(wc -l < "$WORK/readings.csv") lines, $(du -m "$WORK/readings.csv" | cut -f1) MB"

echo "-- fluxgate solve (readings -> angles), file in, file out"
for method in $METHODS; do
  time_it "solve-$method" "$BIN solve --layout $WORK/layout.json --method $method < $WORK/readings.csv > $WORK/solved-$method.csv"
  /usr/bin/time -f "   max RSS %M KB (streaming: independent of ROWS)" \
    "$BIN" solve --layout "$WORK/layout.json" --method "$method" < "$WORK/readings.csv" > "$WORK/solved-$method.csv"
  lines=$(wc -l < "$WORK/solved-$method.csv")
  errors=$(awk -F, 'NR > 1 && $NF != "" { e++ } END { print e + 0 }' "$WORK/solved-$method.csv")
  echo "   $((lines - 1)) rows out, $errors with an error"
done

if [ "$PYTHON_ROUTE" = 1 ]; then
  if ! "$PYTHON" -c 'import pandas, welleng' 2> /dev/null; then
    echo "-- installing pandas and welleng with pip (PYTHON_ROUTE=0 skips this)"
    "$PYTHON" -m pip install --quiet pandas welleng
  fi
  versions=$("$PYTHON" -c 'import importlib.metadata as m; print(", ".join(p + " " + m.version(p) for p in ("pandas", "welleng", "numpy")))')
  echo "-- pandas + welleng sensor_to_survey + to_csv ($versions), same file"
  time_it python "$PYTHON scripts/bench-welleng.py $WORK/readings.csv $WORK/solved-python.csv"
  first=${METHODS%% *}
  "$PYTHON" -c 'import sys; cli, py = (float(open(f).read()) for f in sys.argv[1:3]); print(f"== solve --method {sys.argv[3]}: {cli:.3f} s median; Python route: {py:.3f} s median; {py / cli:.1f}x faster")' \
    "$WORK/solve-$first.median" "$WORK/python.median" "$first"
fi
echo "== load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
