#!/usr/bin/python3
"""The order a crowd keeps through the entrance gate (docs/simulation.md, "The order a crowd keeps through
a bottleneck"): verify's scenario bottleneck-gate-050 run with `pedroute simulate` for several populations
and settings, read as verify's bottleneck notes and scripts/bottleneck_experiment read the experiment.
Over the pedestrians who start in the experiment's waiting area (docs/data/bottleneck-experiments.csv) and
cross the gate's counting line: Spearman's rho between the start distance from the line's midpoint and the
first crossing (the experiment: 0.94), and between v0 and the first crossing; and how many were counted
(a walker who leaves the corridor by its open back and walks round the barrier never crosses the gate's
line). Means over the seeds.

    pedroute verify --quick --out out/verify
    bench/order_kept.py out/verify/scenarios/bottleneck-gate-050.json [--seeds 5] [--build build/release]

About 10 s on 2 cores.
"""
import argparse
import copy
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from experiment_data import spearman  # noqa: E402  (scripts/experiment_data.py)

PERSONS = {"distribution": "normal", "mean": 1.407, "sd": 0.188, "min": 0.3, "max": 2.5}  # verify::persons_free_speeds


def population(speed):
    return {"types": [{"name": "walkers", "speed": speed}], "mix": [{"type": "walkers", "share": 1.0}]}


# name, population (None: the scenario's, Weidmann's), parameters changed
VARIANTS = [
    ("defaults, Weidmann's speeds (1.34 +- 0.26 m/s)", None, {}),
    ("the UO corridor's persons as walkers (1.41 +- 0.19 m/s)", population(PERSONS), {}),
    ("the same, sd 0.10 m/s", population({**PERSONS, "sd": 0.10}), {}),
    ("everyone at 1.41 m/s", population({"distribution": "uniform", "min": 1.407, "max": 1.407}), {}),
    ("everyone at 1.41 m/s, no noise", population({"distribution": "uniform", "min": 1.407, "max": 1.407}), {"noise": 0.0}),
    ("persons' speeds: no lane", population(PERSONS), {"stepping_space_lane_m": 0.0}),
    ("persons' speeds: rigid discs", population(PERSONS), {"stepping_space_s": 0.0}),
    ("persons' speeds: no wall force", population(PERSONS), {"a_wall": 0.0}),
    ("persons' speeds: no noise", population(PERSONS), {"noise": 0.0}),
    ("persons' speeds, diagnostic (documented parameter): lambda = 1", population(PERSONS), {"lambda": 1.0}),
    ("persons' speeds, diagnostic: no elliptical term", population(PERSONS), {"use_mean": False}),
    ("persons' speeds, diagnostic (documented parameter): tau = 1 s", population(PERSONS), {"tau_s": 1.0}),
]


def waiting_area(run="gate-050"):
    with open(os.path.join(ROOT, "docs/data/bottleneck-experiments.csv")) as f:
        row = next(r for r in csv.DictReader(line for line in f if not line.startswith("#")) if r["run"] == run)
    return tuple(float(row[k]) for k in ("wait_x0_m", "wait_x1_m", "wait_y0_m", "wait_y1_m"))


def order_kept(out_dir, line, box):
    """(rho with the start distance, rho with v0, pedestrians counted) of one run's output directory."""
    first, start = {}, {}
    with open(os.path.join(out_dir, "trajectories.csv")) as f:
        last = {}
        for r in csv.DictReader(f):
            pid, t, p = int(r["id"]), float(r["time_s"]), (float(r["x"]), float(r["y"]))
            start.setdefault(pid, p)
            if pid in last and pid not in first and crosses(last[pid], p, line):
                first[pid] = t
            last[pid] = p
    with open(os.path.join(out_dir, "pedestrians.csv")) as f:
        v0 = {int(r["id"]): float(r["v0"]) for r in csv.DictReader(f)}
    mid = ((line[0][0] + line[1][0]) / 2, (line[0][1] + line[1][1]) / 2)
    x0, x1, y0, y1 = box
    kept = [k for k in first if x0 <= start[k][0] <= x1 and y0 <= start[k][1] <= y1]
    t = [first[k] for k in kept]
    return spearman([math.dist(start[k], mid) for k in kept], t), spearman([v0[k] for k in kept], t), len(kept)


def crosses(a, b, line):
    """Whether the step a -> b crosses the counting line's segment (either way; the gate is walked one way)."""
    (px, py), (qx, qy) = line
    side = lambda p: (qx - px) * (p[1] - py) - (qy - py) * (p[0] - px)  # noqa: E731
    if side(a) * side(b) > 0 or side(a) == side(b):
        return False
    u = lambda p: (p[0] - px) * (qx - px) + (p[1] - py) * (qy - py)  # noqa: E731
    s = side(a) / (side(a) - side(b))
    hit = (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]))
    return 0.0 <= u(hit) <= (qx - px) ** 2 + (qy - py) ** 2


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--build", default=os.path.join(ROOT, "build/release"))
    a = ap.parse_args()
    with open(a.scenario) as f:
        base = json.load(f)
    seg = base["geometry"]["lines"][0]
    line, box = (tuple(seg["from"]), tuple(seg["to"])), waiting_area()
    print("| variant | rho(start distance, crossing) | rho with v0 | counted (of the persons) |\n|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, pop, params in VARIANTS:
            s = copy.deepcopy(base)
            if pop:
                s["model"]["types"] = pop["types"]
                s["demand"][0]["mix"] = pop["mix"]
            s["model"]["parameters"].update(params)
            path = os.path.join(tmp, "scenario.json")
            with open(path, "w") as f:
                json.dump(s, f)
            rho, rho_v0, counted = [], [], []
            for seed in range(1, a.seeds + 1):
                out = os.path.join(tmp, f"run{seed}")
                subprocess.run([os.path.join(a.build, "pedroute"), "simulate", path, "--seed", str(seed), "--out", out],
                               check=True, capture_output=True)
                r, rv, n = order_kept(out, line, box)
                rho.append(r), rho_v0.append(rv), counted.append(n)
            mean_v0 = sum(rho_v0) / len(rho_v0)
            print(f"| {name} | {sum(rho) / len(rho):.2f} | {'—' if math.isnan(mean_v0) else f'{mean_v0:.2f}'} | "
                  f"{sum(counted) / len(counted):.1f} (of {s['demand'][0]['count']}) |", flush=True)


if __name__ == "__main__":
    main()
