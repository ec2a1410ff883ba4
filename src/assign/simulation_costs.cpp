#include "assign/simulation_costs.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/apportion.hpp"
#include "sim/simulation.hpp"

namespace pedroute {

RouteCosts route_costs(const RunResult& result, int group, int n_routes) {
  RouteCosts c;
  c.mean_travel_time_s.assign(n_routes, std::numeric_limits<double>::quiet_NaN());
  c.arrived.assign(n_routes, 0);
  std::vector<double> sum(n_routes, 0.0);
  for (const PedestrianRecord& p : result.pedestrians) {
    if (p.group != group || p.route < 0 || p.route >= n_routes || !std::isfinite(p.arrival_s)) continue;
    const double start = std::isfinite(p.measurement_entry_s) ? p.measurement_entry_s : p.created_s;
    sum[p.route] += p.arrival_s - start;
    ++c.arrived[p.route];
  }
  for (int r = 0; r < n_routes; ++r)
    if (c.arrived[r] > 0) c.mean_travel_time_s[r] = sum[r] / c.arrived[r];
  c.mean_global_s = result.mean_travel_time_s();
  c.last_arrival_s = result.last_arrival_s();
  return c;
}

RunFunction simulation_run_function(const World& world, int group, const RunOptions& base) {
  if (group < 0 || group >= static_cast<int>(world.input.demand.size()))
    throw std::invalid_argument("assignment: no demand group " + std::to_string(group));
  return [&world, group, base](const std::vector<int>& counts, std::uint64_t seed) {
    RunOptions options = base;
    options.seed = seed;
    options.route_counts.assign(world.input.demand.size(), {});
    for (std::size_t g = 0; g < world.input.demand.size(); ++g) {
      const DemandGroup& d = world.input.demand[g];
      if (static_cast<int>(g) == group) {
        options.route_counts[g] = counts;
      } else if (!d.routes.empty()) {
        // Other groups keep their scenario shares.
        std::vector<double> shares;
        for (const RouteChoice& r : d.routes) shares.push_back(r.share);
        options.route_counts[g] = counts_from_shares(shares, static_cast<int>(scheduled_departures(d).size()));
      }
    }
    return route_costs(simulate(world, options), group, static_cast<int>(counts.size()));
  };
}

}  // namespace pedroute
