#!/usr/bin/env python3
"""Diagnostic only: does ANY setting of the Social Force's documented reference parameters (with body
radii) meet every band of issue #10 at once? docs/simulation.md ("Would a joint setting of the
reference parameters meet every band?") reports the answer. Nothing here changes the defaults.

Bands: the fundamental diagram in the periodic corridor (fd_sweep, 1 seed; ±30 % of Weidmann, speed
falling), the door bands, RiMEA 12's corridor and late/middle ratio and the slow walkers (wall_sweep,
2 seeds), with --single-file rimea-16's ring at 0.5, 1.1, 1.5, 1.9 P/m (1 seed), and with
--corridor-experiment the Jülich UO corridor's 10-90 % band (docs/data/uo-corridor-band.csv) at 0.5-3.25 P/m²
in a periodic corridor 1.8 m wide (1 seed): that makes the experiment a calibration target of the chain,
so it no longer checks the result.

  bench/joint_fit.py [BUILD_DIR] --es [--single-file] [--corridor-experiment] [--verify [quick|full]]
                     [--around k=v,...] [--sigma S]
                     [--samples N] [--seed S] [--out F.csv]
      (1+1) evolution strategy from the reference set (or --around) on the sum of squared violations;
      --verify adds every failed check of `pedroute verify [--quick] --model` (but rimea-16's bins below
      0.8 P/m, where the ring follows its slowest walkers whatever the parameters)
  bench/joint_fit.py [BUILD_DIR] --confirm k=v,... [--confirm-seeds 10]
      every band for one set with more seeds, as a table
  bench/joint_fit.py [BUILD_DIR] [--samples N]
      random search in the box; the doors only for candidates whose FD meets its band

Each candidate's row: its parameters, the FD deviations, the bands' values, the largest violation
(0 = every band met) and the objective. Deterministic per seed (the simulations are).
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

FD_RHO = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0]
BOX = {  # parameter: (low, high); the reference set lies inside every interval
    "tau": (0.3, 0.7),
    "a_iso": (1.0, 8.0),
    "b_iso": (0.15, 0.6),
    "lambda": (0.05, 0.5),
    "a_mean": (0.02, 0.8),
    "b_mean": (0.5, 4.0),
    "vd": (0.5, 4.0),
    "r_mid": (0.2, 0.25),  # body radii r_mid ± 0.025 m (shoulder widths 0.35–0.55 m)
}
def single_file_band():
    """rimea-16's band, read from docs/data/rimea16-band.csv: bin centre (P/m) -> (v10, v90) in m/s."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "data", "rimea16-band.csv")
    with open(path) as fh:
        rows = csv.DictReader(line for line in fh if not line.startswith("#"))
        return {round((float(r["rho_min"]) + float(r["rho_max"])) / 2, 6): (float(r["v10"]), float(r["v90"]))
                for r in rows}


SINGLE_FILE_BAND = single_file_band()

REFERENCE = {"tau": 0.4, "a_iso": 2.72, "b_iso": 0.2, "lambda": 0.176, "a_mean": 0.4, "b_mean": 2.8, "vd": 3.0,
             "r_mid": 0.225}


def args_of(p):
    out = [f"{k}={p[k]:.4g}" for k in ("tau", "a_iso", "b_iso", "lambda", "a_mean", "b_mean", "vd")]
    out += [f"r_min={p['r_mid'] - 0.025:.4g}", f"r_max={p['r_mid'] + 0.025:.4g}"]
    # The search was run on rigid discs, before the stepping space (docs/simulation.md): keep it so.
    out += ["stepping_space=0"]
    return out


def run(cmd, header=True):
    lines = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip().splitlines()
    return lines[1:] if header else lines


def fd(build, p, seeds=1, width=3.0, rho=FD_RHO, length=60, extra=()):
    rows = run([f"{build}/fd_sweep", f"seeds={seeds}", f"width={width}", f"length={length}",
                "rho=" + ",".join(map(str, rho))] + list(extra) + args_of(p))
    return [(float(r.split(",")[1]), float(r.split(",")[2]), float(r.split(",")[6])) for r in rows]


