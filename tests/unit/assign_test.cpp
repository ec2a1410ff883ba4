// Assignment (src/assign): building blocks against hand-computed values, and the driver against
// the closed-form Wardrop equilibrium of a linear-cost network (tests/support/assign_fake_network.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>

#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include <nlohmann/json.hpp>

#include "assign/assignment.hpp"
#include "assign/significant_gap.hpp"
#include "outputs/assignment_files.hpp"
#include "common/files.hpp"
#include "render/figures.hpp"
#include "../support/assign_fake_network.hpp"

namespace pedroute {
namespace {

using test_support::run_cli;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<AssignmentMethod> kAllMethods{AssignmentMethod::Seed, AssignmentMethod::Gawron,
                                                AssignmentMethod::Msa, AssignmentMethod::Vissim};

int sum(const std::vector<int>& v) { return std::accumulate(v.begin(), v.end(), 0); }

TEST(AssignInit, EqualAndShortest97) {
  const auto eq = initial_shares("equal", 4);
  for (double p : eq) EXPECT_DOUBLE_EQ(p, 0.25);
  const auto s = initial_shares("shortest-97", 4);
  EXPECT_DOUBLE_EQ(s[0], 0.97);  // route index 0 is the shortest (the seed's "route 4")
  for (int r = 1; r < 4; ++r) EXPECT_NEAR(s[r], 0.01, 1e-15);
  EXPECT_NEAR(initial_shares("shortest-97", 2)[1], 0.03, 1e-15);
  EXPECT_THROW(initial_shares("random", 4), std::invalid_argument);
}

TEST(AssignCounts, LargestRemainderByHand) {
  // Quotas 3.5, 2.1, 1.4: floors 3, 2, 1; the last pedestrian to the largest remainder (0.5).
  EXPECT_EQ(shares_to_counts({0.5, 0.3, 0.2}, 7), (std::vector<int>{4, 2, 1}));
  // Equal remainders: lower route index first.
  EXPECT_EQ(shares_to_counts({1.0 / 3, 1.0 / 3, 1.0 / 3}, 10), (std::vector<int>{4, 3, 3}));
  // The seed's initial condition (b) with 321 pedestrians: 311.37 → 311, 3.21 → 3 each, +1 to route 0.
  EXPECT_EQ(shares_to_counts(initial_shares("shortest-97", 4), 321), (std::vector<int>{312, 3, 3, 3}));
}

TEST(AssignCounts, SumExactlyAndStayWithinOneOfQuota) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 6);
    const int total = static_cast<int>(rng() % 1000);
    std::vector<double> p(n);
    for (double& x : p) x = u(rng) * u(rng);
    p[rng() % n] += 1e-3;
    const double psum = std::accumulate(p.begin(), p.end(), 0.0);
    const auto c = shares_to_counts(p, total);
    ASSERT_EQ(sum(c), total);
    for (int r = 0; r < n; ++r) EXPECT_LT(std::abs(c[r] - p[r] / psum * total), 1.0 + 1e-9);
    const auto cm = shares_to_counts(p, total, 2);
    ASSERT_EQ(sum(cm), total);
    if (2 * n <= total) {
      for (int x : cm) EXPECT_GE(x, 2);
    }
  }
}

TEST(AssignMeasures, RelativeGapAndSpreadByHand) {
  // Σ f(t − t_min) / Σ f t = (10·0 + 30·10) / (10·100 + 30·110); the unloaded route is ignored.
  EXPECT_DOUBLE_EQ(relative_gap({10, 30, 0}, {100.0, 110.0, 50.0}), 300.0 / 4300.0);
  EXPECT_DOUBLE_EQ(relative_gap({10, 30, 5}, {100.0, 110.0, kNaN}), 300.0 / 4300.0);
  EXPECT_DOUBLE_EQ(relative_gap({10, 30}, {100.0, 100.0}), 0.0);
  EXPECT_DOUBLE_EQ(travel_time_spread({10, 30, 0}, {100.0, 110.0, 50.0}), 10.0);
  EXPECT_DOUBLE_EQ(travel_time_spread({10, 0}, {100.0, 50.0}), 0.0);
}

