#include "scenario/assignment_group.hpp"

#include <algorithm>

namespace pedroute {

namespace {

AssignmentGroup checked_group(const Scenario& scenario, int g, const std::string& file) {
  const DemandGroup& d = scenario.demand[g];
  const std::string pointer = "/demand/" + std::to_string(g);
  if (d.routes.size() < 2) throw ScenarioError(file, pointer + "/routes", "need at least two routes");
  AssignmentGroup out;
  out.index = g;
  out.total = static_cast<int>(scheduled_departures(d).size());
  if (out.total <= 0)
    throw ScenarioError(file, d.over_time() ? pointer : pointer + "/count",
                        "assignment needs pedestrians (a count > 0, a flow or a timetable)");
  for (std::size_t r = 0; r < d.routes.size(); ++r)
    out.route_names.push_back(d.routes[r].name.empty() ? "route " + std::to_string(r + 1) : d.routes[r].name);
  return out;
}

int group_named(const Scenario& scenario, const std::string& name, const std::string& file) {
  for (int g = 0; g < static_cast<int>(scenario.demand.size()); ++g)
    if (scenario.demand[g].name == name) return g;
  throw ScenarioError(file, "/demand", "no demand group named '" + name + "'");
}

int first_with_routes(const Scenario& scenario, const std::string& file) {
  for (int g = 0; g < static_cast<int>(scenario.demand.size()); ++g)
    if (!scenario.demand[g].routes.empty()) return g;
  throw ScenarioError(file, "/demand", "no demand group lists routes");
}

}  // namespace

std::vector<AssignmentGroup> assignment_groups(const Scenario& scenario, const std::vector<std::string>& names,
                                               const std::string& file) {
  std::vector<int> indices;
  if (names.empty()) {
    for (int g = 0; g < static_cast<int>(scenario.demand.size()); ++g)
      if (scenario.demand[g].routes.size() >= 2) indices.push_back(g);
    // None with two routes: the first group with routes says why.
    if (indices.empty()) indices.push_back(first_with_routes(scenario, file));
  } else {
    for (const std::string& name : names) {
      const int g = group_named(scenario, name, file);
      if (std::find(indices.begin(), indices.end(), g) == indices.end()) indices.push_back(g);
    }
  }
  std::vector<AssignmentGroup> out;
  for (int g : indices) out.push_back(checked_group(scenario, g, file));
  return out;
}

AssignmentGroup assignment_group(const Scenario& scenario, const std::string& name, const std::string& file) {
  return checked_group(scenario, name.empty() ? first_with_routes(scenario, file) : group_named(scenario, name, file), file);
}

}  // namespace pedroute
