// The noise-aware stop rule (assign/significant_gap.hpp): standard errors from the replications'
// spread, the significant gap on constructed costs, the driver on the noisy linear-cost network
// (tests/support/assign_fake_network.hpp), and the seed method untouched by it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "assign/assignment.hpp"
#include "assign/class_assignment.hpp"
#include "assign/significant_gap.hpp"
#include "../support/assign_fake_network.hpp"

namespace pedroute {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

RouteCosts costs(std::vector<double> times, std::vector<int> arrived) {
  return RouteCosts{.mean_travel_time_s = std::move(times), .arrived = std::move(arrived)};
}

TEST(SignificantGap, StandardErrorsFromTheReplicationsSpread) {
  // Route 1: means 10 and 12 → sd √2, SE √2/√2 = 1. Route 2: one replication only → unknown.
  // Route 3: 20, 20, 23 → mean 21, sd √3, SE 1.
  const std::vector<RouteCosts> runs{costs({10.0, kNaN, 20.0}, {5, 0, 5}), costs({12.0, 30.0, 20.0}, {5, 3, 5}),
                                     costs({kNaN, kNaN, 23.0}, {0, 0, 5})};
  const std::vector<double> se = route_standard_errors(runs, 3);
  EXPECT_DOUBLE_EQ(se[0], 1.0);
  EXPECT_TRUE(std::isnan(se[1]));
  EXPECT_DOUBLE_EQ(se[2], 1.0);
  EXPECT_TRUE(std::isnan(route_standard_errors({runs[0]}, 3)[0]));  // R = 1: no spread
}

TEST(SignificantGap, HandComputed) {
  // t_min = 100 (SE 1), route 2 at 110 (SE 1): margin 2·√2 ≈ 2.83 s; route 3 at 101 (SE 1) is within it.
  const std::vector<int> f{10, 10, 10};
  const std::vector<double> t{100.0, 110.0, 101.0}, se{1.0, 1.0, 1.0};
  const GapMeasures g = gap_measures({gap_terms(f, t, se)});
  const double total = 10.0 * 311.0, margin = 2.0 * std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(g.raw, 10.0 * 11.0 / total);
  EXPECT_DOUBLE_EQ(g.raw, relative_gap(f, t));
  EXPECT_DOUBLE_EQ(g.significant, 10.0 * (10.0 - margin) / total);
  EXPECT_DOUBLE_EQ(g.noise_floor, 2.0 * 10.0 * margin / total);
  // Unknown standard errors (R = 1): the significant gap is the raw gap, the floor unknown.
  const GapMeasures one = gap_measures({gap_terms(f, t, {kNaN, kNaN, kNaN})});
  EXPECT_DOUBLE_EQ(one.significant, one.raw);
  EXPECT_TRUE(std::isnan(one.noise_floor));
  // Classes add numerators and denominators, as the raw gap does.
  const GapMeasures two = gap_measures({gap_terms(f, t, se), gap_terms({5, 5}, {50.0, 50.0}, {1.0, 1.0})});
  EXPECT_DOUBLE_EQ(two.raw, 110.0 / (total + 500.0));
  // A probe pedestrian on a slower route is kept there by the method: its excess does not count.
  const GapMeasures probe = gap_measures({gap_terms({30, 1}, {100.0, 150.0}, {kNaN, kNaN}, 2.0, 1)});
  EXPECT_DOUBLE_EQ(probe.raw, 50.0 / 3150.0);
  EXPECT_EQ(probe.significant, 0.0);
  EXPECT_DOUBLE_EQ(gap_measures({gap_terms({30, 3}, {100.0, 150.0}, {kNaN, kNaN}, 2.0, 1)}).significant,
                   2.0 * 50.0 / 3450.0);
  EXPECT_TRUE(std::isnan(gap_measures({gap_terms({0, 0}, {kNaN, kNaN}, {kNaN, kNaN})}).raw));
}

// R replications of four routes with 50 pedestrians each and the given true times; each replication's
// route mean has noise sd `sigma` (drawn from (seed, replication, route)).
std::vector<RouteCosts> noisy_runs(const std::vector<double>& truth, double sigma, int R, std::uint64_t seed) {
  std::vector<RouteCosts> runs;
  for (int i = 0; i < R; ++i) {
    RouteCosts c = costs(truth, std::vector<int>(truth.size(), 50));
    for (std::size_t r = 0; r < truth.size(); ++r)
      c.mean_travel_time_s[r] += sigma * testing::LinearNetwork::standard_normal(seed * 1000003u + i * 101u + r);
    runs.push_back(c);
  }
  return runs;
}

// Fractions of seeds whose raw and significant gap are within 0.005.
std::pair<double, double> fractions_within(const std::vector<double>& truth, int R) {
  const int n_seeds = 400;
  int raw = 0, significant = 0;
  for (int seed = 1; seed <= n_seeds; ++seed) {
    const std::vector<RouteCosts> runs = noisy_runs(truth, 4.0, R, seed);
    const RouteCosts pooled = pool_replications(runs, 4);
    const GapMeasures g =
        gap_measures({gap_terms(pooled.arrived, pooled.mean_travel_time_s, route_standard_errors(runs, 4))});
    raw += g.raw <= 0.005;
    significant += g.significant <= 0.005;
  }
  return {static_cast<double>(raw) / n_seeds, static_cast<double>(significant) / n_seeds};
}

TEST(SignificantGap, EqualTrueTimesWithNoiseAreWithinNoise) {
  // 100 s on every route, sd 4 s per replication mean, R = 4 (SE 2 s): the raw gap is ≈ 0.02, far
  // above 0.005, in nearly every draw; the significant gap is within 0.005 in nearly every draw.
  // With R = 2 each standard error has one degree of freedom and is often too small, so fewer draws
  // pass (printed: the fractions docs/assignment.md quotes).
  const double at_least[] = {0.6, 0.85, 0.92};
  int k = 0;
  for (int R : {2, 4, 8}) {
    const auto [raw, significant] = fractions_within({100.0, 100.0, 100.0, 100.0}, R);
    std::printf("equal true times, R = %d: raw gap ≤ 0.005 in %.3f, significant gap in %.3f of 400 draws\n", R, raw,
                significant);
    EXPECT_LT(raw, 0.1) << R;
    EXPECT_GT(significant, at_least[k++]) << R;
  }
}

TEST(SignificantGap, ATenPercentDifferenceIsNotNoise) {
  // One route 10 % slower (110 s): a real deviation. R = 4: SE 2 s, margin ≈ 5.7 s < 10 s.
  const double at_most[] = {0.4, 0.15, 0.02};
  int k = 0;
  for (int R : {2, 4, 8}) {
    const auto [raw, significant] = fractions_within({100.0, 100.0, 100.0, 110.0}, R);
    std::printf("one route 10 %% slower, R = %d: significant gap ≤ 0.005 in %.3f of 400 draws\n", R, significant);
    EXPECT_EQ(raw, 0.0) << R;
    EXPECT_LT(significant, at_most[k++]) << R;
  }
}

// Gawron from the equal start on the linear-cost network with noise 30 s per pedestrian (≈ 2.7 s on a
// route mean of 128, 1.3 s pooled over R = 4), gap_tolerance 0.01: without the noise margin (z = 0)
// the rule takes 6–40 iterations; with it the rule stops in every seed within a few (together less
// than half as many), and the true (noise-free) gap
// where it stops is within the tolerance plus the probe's part (≈ 0.002) plus the margin the known
// noise allows on the least loaded used route (66 pedestrians at equilibrium):
// z·√2·30/√(4·66)/91.7 ≈ 0.057.
TEST(SignificantGap, DriverStopsWithinNoiseOnTheNoisyNetwork) {
  const testing::LinearNetwork net = testing::four_route_network(30.0);
  AssignmentSettings s;
  s.method = AssignmentMethod::Gawron;
  s.replications = 4;
  s.max_iterations = 60;
  s.gap_tolerance = 0.01;  // the noise floor here, 0.02–0.035, is within 5 tolerances
  const double margin = 2.0 * std::sqrt(2.0) * 30.0 / std::sqrt(4.0 * 66.0) / 91.7;
  std::size_t with_margin = 0, without_margin = 0;  // iterations to the stop, summed over seeds
  std::vector<double> true_gaps;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const AssignmentResult res = assign(s, 321, 4, initial_shares("equal", 4), net, seed, 1);
    ASSERT_TRUE(res.converged) << seed;
    EXPECT_NE(res.stop_reason.find("within its noise"), std::string::npos);
    const IterationRecord& last = res.iterations.back();
    std::printf("seed %d: stop after %zu iterations, raw %.4f, significant %.4f, noise floor %.4f, true gap %.4f\n",
                static_cast<int>(seed), res.iterations.size(), last.relative_gap, last.significant_gap,
                last.noise_floor, net.true_gap(last.counts));
    EXPECT_LE(last.significant_gap, s.gap_tolerance);
    EXPECT_GT(last.noise_floor, 0.0);
    EXPECT_LE(net.true_gap(last.counts), s.gap_tolerance + 0.003 + margin) << seed;
    true_gaps.push_back(net.true_gap(last.counts));
    MethodParameters no_margin;
    no_margin.gap_noise_z = 0.0;
    const AssignmentResult raw = assign(s, 321, 4, initial_shares("equal", 4), net, seed, 1, {}, no_margin);
    std::printf("  without the margin: %s after %zu iterations\n", raw.converged ? "converged" : "stopped",
                raw.iterations.size());
    without_margin += raw.iterations.size();
    with_margin += res.iterations.size();
  }
  EXPECT_GE(without_margin, 2 * with_margin);
  std::sort(true_gaps.begin(), true_gaps.end());
  EXPECT_LE(0.5 * (true_gaps[3] + true_gaps[4]), 0.03);  // the median stop is well inside the bound
  // With gap_tolerance 0.002 the floor is 10 or more tolerances: "within noise" would say nothing,
  // so the run goes on to max_iterations, and the warning names the replications needed.
  s.gap_tolerance = 0.002;
  ClassAssignmentResult tight = assign_classes(s, {ClassDemand{.group = 0, .pedestrians = 321, .initial = initial_shares("equal", 4)}},
                                               [&net](const std::vector<std::vector<int>>& counts, std::uint64_t seed) {
                                                 return std::vector<RouteCosts>{net(counts.front(), seed)};
                                               },
                                               1, 1);
  EXPECT_FALSE(tight.converged);
  EXPECT_EQ(tight.iterations.size(), 60u);
  EXPECT_NE(noise_warning(tight, s.gap_tolerance).find("replications per iteration"), std::string::npos);
}