TEST(AssignMeasures, PoolingWeightsByArrivals) {
  RouteCosts a{{100.0, kNaN}, {10, 0}, 150.0, 300.0};
  RouteCosts b{{120.0, 80.0}, {30, 5}, 170.0, 320.0};
  const RouteCosts p = pool_replications({a, b}, 2);
  EXPECT_DOUBLE_EQ(p.mean_travel_time_s[0], (100.0 * 10 + 120.0 * 30) / 40.0);
  EXPECT_DOUBLE_EQ(p.mean_travel_time_s[1], 80.0);
  EXPECT_EQ(p.arrived, (std::vector<int>{40, 5}));
  EXPECT_DOUBLE_EQ(p.mean_global_s, 160.0);
  EXPECT_DOUBLE_EQ(p.last_arrival_s, 310.0);
}

TEST(AssignSeeds, CommonRandomNumbers) {
  EXPECT_EQ(replication_seed(5, 1, 3, true), replication_seed(5, 9, 3, true));
  EXPECT_NE(replication_seed(5, 1, 3, true), replication_seed(5, 1, 4, true));
  EXPECT_NE(replication_seed(5, 1, 3, true), replication_seed(6, 1, 3, true));
  EXPECT_NE(replication_seed(5, 1, 3, false), replication_seed(5, 2, 3, false));
}

TEST(AssignStep, SeedEquation1ByHand) {
  MethodState state;
  const std::vector<double> p{0.25, 0.25, 0.25, 0.25};
  const auto q = next_shares(AssignmentMethod::Seed, {}, p, {80, 80, 80, 81}, {100.0, 120.0, 110.0, 90.0}, 1, 321,
                             state);
  const double dp = 0.1 * (120.0 - 90.0) / (120.0 + 90.0);  // Eq. 1
  EXPECT_NEAR(q[0], 0.25, 1e-15);
  EXPECT_NEAR(q[1], 0.25 - dp, 1e-15);
  EXPECT_NEAR(q[2], 0.25, 1e-15);
  EXPECT_NEAR(q[3], 0.25 + dp, 1e-15);
  // An unloaded route has no time and is ignored: the longest loaded one (route 2) gives.
  const auto u = next_shares(AssignmentMethod::Seed, {}, {0.3, 0.0, 0.35, 0.35}, {96, 0, 112, 113},
                             {100.0, kNaN, 110.0, 90.0}, 1, 321, state);
  const double du = 0.1 * (110.0 - 90.0) / (110.0 + 90.0);
  EXPECT_NEAR(u[1], 0.0, 1e-15);
  EXPECT_NEAR(u[2], 0.35 - du, 1e-15);
  EXPECT_NEAR(u[3], 0.35 + du, 1e-15);
  // Δp never exceeds the share of the route it is taken from.
  const auto c = next_shares(AssignmentMethod::Seed, {}, {0.99, 0.01}, {318, 3}, {100.0, 300.0}, 1, 321, state);
  EXPECT_NEAR(c[0], 1.0, 1e-15);
  EXPECT_NEAR(c[1], 0.0, 1e-15);
}

