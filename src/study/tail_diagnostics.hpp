// Diagnostics of an evacuation's long tail (why the last arrival lies far behind the mean): who
// arrives last (rank correlation of arrival time with desired speed) and whether the doors keep
// discharging at their capacity until the end (cumulative crossings per counting line over time).
#pragma once

#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace pedroute {

// Spearman's rank correlation of x and y (average ranks for ties; Pearson's r of the ranks).
// NaN if fewer than 3 pairs or either variable is constant.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

struct TailDiagnostics {
  // Spearman ρ between v0 and arrival time over arrived pedestrians: −1 means strictly the slowest
  // walkers last, 0 means arrival order is independent of desired speed.
  double speed_arrival_correlation = 0.0;
  // Mean v0 of the last 10 % to arrive divided by the mean v0 of all arrived (< 1: slow walkers last).
  double last_decile_speed_ratio = 0.0;
};
TailDiagnostics tail_diagnostics(const RunResult& result);

// How a crowd reached counting line `line` in order of free speed (RiMEA 12's first room sorts its crowd
// this way: docs/verification.md, rimea-12): over the pedestrians who crossed it forward, Spearman ρ
// between v0 and the first crossing (−1: strictly the fastest first), and the mean v0 of the first and the
// last fifth to cross (NaN with fewer than 5).
struct SpeedSorting {
  double rho = 0.0, first_fifth_v0 = 0.0, last_fifth_v0 = 0.0;
};
SpeedSorting speed_sorting(const RunResult& result, std::size_t line);

struct DoorDischarge {
  std::string line;
  int crossings = 0;             // crossings in the direction most crossed
  double flow_p_s = 0.0;         // steady_flow() (10th–90th percentile); 0 with < 10 crossings
  double first_s = 0.0, last_s = 0.0;
  std::vector<double> times_s;   // sorted forward crossing times (cumulative count = index + 1)
};
// Forward crossings of every counting line (lines nobody crossed have crossings = 0).
std::vector<DoorDischarge> door_discharge(const RunResult& result);

}  // namespace pedroute
