#!/usr/bin/env bash
# Builds the scenario fuzzer (preset "fuzz", clang) and runs it (docs/robustness.md).
#   fuzz/run.sh quick      what `make test` runs: the committed regressions once each, then 4000
#                          executions from the shipped scenarios with a fixed seed (about 20-60 s)
#   fuzz/run.sh SECONDS    a longer search (e.g. fuzz/run.sh 3600); new inputs go to build/fuzz/corpus,
#                          crashes to build/fuzz/crash-*: commit each as fuzz/regressions/<name>.json
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-quick}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j 2
fuzzer=build/fuzz/pedroute_scenario_fuzzer
work=build/fuzz/corpus
mkdir -p "$work"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
regressions=(fuzz/regressions/*.json)
if [ -e "${regressions[0]}" ]; then "$fuzzer" "${regressions[@]}"; fi
common=(-max_len=16384 -timeout=30 -rss_limit_mb=2048 -artifact_prefix=build/fuzz/ -print_final_stats=1)
if [ "$budget" = quick ]; then
  "$fuzzer" "${common[@]}" -seed=1 -runs=4000 -max_total_time=120 "$work" fuzz/corpus/scenario
else
  "$fuzzer" "${common[@]}" -max_total_time="$budget" "$work" fuzz/corpus/scenario
fi
