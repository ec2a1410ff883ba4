// assign: the multi-class, optionally time-sliced assignment of a World — the interface for the CLI,
// the study and the Python module. Every demand group with routes (or the chosen ones) is assigned
// together, with count, flow or timetable demand alike; with settings.slice_s > 0 each group's
// pedestrians are split by scheduled departure into slices of that width (short ones merged), each
// slice a class with its own shares whose costs come from the pedestrians scheduled in it.
//
//   WorldAssignment a = assign_world(world, settings, {}, seed, threads);
//   RunOptions o = equilibrium_run_options(world, a.classes, a.result.final_shares, other_seed,
//                                          a.result.min_pedestrians_per_route);
//   RunResult r = simulate(world, o);
#pragma once

#include <cstdint>
#include <vector>

#include "assign/assignment_classes.hpp"
#include "assign/class_assignment.hpp"
#include "assign/simulation_costs.hpp"
#include "sim/simulation.hpp"

namespace pedroute {

struct World;

struct WorldAssignmentOptions {
  std::vector<int> groups;  // demand groups to assign; empty: every group with at least two routes
  RunOptions base;          // seed and routes overridden; threads forced to 1 (replications run in parallel)
};

struct WorldAssignment {
  AssignmentClasses classes;
  ClassAssignmentResult result;
};

// The groups assigned by default: every group with at least two routes.
std::vector<int> groups_with_routes(const std::vector<DemandGroup>& demand);

// The routes of a run from shares per class (simulation_costs.hpp, class_run_options; counts by
// largest remainder with at least `min_pedestrians_per_route` per route, as the driver realised
// them: pass result.min_pedestrians_per_route), e.g. to re-simulate the equilibrium with other
// seeds. With the result's final_shares and an assignment replication's seed it reproduces that
// replication of the last iteration.
RunOptions equilibrium_run_options(const World& world, const AssignmentClasses& classes,
                                   const std::vector<std::vector<double>>& shares, std::uint64_t seed,
                                   int min_pedestrians_per_route = 0, const RunOptions& base = {});

// Runs the assignment of `world` from settings.init shares per class. Throws std::invalid_argument
// if a chosen group has fewer than two routes or no pedestrians.
WorldAssignment assign_world(const World& world, const AssignmentSettings& settings,
                             const WorldAssignmentOptions& options, std::uint64_t base_seed, int threads,
                             const ClassProgressCallback& progress = {}, const MethodParameters& parameters = {});

}  // namespace pedroute
