#!/usr/bin/env bash
# Replications per iteration for the shipped cases with destination sets (docs/assignment.md,
# "Sizing the replications"): the hall and concourse studies' assignment with R = 2, 4, 8, 16 (one
# column run each; the assignment does not depend on --runs), and per class the iterations to the
# stop, the last raw and significant gap, and the median noise floor over iterations 6 to the stop.
# Usage: bench/assignment_sizing.sh [build/release/pedroute] [out-dir]   (about 8 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
PEDROUTE=${1:-build/release/pedroute}
OUT=${2:-out/sizing}
mkdir -p "$OUT"
if [ "${SKIP_RUNS:-0}" != 1 ]; then
  for R in 2 4 8 16; do
    for c in hall-four-exits station-concourse; do
      "$PEDROUTE" study "cases/$c/scenario.json" --runs 1 --replications "$R" --out "$OUT/$c-$R" >/dev/null
    done
  done
fi
python3 - "$OUT" <<'PY'
import csv, glob, json, statistics, sys
out = sys.argv[1]
print("| case | class | R | iterations | stop | raw gap | significant gap | median noise floor, iterations 6– |")
print("|---|---|---|---|---|---|---|---|")
for c in ["hall-four-exits", "station-concourse"]:
    for R in [2, 4, 8, 16]:
        files = sorted(glob.glob(f"{out}/{c}-{R}/assignment_equal*.csv"))
        for f in files:
            rows = list(csv.DictReader(open(f)))
            cls = "class 2" if "class2" in f else "class 1"
            floors = [float(r["noise_floor"]) for r in rows[5:] if r["noise_floor"]] or [float("nan")]
            last = rows[-1]
            stop = "within noise" if json.load(open(f[:-4] + ".json"))["converged"] else "max_iterations"
            print(f"| {c} | {cls} | {R} | {len(rows)} | {stop} | {float(last['relative_gap']):.4f} | "
                  f"{float(last['significant_gap']):.4f} | {statistics.median(floors):.4f} |")
PY