TEST(SignificantGap, DriverDoesNotStopFarFromEquilibrium) {
  // From 97 % on route 1 the true gap starts near 0.3: a real deviation the rule must not call noise.
  const testing::LinearNetwork net = testing::four_route_network(10.0);
  for (AssignmentMethod m : {AssignmentMethod::Gawron, AssignmentMethod::Msa, AssignmentMethod::Vissim}) {
    AssignmentSettings s;
    s.method = m;
    s.replications = 4;
    s.max_iterations = 60;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const AssignmentResult res = assign(s, 321, 4, initial_shares("shortest-97", 4), net, seed, 1);
      for (const IterationRecord& it : res.iterations) {
        if (net.true_gap(it.counts) > 0.05) {
          EXPECT_GT(it.significant_gap, s.gap_tolerance) << method_name(m);
        }
      }
      if (res.converged) {
        EXPECT_LE(net.true_gap(res.final_counts), 0.02) << method_name(m) << " " << seed;
      }
    }
  }
}

TEST(SignificantGap, IdenticalForAnyThreadCount) {
  const testing::LinearNetwork net = testing::four_route_network(10.0);
  AssignmentSettings s;
  s.method = AssignmentMethod::Vissim;
  s.replications = 5;
  s.max_iterations = 10;
  const AssignmentResult a = assign(s, 321, 4, initial_shares("equal", 4), net, 5, 1);
  const AssignmentResult b = assign(s, 321, 4, initial_shares("equal", 4), net, 5, 2);
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t k = 0; k < a.iterations.size(); ++k) {
    EXPECT_EQ(a.iterations[k].significant_gap, b.iterations[k].significant_gap);
    EXPECT_EQ(a.iterations[k].noise_floor, b.iterations[k].noise_floor);
  }
}

