// assign: travel-time user-equilibrium route assignment (seed §3, spec §6), independent of the
// simulator. The driver iterates: shares → integer counts → R replications of a caller-supplied
// RunFunction (in parallel, common random numbers) → pooled mean travel time per route → a method's
// share update (seed Eq. 1, Gawron 1998, MSA, Vissim-style 1/n) → stop by the method's rule.
// Route index 0 is the shortest route (routes are named "route 1".."route n" by length).
// Everything is a pure function of its inputs and base_seed: identical for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "assign/assignment_settings.hpp"

namespace pedroute {

// What one simulation replication reports for given per-route pedestrian counts.
struct RouteCosts {
  std::vector<double> mean_travel_time_s;  // per route, measurement entry → arrival; NaN if none arrived
  std::vector<int> arrived;                // per route, pedestrians that arrived (the mean's sample size)
  double mean_global_s = 0.0;              // creation → arrival, all pedestrians
  double last_arrival_s = 0.0;             // time the last pedestrian arrived
};

// Must be thread-safe (it is called concurrently for different replications) and a pure function
// of (counts, seed).
using RunFunction = std::function<RouteCosts(const std::vector<int>& counts, std::uint64_t seed)>;

// Tuning of the methods beyond AssignmentSettings (defaults documented in docs/assignment.md).
struct MethodParameters {
  double seed_gain = 0.1;      // Eq. 1: Δp = gain·(t_max − t_min)/(t_max + t_min)
  double gawron_a = 2.0;       // Gawron g(x) = exp(a·x/(1 − x²)); SUMO: 0.05 (duarouter), 0.5 (duaIterate)
  double gawron_beta = 0.9;    // cost memory c ← β·t_measured + (1 − β)·c (SUMO: 0.3 duarouter, 0.9 duaIterate)
  double vissim_gain = 10.0;   // share removed = (1/n)·p·min(1, gain·(t − t̄)/t̄)
  // Better methods (gawron, msa, vissim) keep at least this many pedestrians on every route, so
  // every route always has a measured cost and can gain share. The seed method uses 0 (Eq. 1 as is).
  int min_pedestrians_per_route = 1;
  int consecutive_gap_iterations = 2;  // better methods stop after this many iterations with gap ≤ tol
  // Better methods with R ≥ 2: only the part of a route's excess beyond gap_noise_z standard errors
  // of the difference counts towards the stop (significant_gap.hpp). The seed method ignores it.
  double gap_noise_z = 2.0;
  // ... and only while the noise floor is at most this many gap_tolerances: beyond it "within noise"
  // says nothing (e.g. a nearly empty fastest route, whose one probe pedestrian's time is the
  // noisiest of all); the run goes on, to max_iterations if R is too small.
  double max_noise_floor_ratio = 5.0;
  bool common_random_numbers = true;   // replication r uses the same seed in every iteration
};

// One iteration of the assignment: the loads simulated and what came out (pooled over replications).
struct IterationRecord {
  int iteration = 0;                        // 1-based
  std::vector<double> shares;               // route choice ratios simulated in this iteration
  std::vector<int> counts;                  // pedestrians per route (sum = total)
  std::vector<double> mean_travel_time_s;   // pooled over replications; NaN when unloaded
  std::vector<int> arrived;                 // summed over replications
  double overall_mean_s = 0.0;              // pooled mean over all arrived pedestrians
  double spread_s = 0.0;                    // max − min of mean times over loaded routes
  double relative_gap = 0.0;                // Σ f(t − t_min) / Σ f·t over loaded routes
  std::vector<double> standard_error_s;     // per route, of the pooled mean from the replications' spread; NaN if unknown
  double significant_gap = 0.0;             // the gap beyond its noise (significant_gap.hpp); = relative_gap for R = 1
  double noise_floor = 0.0;                 // the raw gap noise alone could produce (z SEs); NaN for R = 1
  double mean_global_s = 0.0;               // mean over replications
  double last_arrival_s = 0.0;              // mean over replications
  int runs = 0;                             // simulations so far (iteration·R)
};

struct AssignmentResult {
  AssignmentMethod method = AssignmentMethod::Seed;
  std::string init;
  int total_pedestrians = 0;
  int replications = 1;
  std::vector<IterationRecord> iterations;
  bool converged = false;
  std::string stop_reason;
  std::vector<double> final_shares;  // the shares of the last simulated iteration
  std::vector<int> final_counts;
};

using ProgressCallback = std::function<void(const IterationRecord&)>;

// ---- building blocks (pure, tested on their own) ----

std::string method_name(AssignmentMethod method);  // "seed" | "gawron" | "msa" | "vissim"

// "equal": 1/n each; "shortest-97": 97 % on route 0, the rest split equally. Throws
// std::invalid_argument on an unknown name.
std::vector<double> initial_shares(const std::string& init, int n_routes);

// Largest-remainder apportionment: floor(p·N) each, the remaining pedestrians to the largest
// fractional parts (ties: lower route index). Then every route below min_count takes pedestrians,
// one at a time, from the route with the most (ties: lower index). Sum is exactly `total`.
std::vector<int> shares_to_counts(const std::vector<double>& shares, int total, int min_count = 0);

// Σ f_r (t_r − t_min) / Σ f_r t_r over routes with f_r > 0 and a known time (NaN otherwise).
double relative_gap(const std::vector<int>& counts, const std::vector<double>& times);
// max − min of t_r over routes with f_r > 0 and a known time (0 if fewer than two).
double travel_time_spread(const std::vector<int>& counts, const std::vector<double>& times);

// Seed of replication r (of iteration `iteration`, 1-based, used only without common random numbers).
std::uint64_t replication_seed(std::uint64_t base_seed, int iteration, int replication, bool common_random_numbers);

// Pools R replications: per-route mean weighted by arrivals, global values averaged.
RouteCosts pool_replications(const std::vector<RouteCosts>& runs, int n_routes);

// The shares normalised, then every one raised to at least p_min (the deficit taken from the shares
// above p_min in proportion to their excess); p_min ≤ 0: normalised only.
std::vector<double> floor_shares(std::vector<double> shares, double p_min);

// Memory the methods carry between iterations.
struct MethodState {
  std::vector<double> cost;  // last known (seed, msa, vissim) or smoothed (gawron) cost; NaN = never known
};

// The next shares from the current shares and this iteration's measured times (NaN = unloaded).
// `iteration` is the 1-based index of the iteration just simulated.
std::vector<double> next_shares(AssignmentMethod method, const MethodParameters& parameters,
                                const std::vector<double>& shares, const std::vector<int>& counts,
                                const std::vector<double>& times, int iteration, int total_pedestrians,
                                MethodState& state);

// ---- the driver ----

// Runs the assignment of one group from `initial` shares (size n_routes, summing to 1): the
// one-class case of assign_classes() (class_assignment.hpp). threads ≤ 0: all cores.
AssignmentResult assign(const AssignmentSettings& settings, int total_pedestrians, int n_routes,
                        std::vector<double> initial, const RunFunction& run, std::uint64_t base_seed,
                        int threads, const ProgressCallback& progress = {},
                        const MethodParameters& parameters = {});

}  // namespace pedroute