TEST(AssignStep, GawronPairByHandWithCostMemory) {
  MethodParameters mp;
  mp.gawron_a = 2.0;
  mp.gawron_beta = 0.5;
  MethodState state;
  auto g_of = [&](double c0, double c1) {
    const double d = (c1 - c0) / (c1 + c0);
    return std::exp(mp.gawron_a * d / (1.0 - d * d));
  };
  // p0' = p0 (p0 + p1) g / (p0 g + p1) with p0 = p1 = 0.5 → g / (1 + g).
  const auto q = next_shares(AssignmentMethod::Gawron, mp, {0.5, 0.5}, {160, 161}, {100.0, 110.0}, 1, 321, state);
  const double g1 = g_of(100.0, 110.0);
  EXPECT_NEAR(q[0], g1 / (1.0 + g1), 1e-12);
  EXPECT_NEAR(q[0] + q[1], 1.0, 1e-15);
  // Second iteration: costs are remembered, c = β t + (1 − β) c_old = (105, 105) → no change.
  const auto r = next_shares(AssignmentMethod::Gawron, mp, q, {170, 151}, {110.0, 100.0}, 2, 321, state);
  EXPECT_NEAR(r[0], q[0], 1e-12);
}

TEST(AssignStep, MsaByHand) {
  MethodState state;
  // Iteration 1: step 1/2 towards all-or-nothing on the fastest route (route 2).
  const auto q = next_shares(AssignmentMethod::Msa, {}, {0.25, 0.25, 0.25, 0.25}, {80, 80, 80, 81},
                             {100.0, 120.0, 90.0, 95.0}, 1, 321, state);
  EXPECT_NEAR(q[0], 0.125, 1e-15);
  EXPECT_NEAR(q[2], 0.625, 1e-15);
  // Iteration 3, route 3 unloaded this time but its last known cost (95) is the lowest.
  const auto r = next_shares(AssignmentMethod::Msa, {}, q, {40, 40, 241, 0}, {100.0, 120.0, 130.0, kNaN}, 3, 321,
                             state);
  EXPECT_NEAR(r[3], 0.125 + 0.25 * (1.0 - 0.125), 1e-15);
}

TEST(AssignStep, VissimByHand) {
  MethodParameters mp;
  mp.vissim_gain = 10.0;
  MethodState state;
  // t̄ = 110; route 1 gives (1/1)·0.5·min(1, 10·10/110) to route 0 (the only cheaper one).
  const auto q = next_shares(AssignmentMethod::Vissim, mp, {0.5, 0.5}, {160, 161}, {100.0, 120.0}, 1, 321, state);
  const double moved = 0.5 * 10.0 * 10.0 / 110.0;
  EXPECT_NEAR(q[0], 0.5 + moved, 1e-12);
  EXPECT_NEAR(q[1], 0.5 - moved, 1e-12);
  // Iteration 4: the step is 1/4 and a route with zero share still gains (in proportion to t̄ − t).
  const auto r = next_shares(AssignmentMethod::Vissim, mp, {0.6, 0.4, 0.0}, {192, 128, 1}, {100.0, 110.0, 90.0}, 4,
                             321, state);
  const double mean = (0.6 * 100.0 + 0.4 * 110.0) / 1.0;  // route 2 has no share, so no weight
  const double give = 0.25 * 0.4 * std::min(1.0, 10.0 * (110.0 - mean) / mean);
  const double w0 = mean - 100.0, w2 = mean - 90.0;
  EXPECT_NEAR(r[1], 0.4 - give, 1e-12);
  EXPECT_NEAR(r[2], give * w2 / (w0 + w2), 1e-12);
}

