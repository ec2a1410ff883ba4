#!/bin/sh
# Door-capacity calibration sweep (docs/simulation.md, "Calibration of our own assumptions").
# Writes docs/data/wall-sweep.csv: one row per (parameter set, layout), flows as mean/min/max over
# SEEDS seeds; wall_range = 10·b_wall (the force there is e^-10 of its contact value). Usage: bench/wall_sweep.sh [BUILD_DIR] [SEEDS]
# (about 4 min on 2 shared cores at 3 seeds).
set -eu
build=${1:-build/release}
seeds=${2:-3}
out=docs/data/wall-sweep.csv
tmp=$out.tmp
echo "a_wall,b_wall,wall_range,wall_anisotropy,r_min,r_max,layout,width_m,unit,mean,min,max" >"$tmp"
# The wall force was calibrated on rigid discs of 0.20-0.25 m, before the stepping space
# (docs/simulation.md, "Stepping space"); the sweep keeps that model so it reproduces the CSV.
run() { "$build/wall_sweep" seeds="$seeds" stepping_space=0 r_min=0.2 r_max=0.25 "$@" >>"$tmp"; }
range() { awk -v b="$1" 'BEGIN { r = 10 * b; print (r < 0.5 ? 0.5 : r) }'; }
run a_wall=0 wall_w=0
for ww in 0 1; do
  for b in 0.05 0.1 0.2; do
    for a in 0.5 0.75 1.0 1.5 2.72; do run a_wall="$a" b_wall="$b" wall_range="$(range "$b")" wall_w="$ww"; done
  done
done
# Smaller bodies, w(φ) on walls.
run a_wall=0 r_min=0.18 r_max=0.23
for b in 0.05 0.1 0.2; do
  for a in 0.5 0.75 1.0 1.5 2.72; do
    run a_wall="$a" b_wall="$b" wall_range="$(range "$b")" wall_w=1 r_min=0.18 r_max=0.23
  done
done
mv "$tmp" "$out"
