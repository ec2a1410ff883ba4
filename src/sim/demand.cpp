#include "sim/demand.hpp"

#include <algorithm>

namespace pedroute {

std::vector<double> scheduled_departures(const DemandGroup& group) {
  std::vector<double> times(static_cast<std::size_t>(std::max(0, group.count)), 0.0);
  for (const FlowPeriod& f : group.flow) {
    if (!(f.per_hour > 0.0) || !(f.end_s > f.start_s)) continue;
    const double interval = 3600.0 / f.per_hour;
    for (long k = 0;; ++k) {
      const double t = f.start_s + static_cast<double>(k) * interval;
      if (t >= f.end_s - 1e-9) break;
      times.push_back(t);
    }
  }
  for (const Batch& b : group.timetable) times.insert(times.end(), static_cast<std::size_t>(std::max(0, b.count)), b.time_s);
  // Stable: periods and batches may be given in any order; equal times keep their listed order.
  std::stable_sort(times.begin(), times.end());
  return times;
}

}  // namespace pedroute