// Every method, from both initial conditions, reaches the Wardrop equilibrium of a noise-free network.
TEST(AssignDriver, EveryMethodConvergesToWardropEquilibrium) {
  const testing::LinearNetwork net = testing::four_route_network();
  const int total = 321;
  const std::vector<double> eq = net.equilibrium_shares(total);
  ASSERT_NEAR(eq[0] + eq[1] + eq[2], 1.0, 1e-9);
  ASSERT_EQ(eq[3], 0.0);  // route 4 is too long to be used
  for (AssignmentMethod m : kAllMethods) {
    for (const std::string init : {"equal", "shortest-97"}) {
      AssignmentSettings s;
      s.method = m;
      s.init = init;
      s.max_iterations = 200;
      const AssignmentResult res = assign(s, total, 4, initial_shares(init, 4), net, 1, 1);
      SCOPED_TRACE(method_name(m) + " " + init);
      EXPECT_TRUE(res.converged) << res.stop_reason;
      // Within 3 percentage points of the equilibrium shares (integer loads: 1 pedestrian = 0.3 %).
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(res.final_shares[r], eq[r], 0.03) << "route " << r;
      std::printf("%s from %s: stop after %zu iterations\n", method_name(m).c_str(), init.c_str(), res.iterations.size());
      if (m == AssignmentMethod::Seed) {
        EXPECT_LE(net.true_gap(res.final_counts), 0.005);
        EXPECT_LE(res.iterations.back().spread_s, s.spread_tolerance_s);
        EXPECT_EQ(res.final_counts[3], 0);
      } else {
        EXPECT_EQ(res.final_counts[3], 1);  // the probe pedestrian of the better methods
        // The stop gap leaves the probe out (it is kept, not chosen); with it the true gap is ≈ 0.002 higher.
        std::vector<double> t(4);
        for (int r = 0; r < 4; ++r) t[r] = net.cost(r, res.final_counts[r]);
        const std::vector<double> no_se(4, std::numeric_limits<double>::quiet_NaN());
        EXPECT_LE(gap_measures({gap_terms(res.final_counts, t, no_se, 2.0, 1)}).significant, 0.005);
        EXPECT_LE(net.true_gap(res.final_counts), 0.008);
      }
    }
  }
}

TEST(AssignDriver, RecordsAreConsistent) {
  const testing::LinearNetwork net = testing::four_route_network(10.0);
  for (AssignmentMethod m : kAllMethods) {
    AssignmentSettings s;
    s.method = m;
    s.init = "shortest-97";
    s.replications = 3;
    s.max_iterations = 25;
    int calls = 0;
    const AssignmentResult res =
        assign(s, 321, 4, initial_shares(s.init, 4), net, 3, 1, [&](const IterationRecord&) { ++calls; });
    EXPECT_EQ(calls, static_cast<int>(res.iterations.size()));
    for (const IterationRecord& it : res.iterations) {
      EXPECT_EQ(sum(it.counts), 321);
      EXPECT_NEAR(std::accumulate(it.shares.begin(), it.shares.end(), 0.0), 1.0, 1e-12);
      EXPECT_EQ(it.runs, it.iteration * 3);
      for (int r = 0; r < 4; ++r) {
        EXPECT_EQ(std::isnan(it.mean_travel_time_s[r]), it.counts[r] == 0);
        if (it.counts[r] > 0) {
          EXPECT_EQ(it.arrived[r], 3 * it.counts[r]);
        }
      }
      EXPECT_DOUBLE_EQ(it.relative_gap, relative_gap(it.counts, it.mean_travel_time_s));
    }
    EXPECT_EQ(res.final_counts, res.iterations.back().counts);
    // The first iteration simulates the initial condition (b) exactly.
    EXPECT_EQ(res.iterations.front().counts, (std::vector<int>{312, 3, 3, 3}));
  }
}

TEST(AssignDriver, IdenticalForAnyThreadCount) {
  const testing::LinearNetwork net = testing::four_route_network(10.0);
  for (AssignmentMethod m : kAllMethods) {
    AssignmentSettings s;
    s.method = m;
    s.replications = 5;
    s.max_iterations = 12;
    const auto a = assign(s, 321, 4, initial_shares("equal", 4), net, 11, 1);
    const auto b = assign(s, 321, 4, initial_shares("equal", 4), net, 11, 2);
    ASSERT_EQ(a.iterations.size(), b.iterations.size());
    for (std::size_t k = 0; k < a.iterations.size(); ++k) {
      EXPECT_EQ(a.iterations[k].shares, b.iterations[k].shares);
      EXPECT_EQ(a.iterations[k].counts, b.iterations[k].counts);
      for (int r = 0; r < 4; ++r) {
        const double x = a.iterations[k].mean_travel_time_s[r], y = b.iterations[k].mean_travel_time_s[r];
        EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y);
      }
      EXPECT_EQ(a.iterations[k].overall_mean_s, b.iterations[k].overall_mean_s);
    }
  }
}

