#!/usr/bin/env bash
# Distributed replications (src/distributed/ranks.hpp): `mpirun -np N pedroute study|assign|calibrate`
# must write byte-identical outputs to a single process, leave no scratch directory of the other
# ranks behind, and end bad input with exit status 2 and one error message.
# Usage: mpi_identical.sh PEDROUTE MPIEXEC SOURCE_DIR
set -euo pipefail
pedroute=$1 mpiexec=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export TMPDIR="$work/tmp" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$TMPDIR"
mpi() { local n=$1; shift; "$mpiexec" --oversubscribe -np "$n" "$pedroute" "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
same() { diff -r "$1" "$2" >/dev/null || { diff -rq "$1" "$2" >&2; fail "$3: outputs differ"; }; }

# The plain binary does not need mpirun (and must not start MPI).
"$pedroute" study "$src/scenarios/figure1-obstacle.json" --runs 5 --replications 3 --out "$work/study-1" >/dev/null
mpi 3 study "$src/scenarios/figure1-obstacle.json" --runs 5 --replications 3 --out "$work/study-3" >"$work/study-3.log"
same "$work/study-1" "$work/study-3" "study, 3 ranks"
[ "$(grep -c "study written" "$work/study-3.log")" -eq 1 ] || fail "study under mpirun: rank 0 alone should print"

"$pedroute" assign "$src/scenarios/case-study.json" --init both --replications 3 --max-iterations 2 --out "$work/assign-1" >/dev/null
mpi 2 assign "$src/scenarios/case-study.json" --init both --replications 3 --max-iterations 2 --out "$work/assign-2" >/dev/null
same "$work/assign-1" "$work/assign-2" "assign, 2 ranks"

"$pedroute" calibrate --ws 2.0 --wd 0.8 --runs 3 --out "$work/cal-1" >/dev/null
mpi 3 calibrate --ws 2.0 --wd 0.8 --runs 3 --out "$work/cal-3" >/dev/null
same "$work/cal-1" "$work/cal-3" "calibrate, 3 ranks"

[ -z "$(ls -A "$TMPDIR" | grep pedroute-rank || true)" ] || fail "scratch directories of ranks > 0 left in $TMPDIR"

# Bad input: every rank fails alike; exit 2, the message once, nothing written.
echo '{"geometry": 1}' >"$work/bad.json"
set +e
mpi 3 study "$work/bad.json" --runs 2 --out "$work/bad-out" >"$work/bad.log" 2>&1
status=$?
set -e
[ "$status" -eq 2 ] || fail "bad scenario under mpirun: exit status $status, expected 2"
[ "$(grep -c "^error:" "$work/bad.log")" -eq 1 ] || { cat "$work/bad.log" >&2; fail "bad scenario: expected one error line"; }
[ ! -e "$work/bad-out" ] || fail "bad scenario: output directory was created"
echo "mpi: study, assign and calibrate identical for 1 and 2-3 ranks"
