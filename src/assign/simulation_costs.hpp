// The bridge from the simulator to the assignment drivers: which routes one replication gives each
// class's pedestrians, and the seed's assignment cost (mean travel time from the first step on a
// measurement area to arrival) per class and route of a finished run.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "assign/assignment.hpp"
#include "assign/assignment_classes.hpp"
#include "assign/class_assignment.hpp"

namespace pedroute {

struct World;
struct RunResult;
struct RunOptions;

// Per-class costs of a finished run: per route, the mean of measurement entry (or creation, if the
// pedestrian never stepped on a measurement area: ASSUMPTION a scenario without a measurement area
// measures global travel times) → arrival over the class's arrived pedestrians, each counted in the
// class of its scheduled departure (PedestrianRecord::scheduled_s).
std::vector<RouteCosts> class_costs(const RunResult& result, const AssignmentClasses& classes);

// The same for demand group `group` with n_routes routes as one class.
RouteCosts route_costs(const RunResult& result, int group, int n_routes);

// Routes of one run with `counts` per class and route: a group in one class gets route_counts (the
// simulator's seeded shuffle); a sliced group gets route_of, each class's counts shuffled over its
// pedestrians with a generator seeded by `seed`. Groups not assigned keep their scenario shares.
// The result's seed is `seed`; everything else comes from `base`.
RunOptions class_run_options(const World& world, const AssignmentClasses& classes,
                             const std::vector<std::vector<int>>& counts, std::uint64_t seed,
                             const RunOptions& base);

// Simulates `world` (which must outlive the function) with class_run_options (keep base.threads = 1:
// replications already run in parallel) and reports class_costs.
ClassRunFunction simulation_class_run_function(const World& world, const AssignmentClasses& classes,
                                               const RunOptions& base);

// One group as one class (the counts passed by the driver must sum to the group's number of
// pedestrians: its `count`, or for a flow or timetable the number it creates).
RunFunction simulation_run_function(const World& world, int group, const RunOptions& base);

}  // namespace pedroute