// A route that starts with no load at all must still be able to gain share (better methods: the
// probe pedestrian measures its cost).
TEST(AssignDriver, NeverLoadedRouteGainsShare) {
  const testing::LinearNetwork net = testing::four_route_network();
  for (AssignmentMethod m : {AssignmentMethod::Gawron, AssignmentMethod::Msa, AssignmentMethod::Vissim}) {
    AssignmentSettings s;
    s.method = m;
    s.max_iterations = 100;
    const auto res = assign(s, 321, 4, {1.0, 0.0, 0.0, 0.0}, net, 1, 1);
    EXPECT_GE(res.iterations.front().counts[1], 1) << method_name(m);
    EXPECT_GT(res.final_shares[1], 0.3) << method_name(m);
  }
  // The seed method, as published, never revives a route without load.
  AssignmentSettings s;
  s.max_iterations = 30;
  const auto res = assign(s, 321, 4, {1.0, 0.0, 0.0, 0.0}, net, 1, 1);
  EXPECT_TRUE(res.converged);  // a single loaded route has spread 0
  EXPECT_EQ(res.iterations.size(), 1u);
}

TEST(AssignDriver, StoppingRules) {
  const testing::LinearNetwork net = testing::four_route_network();
  AssignmentSettings s;
  s.method = AssignmentMethod::Gawron;
  s.max_iterations = 200;
  const auto g = assign(s, 321, 4, initial_shares("equal", 4), net, 1, 1);
  ASSERT_TRUE(g.converged);
  const auto& it = g.iterations;
  ASSERT_GE(it.size(), 2u);
  // R = 1: no noise margin, the gap without the probe pedestrian (significant_gap.hpp).
  EXPECT_LE(it[it.size() - 1].significant_gap, s.gap_tolerance);
  EXPECT_LE(it[it.size() - 2].significant_gap, s.gap_tolerance);
  if (it.size() >= 3) {
    EXPECT_GT(it[it.size() - 3].significant_gap, s.gap_tolerance);
  }
  EXPECT_GE(it.back().relative_gap, it.back().significant_gap);
  // max_iterations always bounds the run.
  s.max_iterations = 3;
  s.gap_tolerance = -1.0;
  const auto capped = assign(s, 321, 4, initial_shares("equal", 4), net, 1, 1);
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations.size(), 3u);
}

TEST(AssignDriver, BadInputThrows) {
  const testing::LinearNetwork net = testing::four_route_network();
  AssignmentSettings s;
  EXPECT_THROW(assign(s, 321, 4, {0.5, 0.5}, net, 1, 1), std::invalid_argument);
  EXPECT_THROW(assign(s, 321, 4, {0.0, 0.0, 0.0, 0.0}, net, 1, 1), std::invalid_argument);
  EXPECT_THROW(assign(s, 0, 4, initial_shares("equal", 4), net, 1, 1), std::invalid_argument);
  s.replications = 0;
  EXPECT_THROW(assign(s, 321, 4, initial_shares("equal", 4), net, 1, 1), std::invalid_argument);
}

