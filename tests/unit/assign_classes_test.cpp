// Multi-class and time-sliced assignment, building blocks: slice merging,
// class formation, per-class costs from a hand-made run, the flow-weighted gap, routes per class in
// the run options, and the driver applying each class's update on its own.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "assign/class_assignment.hpp"
#include "assign/world_assignment.hpp"
#include "../support/assign_fake_network.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "../support/sim_test_scenarios.hpp"

namespace pedroute {
namespace {

using Ranges = std::vector<std::pair<int, int>>;

TEST(MergeSlices, ShortSlicesJoinTheNextAndAShortTailJoinsThePrevious) {
  // 50 | 10+5+60 = 75 | tail 3 joins the class before it.
  EXPECT_EQ(merge_slices({50, 10, 5, 60, 3}, 40), (Ranges{{0, 0}, {1, 4}}));
  EXPECT_EQ(merge_slices({45, 0, 0, 45}, 40), (Ranges{{0, 0}, {1, 3}}));  // empty slices join the next class
  EXPECT_EQ(merge_slices({0, 0, 45}, 40), (Ranges{{0, 2}}));
  EXPECT_EQ(merge_slices({5, 5}, 40), (Ranges{{0, 1}}));                   // too few in all: one class
  EXPECT_EQ(merge_slices({40, 40, 40}, 40), (Ranges{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(merge_slices({}, 40), Ranges{});
}

TEST(MergeSlices, EveryClassHasTheMinimumUnlessThereIsOnlyOne) {
  const std::vector<int> per_slice = {3, 17, 0, 41, 2, 2, 2, 39, 60, 1, 0, 12};
  const Ranges r = merge_slices(per_slice, 20);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.front().first, 0);
  EXPECT_EQ(r.back().second, static_cast<int>(per_slice.size()) - 1);
  for (std::size_t c = 0; c < r.size(); ++c) {
    if (c > 0) {
      EXPECT_EQ(r[c].first, r[c - 1].second + 1);  // contiguous, in time order
    }
    int n = 0;
    for (int s = r[c].first; s <= r[c].second; ++s) n += per_slice[s];
    EXPECT_GE(n, 20) << "class " << c;
  }
}

DemandGroup flow_group(std::vector<FlowPeriod> flow) {
  return DemandGroup{.name = "flow", .origin = "o", .destinations = {"d"}, .count = 0, .flow = std::move(flow),
                     .timetable = {}, .mix = {{"M30-50", 0.5}, {"F30-50", 0.5}},
                     .routes = {{{"d"}, 0.5, ""}, {{"d"}, 0.5, ""}}};
}

TEST(AssignmentClassesTest, FlowSlicedByScheduledDeparture) {
  // 1 P/s over [0, 120): slices of 30 s hold 30 each; with a minimum of 40 they pair up.
  std::vector<DemandGroup> demand = {flow_group({{.start_s = 0.0, .end_s = 120.0, .per_hour = 3600.0}})};
  DemandGroup counted = demand[0];
  counted.flow.clear();
  counted.count = 25;
  demand.push_back(counted);
  const AssignmentClasses k = assignment_classes(demand, {0, 1}, 30.0, 40);
  ASSERT_EQ(k.list.size(), 3u);
  EXPECT_EQ(k.list[0].group, 0);
  EXPECT_EQ(k.list[0].first_slice, 0);
  EXPECT_EQ(k.list[0].last_slice, 1);
  EXPECT_EQ(k.list[0].pedestrians, 60);
  EXPECT_EQ(k.list[1].first_slice, 2);
  EXPECT_EQ(k.list[1].last_slice, 3);
  EXPECT_EQ(k.list[1].pedestrians, 60);
  EXPECT_EQ(k.list[2].group, 1);  // count demand: everyone at t = 0, one class
  EXPECT_EQ(k.list[2].pedestrians, 25);
  EXPECT_EQ(k.list[2].n_routes, 2);
  EXPECT_EQ(k.class_of(0, 59.0), 0);
  EXPECT_EQ(k.class_of(0, 60.0), 1);
  EXPECT_EQ(k.class_of(1, 0.0), 2);
  EXPECT_EQ(k.class_of(2, 0.0), -1);
  EXPECT_FALSE(k.single_class(0));
  EXPECT_TRUE(k.single_class(1));
  // Without slicing every group is one class.
  EXPECT_EQ(assignment_classes(demand, {0, 1}, 0.0).list.size(), 2u);
  // A group without routes or without pedestrians cannot be assigned.
  demand[1].routes.clear();
  EXPECT_THROW(assignment_classes(demand, {1}, 0.0), std::invalid_argument);
  demand[0].flow.clear();
  EXPECT_THROW(assignment_classes(demand, {0}, 0.0), std::invalid_argument);
}

PedestrianRecord walker(int group, int route, double scheduled, double created, double entry, double arrival) {
  PedestrianRecord p;
  p.group = group;
  p.route = route;
  p.scheduled_s = scheduled;
  p.created_s = created;
  p.measurement_entry_s = entry;
  p.arrival_s = arrival;
  return p;
}

TEST(ClassCosts, MeansPerClassAndRouteFromTheScheduledSlice) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  AssignmentClasses k;
  k.slice_s = 60.0;
  k.list = {{.group = 0, .first_slice = 0, .last_slice = 0, .pedestrians = 3, .n_routes = 2},
            {.group = 0, .first_slice = 1, .last_slice = 2, .pedestrians = 2, .n_routes = 2}};
  RunResult run;
  run.pedestrians = {
      walker(0, 0, 0.0, 0.0, 5.0, 25.0),     // class 0, route 0: 20 s from the measurement entry
      walker(0, 0, 10.0, 12.0, nan, 42.0),   // class 0, route 0: never measured → 30 s from creation
      walker(0, 1, 59.0, 80.0, 85.0, nan),   // class 0 by schedule (created in slice 1), not arrived
      walker(0, 1, 60.0, 60.0, 62.0, 102.0), // class 1, route 1: 40 s
      walker(0, 0, 170.0, 170.0, 171.0, 200.0),  // class 1 (slice 2), route 0: 29 s
      walker(1, 0, 0.0, 0.0, 1.0, 9.0),      // another group: not in any class
  };
  const std::vector<RouteCosts> c = class_costs(run, k);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c[0].mean_travel_time_s[0], 25.0);
  EXPECT_EQ(c[0].arrived, (std::vector<int>{2, 0}));
  EXPECT_TRUE(std::isnan(c[0].mean_travel_time_s[1]));
  EXPECT_DOUBLE_EQ(c[1].mean_travel_time_s[0], 29.0);
  EXPECT_DOUBLE_EQ(c[1].mean_travel_time_s[1], 40.0);
  EXPECT_EQ(c[1].arrived, (std::vector<int>{1, 1}));
  // Global values are the run's, in every class: creation → arrival over the 5 arrived.
  const double global = (25.0 + 30.0 + 42.0 + 30.0 + 9.0) / 5.0;
  EXPECT_DOUBLE_EQ(c[0].mean_global_s, global);
  EXPECT_DOUBLE_EQ(c[1].last_arrival_s, 200.0);
}

TEST(ClassGap, FlowWeightedWithTheMinimumOfEachClass) {
  // Class A: 2 at 10 s, 2 at 12 s → excess 4 of 44; class B: equal times, excess 0 of 80.
  const std::vector<std::vector<int>> counts = {{2, 2}, {1, 3}};
  const std::vector<std::vector<double>> times = {{10.0, 12.0}, {20.0, 20.0}};
  EXPECT_DOUBLE_EQ(classes_relative_gap(counts, times), 4.0 / 124.0);
  // One class: the single-group gap.
  EXPECT_DOUBLE_EQ(classes_relative_gap({counts[0]}, {times[0]}), relative_gap(counts[0], times[0]));
  // Unloaded routes and unknown times do not count; nothing known → NaN.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(classes_relative_gap({{2, 0, 2}, {3, 1}}, {{10.0, 1.0, 12.0}, {nan, nan}}), 4.0 / 44.0);
  EXPECT_TRUE(std::isnan(classes_relative_gap({{1}}, {{nan}})));
}

TEST(ClassDriver, EachClassFollowsItsOwnUpdate) {
  // Two classes that do not interact: in one driver run each must follow exactly the iterations it
  // has when assigned alone (same seeds, same update), until the joint run stops.
  const testing::LinearNetwork net_a{{60, 66}, {0.25, 0.2}, 0.0}, net_b{{30, 30}, {0.1, 0.3}, 0.0};
  AssignmentSettings s;
  s.method = AssignmentMethod::Gawron;
  s.max_iterations = 40;
  const ClassRunFunction both = [&](const std::vector<std::vector<int>>& counts, std::uint64_t seed) {
    return std::vector<RouteCosts>{net_a(counts[0], seed), net_b(counts[1], seed)};
  };
  const ClassAssignmentResult joint =
      assign_classes(s, {{.group = 0, .pedestrians = 200, .initial = {0.5, 0.5}}, {.group = 1, .pedestrians = 80, .initial = {0.9, 0.1}}},
                     both, 3, 1);
  const AssignmentResult a = assign(s, 200, 2, {0.5, 0.5}, net_a, 3, 1);
  const AssignmentResult b = assign(s, 80, 2, {0.9, 0.1}, net_b, 3, 1);
  const std::size_t n = joint.iterations.size();
  ASSERT_GE(n, 3u);
  EXPECT_EQ(n, std::max(a.iterations.size(), b.iterations.size()));  // stops when both have
  for (std::size_t k = 0; k < n; ++k) {
    const ClassIterationRecord& it = joint.iterations[k];
    if (k < a.iterations.size()) {
      EXPECT_EQ(it.classes[0].shares, a.iterations[k].shares) << k;
    }
    if (k < b.iterations.size()) {
      EXPECT_EQ(it.classes[1].shares, b.iterations[k].shares) << k;
    }
    EXPECT_DOUBLE_EQ(it.relative_gap, classes_relative_gap({it.classes[0].counts, it.classes[1].counts},
                                                   {it.classes[0].mean_travel_time_s, it.classes[1].mean_travel_time_s}));
    ASSERT_EQ(it.group_gap.size(), 2u);
    EXPECT_DOUBLE_EQ(it.group_gap[1], it.classes[1].relative_gap);
  }
  // Both reach Wardrop: class B's equilibrium splits 80 as 0.1 n = 0.3 (80 − n) → n = 60.
  EXPECT_NEAR(joint.final_shares[1][0], 0.75, 0.02);
  EXPECT_TRUE(joint.converged) << joint.iterations.back().classes[0].relative_gap << " "
                               << joint.iterations.back().classes[1].relative_gap << " " << a.iterations.size() << " "
                               << b.iterations.size();
  EXPECT_EQ(joint.groups, (std::vector<int>{0, 1}));
}

// A corridor with a flow group (sliced) on two identical routes and a count group that is not assigned.
World two_group_world() {
  Scenario sc = test::make_scenario({test::rect(0, 0, 20, 4)}, {},
                                    {test::area("o", AreaKind::Origin, test::rect(0, 0, 4, 4)),
                                     test::area("d", AreaKind::Destination, test::rect(18, 0, 20, 4))});
  DemandGroup f = flow_group({{.start_s = 0.0, .end_s = 60.0, .per_hour = 3600.0}});
  DemandGroup c = test::count_group("o", "d", 10);
  c.routes = {{{"d"}, 0.3, ""}, {{"d"}, 0.7, ""}};
  sc.demand = {f, c};
  return build_world(sc);
}

TEST(ClassRunOptions, SlicedGroupsGetRoutesPerPedestrianWithEachClassCounts) {
  const World world = two_group_world();
  const AssignmentClasses k = assignment_classes(world.input.demand, {0}, 20.0, 20);  // 3 classes of 20
  ASSERT_EQ(k.list.size(), 3u);
  const std::vector<std::vector<int>> counts = {{20, 0}, {5, 15}, {10, 10}};
  const RunOptions o = class_run_options(world, k, counts, 11, RunOptions{});
  EXPECT_EQ(o.seed, 11u);
  ASSERT_EQ(o.route_of.size(), 2u);
  ASSERT_EQ(o.route_of[0].size(), 60u);
  const std::vector<double> times = scheduled_departures(world.input.demand[0]);
  std::vector<std::vector<int>> seen(3, std::vector<int>(2, 0));
  for (std::size_t i = 0; i < times.size(); ++i) ++seen[k.class_of(0, times[i])][o.route_of[0][i]];
  EXPECT_EQ(seen, counts);
  // The unassigned group keeps its scenario shares (30/70 of 10).
  EXPECT_TRUE(o.route_of[1].empty());
  EXPECT_EQ(o.route_counts[1], (std::vector<int>{3, 7}));
  // Another seed shuffles within the classes, never across them.
  const RunOptions o2 = class_run_options(world, k, counts, 12, RunOptions{});
  EXPECT_NE(o2.route_of[0], o.route_of[0]);
  // The simulator walks them: every pedestrian's recorded route is the one given.
  const RunResult r = simulate(world, o);
  int checked = 0;
  for (const PedestrianRecord& p : r.pedestrians) {
    if (p.group != 0) continue;
    const int c = k.class_of(0, p.scheduled_s);
    if (c == 0) {
      EXPECT_EQ(p.route, 0) << p.id;  // class 0 is all on route 0
    }
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}

TEST(ClassRunOptions, EquilibriumOptionsRealiseTheFinalShares) {
  const World world = two_group_world();
  const AssignmentClasses one = assignment_classes(world.input.demand, {0, 1}, 0.0);
  const RunOptions o = equilibrium_run_options(world, one, {{0.25, 0.75}, {0.5, 0.5}}, 5, 1);
  // Unsliced groups get counts (the simulator's own realisation), largest remainder.
  EXPECT_EQ(o.route_counts[0], (std::vector<int>{15, 45}));
  EXPECT_EQ(o.route_counts[1], (std::vector<int>{5, 5}));
  EXPECT_TRUE(o.route_of[0].empty());
  // The probe: at least one pedestrian per route when the driver kept one.
  const RunOptions p = equilibrium_run_options(world, one, {{1.0, 0.0}, {1.0, 0.0}}, 5, 1);
  EXPECT_EQ(p.route_counts[0], (std::vector<int>{59, 1}));
}

}  // namespace
}  // namespace pedroute
