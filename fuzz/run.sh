#!/usr/bin/env bash
# Builds the libFuzzer targets (preset "fuzz", clang) and runs them (docs/robustness.md):
#   scenario  the parser and validator        run  the simulation of what validates
#
#   fuzz/run.sh quick [SEED] [TARGET]   what `make test` runs: each target replays its committed
#                                       regressions, then runs a fixed number of executions (about 45 s
#                                       each) from the seed corpus with SEED (default: a fresh one,
#                                       printed), in a fresh working corpus
#   fuzz/run.sh SECONDS [SEED] [TARGET] a longer search, both targets side by side (or only TARGET),
#                                       logs in build/fuzz/TARGET.log, new inputs in
#                                       build/fuzz/corpus/TARGET, crashes in build/fuzz/TARGET-crash-*:
#                                       commit each as fuzz/regressions/TARGET/<name>.json
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-quick}
seed=${2:-$(( $(od -An -N4 -tu4 /dev/urandom) % 2147483646 + 1 ))}
targets=(${3:-scenario run})
echo "fuzz seed $seed (replay: fuzz/run.sh $budget $seed${3:+ $3})"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j 2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1

# The seed corpus: the committed one and every shipped scenario (scenarios/, cases/*/).
seeds=build/fuzz/seeds
rm -rf "$seeds" && mkdir -p "$seeds"
for f in fuzz/corpus/scenario/*.json; do cp "$f" "$seeds/corpus-${f##*/}"; done
for f in scenarios/*.json; do cp "$f" "$seeds/shipped-${f##*/}"; done
for f in cases/*/scenario.json; do cp "$f" "$seeds/case-$(basename "$(dirname "$f")").json"; done

common=(-max_len=16384 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 -seed="$seed")
fuzz_one() {  # target budget
  local target=$1 fuzzer=build/fuzz/pedroute_$1_fuzzer regressions=(fuzz/regressions/$1/*.json)
  if [ -e "${regressions[0]}" ]; then "$fuzzer" "${regressions[@]}"; fi
  if [ "$2" = quick ]; then
    local work
    work=$(mktemp -d build/fuzz/quick-$target.XXXXXX)
    # A count, not a time, so that the same seed replays the same executions (2 minutes at most).
    local runs=4000
    if [ "$target" = run ]; then runs=1000; fi
    "$fuzzer" "${common[@]}" -artifact_prefix="build/fuzz/$target-" -runs=$runs -max_total_time=120 "$work" "$seeds"
    rm -rf "$work"
  else
    mkdir -p "build/fuzz/corpus/$target"
    "$fuzzer" "${common[@]}" -artifact_prefix="build/fuzz/$target-" -max_total_time="$2" "build/fuzz/corpus/$target" "$seeds"
  fi
}

if [ "$budget" = quick ]; then
  for t in "${targets[@]}"; do fuzz_one "$t" quick; done
else
  pids=()
  for t in "${targets[@]}"; do
    fuzz_one "$t" "$budget" >"build/fuzz/$t.log" 2>&1 &
    pids+=($!)
  done
  status=0
  for p in "${pids[@]}"; do wait "$p" || status=1; done
  for t in "${targets[@]}"; do echo "== $t"; grep -E '^(stat::|#[0-9]+ *DONE)|ERROR|SUMMARY' "build/fuzz/$t.log" || true; done
  exit $status
fi
