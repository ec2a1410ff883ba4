#include "assign/world_assignment.hpp"

#include <stdexcept>

#include "sim/world.hpp"

namespace pedroute {

std::vector<int> groups_with_routes(const std::vector<DemandGroup>& demand) {
  std::vector<int> groups;
  for (int g = 0; g < static_cast<int>(demand.size()); ++g)
    if (demand[g].routes.size() >= 2) groups.push_back(g);
  return groups;
}

RunOptions equilibrium_run_options(const World& world, const AssignmentClasses& classes,
                                   const std::vector<std::vector<double>>& shares, std::uint64_t seed,
                                   int min_pedestrians_per_route, const RunOptions& base) {
  if (shares.size() != classes.list.size()) throw std::invalid_argument("assignment: need shares for every class");
  std::vector<std::vector<int>> counts;
  for (std::size_t c = 0; c < shares.size(); ++c)
    counts.push_back(shares_to_counts(shares[c], classes.list[c].pedestrians, min_pedestrians_per_route));
  return class_run_options(world, classes, counts, seed, base);
}

WorldAssignment assign_world(const World& world, const AssignmentSettings& settings,
                             const WorldAssignmentOptions& options, std::uint64_t base_seed, int threads,
                             const ClassProgressCallback& progress, const MethodParameters& parameters) {
  const std::vector<DemandGroup>& demand = world.input.demand;
  const std::vector<int> groups = options.groups.empty() ? groups_with_routes(demand) : options.groups;
  if (groups.empty()) throw std::invalid_argument("assignment: no demand group lists two or more routes");
  for (int g : groups)
    if (g >= 0 && g < static_cast<int>(demand.size()) && demand[g].routes.size() < 2)
      throw std::invalid_argument("assignment: demand group '" + demand[g].name + "' needs at least two routes");
  WorldAssignment out;
  out.classes = assignment_classes(demand, groups, settings.slice_s, settings.min_class_pedestrians);
  std::vector<ClassDemand> classes;
  for (const AssignmentClass& k : out.classes.list)
    classes.push_back({.group = k.group, .pedestrians = k.pedestrians, .initial = initial_shares(settings.init, k.n_routes)});
  RunOptions base = options.base;
  base.threads = 1;
  out.result = assign_classes(settings, classes, simulation_class_run_function(world, out.classes, base), base_seed,
                              threads, progress, parameters);
  return out;
}

}  // namespace pedroute
