// sim: travel-time statistics of a finished run — the one place that turns per-pedestrian records
// into means, standard deviations and maxima (summary.json, Table 1 replications, the assignment).
#pragma once

#include "common/statistics.hpp"
#include "sim/simulation.hpp"

namespace pedroute {

using TimeStats = SampleStats;

// Whether a pedestrian belongs to (group, route); group = −1: all groups; route = −2: all routes.
bool selected(const PedestrianRecord& p, int group, int route);

// Travel times of arrived pedestrians. group = −1: all groups; route = −2: all routes.
// measured = false: creation → arrival; true: measurement entry → arrival (those who entered one).
TimeStats travel_time_stats(const RunResult& result, bool measured, int group = -1, int route = -2);

}  // namespace pedroute