// A small run with one unloaded route (seed method from the 97 % start drains routes 2–4).
AssignmentResult small_seed_run() {
  const testing::LinearNetwork net = testing::four_route_network(5.0);
  AssignmentSettings s;
  s.init = "shortest-97";
  s.max_iterations = 40;
  return assign(s, 321, 4, initial_shares(s.init, 4), net, 2, 1);
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

TEST(AssignOutput, CsvHasOneRowPerIterationAndRoundTrips) {
  AssignmentResult res = small_seed_run();
  res.iterations[0].mean_travel_time_s[2] = kNaN;  // as for an unloaded route
  std::istringstream in(iterations_csv(res));
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  ASSERT_EQ(header.size(), 9u + 3u * 4u);
  EXPECT_EQ(header[5], "significant_gap");
  EXPECT_EQ(header[6], "noise_floor");
  EXPECT_EQ(header[9], "share_1");
  EXPECT_EQ(header[20], "time_4");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), header.size());
    const IterationRecord& it = res.iterations[rows];
    EXPECT_EQ(std::stoi(f[0]), it.iteration);
    EXPECT_EQ(std::stod(f[4]), it.relative_gap);  // shortest round-trip formatting
    EXPECT_EQ(std::stod(f[5]), it.significant_gap);
    for (int r = 0; r < 4; ++r) {
      EXPECT_EQ(std::stod(f[9 + 3 * r]), it.shares[r]);
      EXPECT_EQ(std::stoi(f[10 + 3 * r]), it.counts[r]);
      if (std::isnan(it.mean_travel_time_s[r])) EXPECT_TRUE(f[11 + 3 * r].empty());
      else EXPECT_EQ(std::stod(f[11 + 3 * r]), it.mean_travel_time_s[r]);
    }
    ++rows;
  }
  EXPECT_EQ(rows, res.iterations.size());
}

TEST(AssignOutput, JsonCarriesResultAndNullForUnknown) {
  AssignmentResult res = small_seed_run();
  res.iterations[0].mean_travel_time_s[2] = kNaN;
  const auto names = default_route_names(4);
  EXPECT_EQ(names[0], "route 1");
  const auto dir = std::filesystem::temp_directory_path() / ("pedroute_assign_test_" + std::to_string(::getpid()));
  write_assignment_json(dir / "assignment.json", res, names);
  write_iterations_csv(dir / "iterations.csv", res);
  EXPECT_TRUE(std::filesystem::exists(dir / "iterations.csv"));
  const auto j = nlohmann::json::parse(read_file(dir / "assignment.json"));
  std::filesystem::remove_all(dir);
  EXPECT_EQ(j["method"], "seed");
  EXPECT_EQ(j["init"], "shortest-97");
  EXPECT_EQ(j["routes"][3], "route 4");
  EXPECT_EQ(j["converged"].get<bool>(), res.converged);
  EXPECT_EQ(j["final_counts"].get<std::vector<int>>(), res.final_counts);
  ASSERT_EQ(j["iterations"].size(), res.iterations.size());
  EXPECT_TRUE(j["iterations"][0]["mean_travel_time_s"][2].is_null());
  EXPECT_EQ(j["iterations"][1]["mean_travel_time_s"][0].get<double>(), res.iterations[1].mean_travel_time_s[0]);
}

