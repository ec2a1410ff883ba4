// assign: the multi-class driver. Every class (a demand group, or a group's departure-time slice:
// assignment_classes.hpp) has its own route shares; one run per replication simulates all classes
// together, and each method's share update (seed Eq. 1, Gawron, MSA, Vissim-style) is applied per
// class with that class's pooled mean times. The relative gap is reported per class, per group and
// overall, each weighted by pedestrians per route. With one class this is exactly assign().
// Like assign(), independent of the simulator: the caller supplies the run function.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "assign/assignment.hpp"

namespace pedroute {

// What the driver needs of a class: its demand group (for the per-group gap), its pedestrians per
// replication and its initial shares (one per route, summing to 1).
struct ClassDemand {
  int group = 0;
  int pedestrians = 0;
  std::vector<double> initial;
};

// One replication with counts per class and route → costs per class (RouteCosts per class, each
// carrying the run's global mean and last arrival). Thread-safe, a pure function of (counts, seed).
using ClassRunFunction =
    std::function<std::vector<RouteCosts>(const std::vector<std::vector<int>>& counts, std::uint64_t seed)>;

// One iteration: every class's record (as assign() records a single group) and the aggregates.
struct ClassIterationRecord {
  int iteration = 0;                    // 1-based
  int runs = 0;                         // simulations so far (iteration·R)
  std::vector<IterationRecord> classes; // per class
  std::vector<double> group_gap;        // per entry of ClassAssignmentResult::groups
  double relative_gap = 0.0;            // Σ_c Σ_r f (t − t_min,c) / Σ_c Σ_r f t, over loaded routes
  double significant_gap = 0.0;         // the same sum of each class's significant excess
  double noise_floor = 0.0;             // the same sum of each class's noise band (NaN for R = 1)
  double overall_mean_s = 0.0;          // pooled over every class's arrived pedestrians
  double mean_global_s = 0.0;           // mean over replications (all pedestrians of the run)
  double last_arrival_s = 0.0;          // mean over replications
};

struct ClassAssignmentResult {
  AssignmentMethod method = AssignmentMethod::Seed;
  std::string init;
  int replications = 1;
  int min_pedestrians_per_route = 0;  // the probe the counts were realised with (0 for the seed method)
  std::vector<int> groups;            // the classes' groups, each once, in order of first appearance
  std::vector<int> class_pedestrians;
  std::vector<ClassIterationRecord> iterations;
  bool converged = false;
  std::string stop_reason;
  std::vector<std::vector<double>> final_shares;  // per class: the shares of the last simulated iteration
  std::vector<std::vector<int>> final_counts;

  // Class c as a single-group result (for the per-class files and figures).
  AssignmentResult class_result(int c) const;
};

using ClassProgressCallback = std::function<void(const ClassIterationRecord&)>;

// Relative gap of several classes together: Σ f_r (t_r − t_min) / Σ f_r t_r with t_min per class.
double classes_relative_gap(const std::vector<std::vector<int>>& counts, const std::vector<std::vector<double>>& times);

// Stops when every class meets the method's rule (seed: spread ≤ spread_tolerance_s; the others:
// significant gap ≤ gap_tolerance in consecutive iterations, which with R = 1 is the raw gap), or at
// max_iterations. threads ≤ 0: all cores.
ClassAssignmentResult assign_classes(const AssignmentSettings& settings, const std::vector<ClassDemand>& classes,
                                     const ClassRunFunction& run, std::uint64_t base_seed, int threads,
                                     const ClassProgressCallback& progress = {},
                                     const MethodParameters& parameters = {});

// Empty, or a warning when the last iteration's largest class noise floor exceeds 3·gap_tolerance:
// a stop "within noise" then says little, and the message names the replications per iteration
// that would bring the floor to 2·gap_tolerance (the floor falls as 1/√R).
std::string noise_warning(const ClassAssignmentResult& result, double gap_tolerance);

}  // namespace pedroute
