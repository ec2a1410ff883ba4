#!/usr/bin/env bash
# The assignment's noise floor at a known equilibrium and its stop rule (docs/assignment.md, "The
# noise floor, measured at a known equilibrium"): scenarios/room-four-exits.json has four identical
# exits round a centred origin, so a quarter per exit is the equilibrium. Part 1 simulates exactly
# those shares (one iteration from the equal start) with R replications, base seeds 1-5, and prints
# the raw gap, the significant gap and the noise floor; part 2 runs each better method from both
# starts (equal, 97 % on route 1; 25 iterations at most; the scenario's gap tolerance, 0.02) and prints where it stopped.
# Usage: bench/assignment_noise_floor.sh [build/release/pedroute] [out-dir]   (about 2 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
PEDROUTE=${1:-build/release/pedroute}
OUT=${2:-out/assignment-noise-floor}
mkdir -p "$OUT"
"$PEDROUTE" routes scenarios/room-four-exits.json --out "$OUT/routes" >/dev/null
SCENARIO="$OUT/routes/scenario-with-routes.json"
for R in 1 2 4 8 16 32; do
  for S in 1 2 3 4 5; do
    "$PEDROUTE" assign "$SCENARIO" --out "$OUT/at/$R-$S" --method gawron --init equal --max-iterations 1 \
      --replications "$R" --seed "$S" --threads 2 >/dev/null
  done
done
for m in gawron msa vissim; do
  for R in 2 4 8 16; do
    "$PEDROUTE" assign "$SCENARIO" --out "$OUT/run/$m-$R" --method "$m" --init both --max-iterations 25 \
      --replications "$R" --seed 1 --threads 2 >/dev/null
  done
done
python3 - "$OUT" <<'PY'
import csv, json, statistics, sys
out = sys.argv[1]
def cell(v):
    return "–" if v == "" else f"{float(v):.4f}"
print("| R | raw gap, seeds 1–5 | median | significant gap, seeds 1–5 | noise floor, seeds 1–5 | median floor |")
print("|---|---|---|---|---|---|")
for R in [1, 2, 4, 8, 16, 32]:
    rows = [list(csv.DictReader(open(f"{out}/at/{R}-{s}/iterations_eq.csv")))[0] for s in range(1, 6)]
    raw = [r["relative_gap"] for r in rows]
    sig = [r["significant_gap"] for r in rows]
    floor = [r["noise_floor"] for r in rows]
    med = lambda v: "–" if v[0] == "" else f"{statistics.median(float(x) for x in v):.4f}"
    print(f"| {R} | {', '.join(cell(x) for x in raw)} | {med(raw)} | {', '.join(cell(x) for x in sig)} | "
          f"{', '.join(cell(x) for x in floor)} | {med(floor)} |")
print()
print("| start | method | R | stop | iterations | runs | raw gap | significant gap | noise floor | shares, routes 1–4 |")
print("|---|---|---|---|---|---|---|---|---|---|")
for tag, start in [("eq", "equal"), ("s", "97 % route 1")]:
  for m in ["gawron", "msa", "vissim"]:
    for R in [2, 4, 8, 16]:
        j = json.load(open(f"{out}/run/{m}-{R}/assignment_{tag}.json"))
        last = j["iterations"][-1]
        shares = " / ".join(f"{100 * p:.1f}" for p in j["final_shares"])
        stop = "within noise" if j["converged"] else "max_iterations"
        fl = last["noise_floor"]
        print(f"| {start} | {m} | {R} | {stop} | {j['iterations_run']} | {j['runs']} | {last['relative_gap']:.4f} | "
              f"{last['significant_gap']:.4f} | {'–' if fl is None else f'{fl:.4f}'} | {shares} % |")
PY