TEST(AssignOutput, FigureSeriesFollowTheRecords) {
  const AssignmentResult s = small_seed_run();
  AssignmentSettings eq_settings;
  eq_settings.max_iterations = 30;
  const AssignmentResult eq =
      assign(eq_settings, 321, 4, initial_shares("equal", 4), testing::four_route_network(5.0), 2, 1);
  const auto names = default_route_names(4);
  const auto panels = figure7_panels(eq, s, names);
  ASSERT_EQ(panels.size(), 2u);
  ASSERT_EQ(panels[0].size(), 2u);
  EXPECT_EQ(panels[0][0].y.size(), eq.iterations.size());
  EXPECT_EQ(panels[0][1].y.back(), s.iterations.back().overall_mean_s);
  EXPECT_FALSE(panels[0][0].dashed);
  EXPECT_TRUE(panels[0][1].dashed);
  ASSERT_EQ(panels[1].size(), 8u);
  for (int r = 0; r < 4; ++r) {
    // Points only where the route was loaded.
    std::size_t loaded = 0;
    for (const auto& it : s.iterations) loaded += it.counts[r] > 0;
    EXPECT_EQ(panels[1][2 * r + 1].x.size(), loaded);
    EXPECT_EQ(panels[1][2 * r + 1].label, names[r] + " (s)");
  }
  const auto shares = figure8_series(eq, s, names);
  ASSERT_EQ(shares.size(), 8u);
  for (std::size_t k = 0; k < eq.iterations.size(); ++k) {
    double total = 0.0;
    for (int r = 0; r < 4; ++r) total += shares[2 * r].y[k];
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  EXPECT_EQ(figure7_options().size(), 2u);
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(AssignOutput, RendersFigures7And8) {
  const AssignmentResult s = small_seed_run();
  AssignmentSettings eq_settings;
  eq_settings.max_iterations = 30;
  const AssignmentResult eq =
      assign(eq_settings, 321, 4, initial_shares("equal", 4), testing::four_route_network(5.0), 2, 1);
  const auto dir = std::filesystem::temp_directory_path() / ("pedroute_assign_fig_" + std::to_string(::getpid()));
  render_assignment_figures(dir / "fig7.png", dir / "fig8.png", eq, s, default_route_names(4));
  const auto [w7, h7] = png_size(dir / "fig7.png");
  const auto [w8, h8] = png_size(dir / "fig8.png");
  std::filesystem::remove_all(dir);
  const auto o7 = figure7_options();
  EXPECT_EQ(w7, o7[0].width_px + o7[1].width_px);  // two panels side by side
  EXPECT_EQ(h7, std::max(o7[0].height_px, o7[1].height_px));
  EXPECT_EQ(w8, figure8_options().width_px);
  EXPECT_EQ(h8, figure8_options().height_px);
}

// The toy of tests/validation/assign_toy_test.cpp as a scenario file, with 20 pedestrians.
constexpr const char* kTwoCorridors = R"json({
  "name": "two corridors",
  "description": "A short 1 m passage (A, below) and a 2 m passage about 14 m longer (B, above); 100 pedestrians.",
  "geometry": {
    "walkable": [[[0, 0], [30, 0], [30, 14], [0, 14]]],
    "obstacles": [[[6, 1], [24, 1], [24, 12], [6, 12]]],
    "areas": [
      {"name": "start", "kind": "origin", "polygon": [[0, 0], [5, 0], [5, 8], [0, 8]]},
      {"name": "measure", "kind": "measurement", "polygon": [[0, 0], [5.5, 0], [5.5, 14], [0, 14]]},
      {"name": "via A", "kind": "intermediate", "polygon": [[23, 0], [24, 0], [24, 1], [23, 1]]},
      {"name": "via B", "kind": "intermediate", "polygon": [[23, 12], [24, 12], [24, 14], [23, 14]]},
      {"name": "end", "kind": "destination", "polygon": [[28, 0], [30, 0], [30, 5], [28, 5]]}
    ]
  },
  "demand": [
    {"name": "crowd", "origin": "start", "destination": "end", "count": 20,
     "routes": [{"name": "route 1", "areas": ["via A", "end"], "share": 0.5},
                {"name": "route 2", "areas": ["via B", "end"], "share": 0.5}]}
  ],
  "assignment": {"method": "gawron", "replications": 2, "max_iterations": 12},
  "output": {"density_times_s": []}
})json";