def doors(build, p, seeds=2):
    out = {}
    for r in run([f"{build}/wall_sweep", f"seeds={seeds}"] + args_of(p), header=False):
        f = r.split(",")
        out[(f[6], float(f[7]))] = float(f[9])
    return out


UO_RHO = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.25]


def corridor_experiment(build, p):
    """Speeds in a periodic corridor 1.8 m wide and fd_sweep's UO band (v10, v90) at UO_RHO."""
    rows = run([f"{build}/fd_sweep", "seeds=1", "width=1.8", "rho=" + ",".join(map(str, UO_RHO))] + args_of(p))
    return [(float(f[2]), float(f[8]), float(f[10])) for f in (r.split(",") for r in rows)]


def violation(value, lo, hi):
    """How far outside [lo, hi], relative to the band's nearer end (0 inside)."""
    if value < lo:
        return (lo - value) / abs(lo)
    if value > hi:
        return (value - hi) / abs(hi)
    return 0.0


def single_file(build, p, seeds, rho):
    """Speeds in rimea-16's ring at the given line densities (P/m)."""
    pts = fd(build, p, seeds=seeds, width=0.55, length=30, rho=[round(r / 0.55, 6) for r in rho],
             extra=("warmup=120", "measure=60"))
    return [v for _, v, _ in pts]


def evaluate(build, p, always_doors=False, bound=math.inf, with_single_file=False, with_verify=False,
             with_corridor=False):
    row = dict(p)
    pts = fd(build, p)
    devs = [d for _, _, d in pts]
    speeds = [v for _, v, _ in pts]
    row["fd_dev"] = " ".join(f"{d:+.0f}" for d in devs)
    fd_viol = [max(abs(d) / 30.0 - 1.0, 0.0) for d in devs]
    fd_viol += [1.0 for a, b in zip(speeds, speeds[1:]) if b >= a]
    worst = max(fd_viol)
    row["fd_violation"] = worst
    row["objective"] = sum(v * v for v in fd_viol)
    if with_single_file and row["objective"] <= bound:
        rho = (0.5, 1.1, 1.5, 1.9)
        speeds_1d = single_file(build, p, 1, rho)
        sf_viol = [violation(v, *SINGLE_FILE_BAND[r]) for r, v in zip(rho, speeds_1d)]
        row["single_file"] = " ".join(f"{v:.2f}" for v in speeds_1d)
        row["objective"] += sum(v * v for v in sf_viol)
        worst = max([worst] + sf_viol)
    if with_corridor and row["objective"] <= bound:
        uo = corridor_experiment(build, p)
        uo_viol = [violation(v, lo, hi) for v, lo, hi in uo]
        row["corridor_experiment"] = " ".join(f"{v:.2f}" for v, _, _ in uo)
        row["objective"] += sum(v * v for v in uo_viol)
        worst = max([worst] + uo_viol)
    # The doors only add to the objective: past the bound (the ES's best) the candidate is rejected anyway.
    if (worst > 0.0 and not always_doors) or row["objective"] > bound:
        row["violation"] = worst
        return row
    d = doors(build, p)
    viol = []
    for w in (0.8, 1.2, 1.6, 2.0, 2.4):
        viol.append(violation(d[("imo", w)], 1.15, 1.6))
        viol.append(violation(d[("weidmann", w)], 1.4, 2.0))
    viol.append(violation(d[("rimea12-corridor", 1.0)], 1.1, 1e9))
    viol.append(violation(d[("rimea12-late/middle-transit", 1.0)], 0.0, 1.15))
    viol.append(violation(d[("slow-0.75", 1.0)], 0.7, 1e9))
    row["imo"] = f"{d[('imo', 0.8)]:.2f}-{d[('imo', 2.4)]:.2f}"
    row["weidmann"] = f"{d[('weidmann', 0.8)]:.2f}-{d[('weidmann', 2.4)]:.2f}"
    row["rimea12"] = f"{d[('rimea12-corridor', 1.0)]:.3f}/{d[('rimea12-exit', 1.0)]:.3f}"
    row["exit_vs_corridor"] = d[("rimea12-exit", 1.0)] / d[("rimea12-corridor", 1.0)] - 1.0
    row["slow"] = d[("slow-0.75", 1.0)]
    row["violation"] = max(viol + [worst])
    row["objective"] += sum(v * v for v in viol)
    if with_verify and row["objective"] <= bound:
        verify_viol, failed = verify_violations(build, p, full=with_verify == "full")
        row["verify_failed"] = " ".join(failed)
        row["objective"] += sum(v * v for v in verify_viol)
        row["violation"] = max([row["violation"]] + verify_viol)
    return row


