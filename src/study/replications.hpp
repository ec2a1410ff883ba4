// Many seeded runs of one configuration, in parallel across runs (each run single-threaded, so the
// result is independent of the thread count), reduced to the statistics of the seed's Table 1.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace pedroute {

struct RunSummary {
  std::uint64_t seed = 0;
  int created = 0;
  int arrived = 0;
  bool timed_out = false;
  double mean_travel_time_s = 0.0;  // global: creation → arrival
  double last_arrival_s = 0.0;
  double mean_measured_travel_time_s = 0.0;  // measurement entry → arrival
  std::vector<int> line_totals;               // crossings per counting line (both directions)
  double speed_arrival_correlation = 0.0;     // tail_diagnostics(): Spearman ρ(v0, arrival time)
  double last_decile_speed_ratio = 0.0;       // mean v0 of the last 10 % to arrive / mean v0 of all
  std::vector<double> group_mean_travel_time_s;  // per demand group (NaN: nobody arrived)
  std::vector<int> exit_arrived;                 // per destination area (outputs::destination_areas order)
  std::vector<double> exit_mean_travel_time_s;   // per destination area (NaN: nobody left there)
};

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n − 1)
};
MeanSd mean_sd(const std::vector<double>& values);

struct ColumnResult {
  std::vector<RunSummary> runs;
  MeanSd average;  // of the per-run mean global travel time
  MeanSd last;     // of the per-run last arrival
  std::vector<MeanSd> line_totals;
  MeanSd speed_arrival_correlation;
  MeanSd last_decile_speed_ratio;
  std::vector<MeanSd> group_average;  // per demand group: of the per-run mean travel time
  std::vector<MeanSd> exit_arrived;   // per destination area
  std::vector<MeanSd> exit_average;   // per destination area: of the per-run mean travel time there
};

// exits: the destination areas to report, in order (outputs::destination_areas of the run's world).
RunSummary summarise(const RunResult& result, std::uint64_t seed, const std::vector<int>& exits = {});
// The column statistics of a set of runs (also used for runs read back from a study's cache).
ColumnResult reduce_column(std::vector<RunSummary> runs);

// Runs seeds first_seed, first_seed + 1, ... with `base` options (seed and threads overridden).
// on_run_done(k) is called after each finished run (from worker threads; keep it thread-safe).
ColumnResult run_replications(const World& world, const RunOptions& base, int runs, std::uint64_t first_seed,
                              int threads, const std::function<void()>& on_run_done = {});

}  // namespace pedroute