TEST(CliAssign, WritesBothInitialConditionsAndFigures) {
  const auto dir = std::filesystem::temp_directory_path() / ("pedroute_cli_assign_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "two-corridors.json", kTwoCorridors);
  ASSERT_EQ(run_cli("assign " + (dir / "two-corridors.json").string() + " --max-iterations 3 --replications 1 --threads 1 --out " +
                    (dir / "out").string()),
            0);
  for (const char* f : {"iterations_eq.csv", "iterations_s.csv", "assignment_eq.json", "assignment_s.json", "fig7.png",
                        "fig8.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(read_file(dir / "out" / "assignment_s.json"));
  EXPECT_EQ(j["method"], "gawron");  // from the scenario
  EXPECT_EQ(j["total_pedestrians"], 20);
  ASSERT_EQ(j["iterations"].size(), 3u);
  EXPECT_EQ(j["iterations"][0]["counts"].get<std::vector<int>>(), (std::vector<int>{19, 1}));  // 97 % of 20
  for (const auto& it : j["iterations"]) EXPECT_EQ(sum(it["counts"].get<std::vector<int>>()), 20);
  EXPECT_EQ(j["routes"][1], "route 2");
  // Without routes the generator supplies them: the Figure 1 obstacle has two, so it can be assigned;
  // a straight corridor has one, which leaves nothing to choose: exit status 2.
  EXPECT_EQ(run_cli("assign " + std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/figure1-obstacle.json --init equal "
                    "--max-iterations 2 --out " + (dir / "fig1").string()),
            0);
  const auto fig1 = nlohmann::json::parse(read_file(dir / "fig1" / "assignment_eq.json"));
  EXPECT_EQ(fig1["routes"].size(), 2u);
  EXPECT_EQ(run_cli("assign " + std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json --out " +
                    (dir / "bad").string()),
            2);
  std::filesystem::remove_all(dir);
}

TEST(CliAssign, SlicedFlowAndSeveralGroupsWritePerClassFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("pedroute_cli_classes_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto scenario = nlohmann::json::parse(kTwoCorridors);
  auto flow = scenario["demand"][0];
  flow.erase("count");
  flow["name"] = "inflow";
  flow["flow"] = {{{"start_s", 0}, {"end_s", 30}, {"per_hour", 3600}}};  // 30 pedestrians over 30 s
  scenario["demand"].push_back(flow);
  write_file_atomically(dir / "two.json", scenario.dump());
  // 10 s slices hold 10 each: with a minimum of 10 the flow is three classes.
  ASSERT_EQ(run_cli("assign " + (dir / "two.json").string() + " --slice 10 --min-class-pedestrians 10 --init equal "
                    "--max-iterations 2 --replications 1 --threads 1 --out " + (dir / "out").string()),
            0);
  const auto j = nlohmann::json::parse(read_file(dir / "out" / "classes_eq.json"));
  ASSERT_EQ(j["classes"].size(), 4u);  // the crowd (all at t = 0) and three slices of the flow
  EXPECT_EQ(j["classes"][0]["group"], "crowd");
  EXPECT_EQ(j["classes"][3]["start_s"], 20.0);
  EXPECT_EQ(j["classes"][3]["pedestrians"], 10);
  EXPECT_EQ(j["groups"].size(), 2u);
  for (const char* f : {"iterations_eq_c1.csv", "assignment_eq_c4.json", "gaps_eq.csv", "convergence.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "fig7.png"));  // Figs. 7 and 8: one class only
  const std::string gaps = read_file(dir / "out" / "gaps_eq.csv");
  EXPECT_EQ(gaps.substr(0, gaps.find('\n')),
            "iteration,runs,relative_gap,significant_gap,noise_floor,overall_mean_s,mean_global_s,last_arrival_s,gap_g1,gap_g2,gap_c1,"
            "gap_c2,gap_c3,gap_c4,significant_gap_c1,noise_floor_c1,significant_gap_c2,noise_floor_c2,significant_gap_c3,"
            "noise_floor_c3,significant_gap_c4,noise_floor_c4");
  // One named group, default minimum (40): the 30 of the flow stay one class.
  ASSERT_EQ(run_cli("assign " + (dir / "two.json").string() + " --group inflow --slice 10 --init equal "
                    "--max-iterations 1 --replications 1 --threads 1 --out " + (dir / "one").string()),
            0);
  const auto one = nlohmann::json::parse(read_file(dir / "one" / "assignment_eq.json"));
  EXPECT_EQ(one["total_pedestrians"], 30);
  // A group that is not there: exit status 2, nothing written.
  EXPECT_EQ(run_cli("assign " + (dir / "two.json").string() + " --group nobody --out " + (dir / "bad").string()), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "classes_eq.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pedroute