def model_file(p, path):
    """p as a `pedroute verify --model` file: the parameters, and the model's radius (every type's body)."""
    keys = {"tau": "tau_s", "a_iso": "a_iso", "b_iso": "b_iso", "lambda": "lambda", "a_mean": "a_mean",
            "b_mean": "b_mean", "vd": "vd_s"}
    radius = {"min": round(p["r_mid"] - 0.025, 6), "max": round(p["r_mid"] + 0.025, 6)}
    parameters = {keys[k]: round(p[k], 6) for k in keys}
    parameters["stepping_space_s"] = 0.0  # rigid discs, as the search was run (see args_of)
    model = {"model": {"parameters": parameters, "radius": radius}}
    with open(path, "w") as fh:
        json.dump(model, fh, indent=2)


def verify_violations(build, p, full=False):
    """`pedroute verify --quick --model` with p: one violation per failed check (relative distance outside
    its bounds), except rimea-16 below 0.8 P/m, where the file follows its slowest walker whatever the
    parameters (docs/verification.md)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "model.json")
        model_file(p, path)
        subprocess.run([f"{build}/pedroute", "verify", *([] if full else ["--quick"]), "--model", path, "--out",
                        os.path.join(tmp, "v")], capture_output=True, text=True)
        with open(os.path.join(tmp, "v", "results.json")) as fh:
            results = json.load(fh)
    viol, failed = [], []
    for t in results["tests"]:
        for c in t["checks"]:
            if c["pass"]:
                continue
            # rimea-16 below 0.8 P/m: the file follows its slowest walkers whatever the parameters.
            if t["id"] == "rimea-16" and c["what"].startswith("median speed, line density 0.") and \
                    float(c["what"].split()[-2].split("-")[1]) <= 0.8:
                continue
            v = c["value"]
            lo = -math.inf if c["lo"] is None else c["lo"]
            hi = math.inf if c["hi"] is None else c["hi"]
            scale = max(abs(lo) if v < lo else abs(hi), 0.05)
            viol.append(((lo - v) if v < lo else (v - hi)) / scale if v is not None else 1.0)
            failed.append(t["id"])
    return viol, sorted(set(failed))


def confirm(build, p, seeds):
    """Every band with more seeds (FD 3, doors `seeds`, single file 3), printed as a table."""
    print("parameters:", " ".join(args_of(p)))
    pts = fd(build, p, seeds=3)
    print("FD (periodic 60 x 3 m, 3 seeds): " + ", ".join(f"{r:.1f} {v:.3f} ({d:+.0f} %)" for r, v, d in pts))
    d = doors(build, p, seeds=seeds)
    for layout in ("imo", "weidmann"):
        print(f"doors {layout} ({seeds} seeds): " + ", ".join(f"{w} m {d[(layout, w)]:.3f}" for w in (0.8, 1.2, 1.6, 2.0, 2.4)))
    c, e = d[("rimea12-corridor", 1.0)], d[("rimea12-exit", 1.0)]
    print(f"RiMEA 12 corridor {c:.3f}, exit {e:.3f} ({100 * (e / c - 1):+.1f} %), late/middle "
          f"{d[('rimea12-late/middle-transit', 1.0)]:.3f}; slow walkers {d[('slow-0.75', 1.0)]:.3f}")
    rho = (0.5, 0.7, 0.9, 1.1, 1.3, 1.5, 1.7, 1.9, 2.1)  # rimea-16's set line densities
    out = []
    for r, v in zip(rho, single_file(build, p, 3, rho)):
        lo, hi = SINGLE_FILE_BAND[r]
        out.append(f"{r} {v:.3f}{'' if lo <= v <= hi else ' (out ' + str(lo) + '-' + str(hi) + ')'}")
    print("single file (rimea-16's ring, 3 seeds, with Weidmann's free speeds as it drew them until 2026-12-18): " + ", ".join(out))


def es(a, rng, centre, w, fh):
    """(1+1)-ES in log-parameter space, step size by the 1/5 rule; every evaluation runs every band."""
    def clip(p):
        return {k: min(max(v, BOX[k][0]), BOX[k][1]) for k, v in p.items()}
    best = clip(centre)
    best_row = evaluate(a.build, best, always_doors=True, with_single_file=a.single_file, with_verify=a.verify,
                        with_corridor=a.corridor_experiment)
    sigma = a.sigma
    for i in range(a.samples):
        cand = clip({k: v * math.exp(rng.gauss(0, sigma)) for k, v in best.items()})
        row = evaluate(a.build, cand, always_doors=True, bound=best_row["objective"], with_single_file=a.single_file,
                       with_verify=a.verify, with_corridor=a.corridor_experiment)
        w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()})
        fh.flush()
        if row["objective"] <= best_row["objective"]:
            best, best_row, sigma = cand, row, sigma * 1.5
        else:
            sigma = max(sigma * 1.5 ** -0.25, 0.01)
        print(f"{i + 1}/{a.samples} J {row['objective']:.3f} best {best_row['objective']:.3f} fd {best_row['fd_dev']} "
              f"doors {best_row.get('imo')} {best_row.get('weidmann')} r12 {best_row.get('rimea12')} slow "
              f"{best_row.get('slow')} 1d {best_row.get('single_file')} uo {best_row.get('corridor_experiment')} verify {best_row.get('verify_failed')} sigma {sigma:.3f}", file=sys.stderr, flush=True)
    print({k: round(v, 4) for k, v in best.items()}, file=sys.stderr)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build/release")
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="joint-fit.csv")
    ap.add_argument("--es", action="store_true",
                    help="(1+1) evolution strategy from the centre on the sum of squared violations")
    ap.add_argument("--single-file", action="store_true", help="the ES's objective includes rimea-16's band")
    ap.add_argument("--corridor-experiment", action="store_true",
                    help="the ES's objective includes the Jülich UO corridor's band (1.8 m periodic corridor)")
    ap.add_argument("--verify", nargs="?", const="quick", choices=("quick", "full"),
                    help="the ES's objective includes every check of pedroute verify [--quick] --model")
    ap.add_argument("--sigma", type=float, default=0.2, help="the ES's first step (log-parameter sd)")
    ap.add_argument("--confirm", help="k=v,... : check one parameter set on every band with more seeds")
    ap.add_argument("--confirm-seeds", type=int, default=10)
    ap.add_argument("--around", help="CSV row to refine: comma-separated k=v; samples ±15 % around it")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    centre = dict(REFERENCE)
    if a.around or a.confirm:
        centre.update({k: float(v) for k, v in (kv.split("=") for kv in (a.around or a.confirm).split(","))})
    if a.confirm:
        return confirm(a.build, centre, a.confirm_seeds)
    fields = list(BOX) + ["fd_dev", "fd_violation", "imo", "weidmann", "rimea12", "exit_vs_corridor", "slow", "single_file", "corridor_experiment",
                          "verify_failed",
                          "violation", "objective"]
    with open(a.out, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        if a.es:
            return es(a, rng, centre, w, fh)
        for i in range(a.samples):
            if i == 0:
                p = dict(centre)
            elif a.around:
                p = {k: min(max(centre[k] * math.exp(rng.gauss(0, 0.15)), lo), hi) for k, (lo, hi) in BOX.items()}
            else:  # log-uniform in the box: strengths and ranges span factors, not offsets
                p = {k: math.exp(rng.uniform(math.log(lo), math.log(hi))) for k, (lo, hi) in BOX.items()}
            row = evaluate(a.build, p)
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()})
            fh.flush()
            print(f"{i + 1}/{a.samples} fd {row['fd_dev']} violation {row['violation']:.3f}", file=sys.stderr,
                  flush=True)


if __name__ == "__main__":
    main()
