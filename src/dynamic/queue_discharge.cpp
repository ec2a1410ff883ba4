// The capacity estimate (docs/dynamic-potential.md, "Queues and capacity").
#include "dynamic/queue_discharge.hpp"

#include <algorithm>
#include <cmath>

namespace pedroute {

QueueDischarge::QueueDischarge(const DynamicPotentialSetup& setup)
    : setup_(&setup), choice_(setup.nearest_exit), next_choice_(setup.nearest_exit) {
  for (const DynamicPotentialSetup::Exit& e : setup.exits)
    capacity_.push_back(setup.settings.specific_flow * e.width_m);
}

void QueueDischarge::solve(const CrowdSlowness& crowd, const FastMarchingOptions& options, double v_ref,
                           MarchingWorkspace& marcher, std::vector<double>& out) {
  const DynamicPotentialSetup& s = *setup_;
  out.assign(s.grid.spec.size(), kInfinity);
  for (std::size_t e = 0; e < s.exits.size(); ++e) {
    const DynamicPotentialSetup::Exit& exit = s.exits[e];
    marcher.solve(exit.cells, options, to_exit_);
    // The people ahead at a cell: those heading to e on cells nearer to it (half of the cell's own).
    double ahead = 0.0;
    for (int idx : exit.order) {
      const double here = choice_[idx] == static_cast<int>(e) ? crowd.people(idx) : 0.0;
      const double discharge = capacity_[e] > 0.0 ? v_ref * (ahead + 0.5 * here) / capacity_[e] : kInfinity;
      ahead += here;
      const double estimate = std::max(to_exit_[idx], discharge);
      if (estimate < out[idx]) out[idx] = estimate, next_choice_[idx] = static_cast<int>(e);
    }
  }
  std::swap(choice_, next_choice_);
}

}  // namespace pedroute
