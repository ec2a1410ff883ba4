#include "sim/travel_times.hpp"

#include <cmath>
#include <vector>

namespace pedroute {
bool selected(const PedestrianRecord& p, int group, int route) {
  return (group == -1 || p.group == group) && (route == -2 || p.route == route);
}

TimeStats travel_time_stats(const RunResult& result, bool measured, int group, int route) {
  std::vector<double> times;
  for (const PedestrianRecord& p : result.pedestrians) {
    if (!selected(p, group, route) || std::isnan(p.arrival_s)) continue;
    const double start = measured ? p.measurement_entry_s : p.created_s;
    if (!std::isnan(start)) times.push_back(p.arrival_s - start);
  }
  return sample_stats(times);
}

}  // namespace pedroute
