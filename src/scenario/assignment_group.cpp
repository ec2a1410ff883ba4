#include "scenario/assignment_group.hpp"

namespace pedroute {

AssignmentGroup assignment_group(const Scenario& scenario, const std::string& name, const std::string& file) {
  AssignmentGroup out;
  for (int g = 0; g < static_cast<int>(scenario.demand.size()); ++g) {
    const DemandGroup& d = scenario.demand[g];
    if (name.empty() ? !d.routes.empty() : d.name == name) {
      out.index = g;
      break;
    }
  }
  if (out.index < 0)
    throw ScenarioError(file, "/demand", name.empty() ? "no demand group lists routes" : "no demand group named '" + name + "'");
  const DemandGroup& d = scenario.demand[out.index];
  const std::string pointer = "/demand/" + std::to_string(out.index);
  if (d.routes.size() < 2) throw ScenarioError(file, pointer + "/routes", "need at least two routes");
  if (d.count <= 0) throw ScenarioError(file, pointer + "/count", "assignment needs a count > 0");
  out.total = d.count;
  for (std::size_t r = 0; r < d.routes.size(); ++r)
    out.route_names.push_back(d.routes[r].name.empty() ? "route " + std::to_string(r + 1) : d.routes[r].name);
  return out;
}

}  // namespace pedroute