// The seed method (Eq. 1 with its spread rule) as it was: the driver's iterations equal a loop of
// the building blocks (apportion, R replications, pooling in index order, Eq. 1, spread rule), and
// nothing of the noise rule changes them.
TEST(SignificantGap, SeedMethodUnchanged) {
  const testing::LinearNetwork net = testing::four_route_network(10.0);
  AssignmentSettings s;
  s.replications = 3;
  s.max_iterations = 40;
  s.spread_tolerance_s = 2.0;
  const AssignmentResult res = assign(s, 321, 4, initial_shares("shortest-97", 4), net, 9, 2);
  std::vector<double> shares = initial_shares("shortest-97", 4);
  MethodState state;
  std::size_t k = 0;
  for (int iteration = 1; iteration <= s.max_iterations; ++iteration, ++k) {
    const std::vector<int> counts = shares_to_counts(shares, 321, 0);
    std::vector<RouteCosts> runs;
    for (int i = 0; i < s.replications; ++i) runs.push_back(net(counts, replication_seed(9, iteration, i, true)));
    RouteCosts pooled = pool_replications(runs, 4);
    for (int r = 0; r < 4; ++r)
      if (counts[r] <= 0) pooled.mean_travel_time_s[r] = kNaN;
    ASSERT_LT(k, res.iterations.size());
    const IterationRecord& it = res.iterations[k];
    EXPECT_EQ(it.shares, shares);
    EXPECT_EQ(it.counts, counts);
    for (int r = 0; r < 4; ++r)
      EXPECT_TRUE(it.mean_travel_time_s[r] == pooled.mean_travel_time_s[r] ||
                  (std::isnan(it.mean_travel_time_s[r]) && std::isnan(pooled.mean_travel_time_s[r])));
    if (travel_time_spread(counts, pooled.mean_travel_time_s) <= s.spread_tolerance_s) break;
    shares = next_shares(AssignmentMethod::Seed, {}, shares, counts, pooled.mean_travel_time_s, iteration, 321, state);
  }
  EXPECT_EQ(res.iterations.size(), std::min<std::size_t>(k + 1, s.max_iterations));
  EXPECT_EQ(res.converged, res.iterations.size() < static_cast<std::size_t>(s.max_iterations) ||
                               res.iterations.back().spread_s <= s.spread_tolerance_s);
  for (double z : {0.0, 100.0}) {
    MethodParameters p;
    p.gap_noise_z = z;
    const AssignmentResult other = assign(s, 321, 4, initial_shares("shortest-97", 4), net, 9, 1, {}, p);
    ASSERT_EQ(other.iterations.size(), res.iterations.size());
    for (std::size_t j = 0; j < res.iterations.size(); ++j) EXPECT_EQ(other.iterations[j].shares, res.iterations[j].shares);
    EXPECT_EQ(other.stop_reason, res.stop_reason);
  }
}

}  // namespace
}  // namespace pedroute
