// The assignment driver with the real simulator on a toy: a hall split by a long block into a
// short, narrow passage (A, 1 m) and a long, wide one (B, 2 m, ≈ 14 m longer). The reference
// equilibrium is computed by hand from what single-route runs give: free travel time τ_r (one
// pedestrian) and discharge capacity C_r (everyone on that route). With N pedestrians starting
// together, a queue discharging at C_r makes the mean travel time ≈ τ_r + n_r/(2 C_r), so the
// equilibrium τ_A + n_A/(2 C_A) = τ_B + (N − n_A)/(2 C_B) gives
//   n_A = (τ_B − τ_A + N/(2 C_B)) / (1/(2 C_A) + 1/(2 C_B)).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "assign/assignment.hpp"
#include "assign/simulation_costs.hpp"
#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace pedroute {
namespace {

constexpr int kPedestrians = 100;

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

Scenario two_corridors(int pedestrians) {
  Scenario sc;
  sc.name = "two corridors";
  sc.geometry.walkable = {rect(0, 0, 30, 14)};
  sc.geometry.obstacles = {rect(6, 1, 24, 12)};  // passage A: y ∈ [0, 1]; passage B: y ∈ [12, 14]
  sc.geometry.areas = {
      {"start", AreaKind::Origin, rect(0, 0, 5, 8)},  // 40 m²: 2.5 P/m²
      {"measure", AreaKind::Measurement, rect(0, 0, 5.5, 14)},  // covers the origin: cost = global time
      {"via A", AreaKind::Intermediate, rect(23, 0, 24, 1)},
      {"via B", AreaKind::Intermediate, rect(23, 12, 24, 14)},
      {"end", AreaKind::Destination, rect(28, 0, 30, 5)},
  };
  sc.model.types = builtin_pedestrian_types(sc.model.params);
  DemandGroup g;
  g.name = "crowd";
  g.origin = "start";
  g.destinations = {"end"};
  g.count = pedestrians;
  g.routes = {{{"via A", "end"}, 0.5, "route 1"}, {{"via B", "end"}, 0.5, "route 2"}};
  sc.demand = {g};
  return sc;
}

TEST(AssignToy, TwoCorridorsReachTheCapacityEquilibrium) {
  const World world = build_world(two_corridors(kPedestrians));
  const World lone = build_world(two_corridors(1));
  const RunFunction run = simulation_run_function(world, 0, RunOptions{});
  const RunFunction run_lone = simulation_run_function(lone, 0, RunOptions{});

  // Single-route reference runs (mean of 3 seeds).
  double tau[2] = {0, 0}, capacity[2] = {0, 0}, all_on_a_mean = 0.0;
  for (int r = 0; r < 2; ++r) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      std::vector<int> one(2, 0), all(2, 0);
      one[r] = 1;
      all[r] = kPedestrians;
      // τ: mean travel time of a lone pedestrian (several seeds: speeds differ).
      tau[r] += run_lone(one, seed).mean_travel_time_s[r] / 3.0;
      RunOptions o;
      o.seed = seed;
      o.route_counts = {all};
      const RunResult res = simulate(world, o);
      if (r == 0) all_on_a_mean += route_costs(res, 0, 2).mean_travel_time_s[0] / 3.0;
      std::vector<double> arrivals;
      for (const auto& p : res.pedestrians)
        if (std::isfinite(p.arrival_s)) arrivals.push_back(p.arrival_s);
      ASSERT_EQ(static_cast<int>(arrivals.size()), kPedestrians);
      std::sort(arrivals.begin(), arrivals.end());
      // Discharge rate over the middle 80 % of arrivals (start and end effects excluded).
      const std::size_t a = arrivals.size() / 10, b = arrivals.size() - 1 - arrivals.size() / 10;
      capacity[r] += (b - a) / (arrivals[b] - arrivals[a]) / 3.0;
    }
  }
  const double n_a = (tau[1] - tau[0] + kPedestrians / (2 * capacity[1])) /
                     (1 / (2 * capacity[0]) + 1 / (2 * capacity[1]));
  const double expected_share_a = std::clamp(n_a / kPedestrians, 0.0, 1.0);
  std::printf("tau = %.1f / %.1f s, capacity = %.2f / %.2f P/s, hand equilibrium share A = %.3f\n", tau[0], tau[1],
              capacity[0], capacity[1], expected_share_a);
  ASSERT_GT(capacity[1], capacity[0]);  // the wider passage discharges faster
  ASSERT_GT(tau[1], tau[0]);            // the longer passage takes longer when empty

  // Gawron and the Vissim-style rule must reach it from both starts within 20 iterations (R = 2;
  // Gawron from 97 % needs ~15: its step shrinks with the cost difference, small on this toy);
  // Eq. 1 is run for the record (docs/assignment.md) and must at least move the right way.
  for (AssignmentMethod m : {AssignmentMethod::Seed, AssignmentMethod::Gawron, AssignmentMethod::Vissim}) {
    for (const std::string init : {"equal", "shortest-97"}) {
      AssignmentSettings s;
      s.method = m;
      s.init = init;
      s.replications = 2;
      s.max_iterations = 20;
      // Where the methods go, not the stop rule: with R = 2 the noise-aware rule would stop within a
      // noise floor of 0.02–0.06 after a few iterations (docs/assignment.md), so no noise margin here.
      MethodParameters no_margin;
      no_margin.gap_noise_z = 0.0;
      const AssignmentResult res = assign(s, kPedestrians, 2, initial_shares(init, 2), run, 7, 2, {}, no_margin);
      const IterationRecord& last = res.iterations.back();
      std::printf("%s %s: %zu iterations (%d runs), share A %.3f → %.3f, times %.1f / %.1f s, gap %.4f, mean %.1f s\n",
                  method_name(m).c_str(), init.c_str(), res.iterations.size(), last.runs, res.iterations[0].shares[0],
                  last.shares[0], last.mean_travel_time_s[0], last.mean_travel_time_s[1], last.relative_gap,
                  last.overall_mean_s);
      SCOPED_TRACE(method_name(m) + " " + init);
      if (m == AssignmentMethod::Seed) {
        EXPECT_LT(std::abs(last.shares[0] - expected_share_a),
                  std::abs(res.iterations[0].shares[0] - expected_share_a) + 0.02);
        continue;
      }
      // Within 8 points of the hand equilibrium (the queue model ignores the spread of arrivals at
      // the passages; 1 pedestrian = 1 point).
      EXPECT_NEAR(last.shares[0], expected_share_a, 0.08);
      // Wardrop: the two routes' mean times end close (within 5 % of the mean) ...
      EXPECT_LT(std::abs(last.mean_travel_time_s[0] - last.mean_travel_time_s[1]), 0.05 * last.overall_mean_s);
      // ... and the equilibrium is faster on average than sending everyone the short way.
      EXPECT_LT(last.overall_mean_s, all_on_a_mean);
    }
  }
}

}  // namespace
}  // namespace pedroute
