// Destination sets (a group leaves by any of several exits) and demand over time (piecewise flows,
// timetabled batches that wait for room).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "outputs/run_results.hpp"
#include "routes/route_generator.hpp"
#include "scenario/scenario_routes.hpp"
#include "sim/demand.hpp"
#include "sim/simulation.hpp"
#include "../support/sim_test_scenarios.hpp"

namespace pedroute {
namespace {

using test::area;
using test::rect;

// Hall 20 m × 8 m, an exit strip at each end, the origin in the middle 12 m.
Scenario hall_with_two_exits(int count) {
  Scenario sc = test::make_scenario({rect(0, 0, 20, 8)}, {},
                                    {area("hall", AreaKind::Origin, rect(4, 0, 16, 8)),
                                     area("west", AreaKind::Destination, rect(0, 0, 1, 8)),
                                     area("east", AreaKind::Destination, rect(19, 0, 20, 8))});
  DemandGroup g = test::count_group("hall", "west", count);
  g.destinations = {"west", "east"};
  sc.demand.push_back(g);
  return sc;
}

TEST(DemandSchedule, FlowPeriodsAndBatchesInOrder) {
  DemandGroup g;
  g.flow = {{.start_s = 10.0, .end_s = 12.0, .per_hour = 3600}, {.start_s = 0.0, .end_s = 2.0, .per_hour = 1800}};
  const std::vector<double> t = scheduled_departures(g);
  EXPECT_EQ(t, (std::vector<double>{0.0, 10.0, 11.0}));  // 1800/h: one at 0 s (the next is due at 2 s = end)
  DemandGroup b;
  b.timetable = {{.time_s = 120.0, .count = 3}, {.time_s = 60.0, .count = 2}};
  EXPECT_EQ(scheduled_departures(b), (std::vector<double>{60.0, 60.0, 120.0, 120.0, 120.0}));
}

TEST(DestinationSet, EachPedestrianLeavesByTheNearerExit) {
  const Scenario sc = hall_with_two_exits(30);
  const World world = build_world(sc);
  std::map<int, double> x0;  // first position of every pedestrian
  test::EveryStep sink([&](const AgentsView& v) {
    for (std::size_t k = 0; k < v.size(); ++k) x0.emplace(v.id[k], v.position[k].x);
  });
  RunOptions o;
  o.trajectories = &sink;
  const RunResult r = simulate(world, o);
  const int west = world.area_index("west"), east = world.area_index("east");
  int n_west = 0, n_east = 0;
  for (const PedestrianRecord& p : r.pedestrians) {
    ASSERT_FALSE(std::isnan(p.arrival_s)) << p.id;
    // 30 people in 96 m²: free walking, so the exit is the nearer one (the hall is symmetric about x = 10).
    if (std::abs(x0.at(p.id) - 10.0) > 0.5) {
      EXPECT_EQ(p.exit, x0.at(p.id) < 10.0 ? west : east) << p.id;
    }
    (p.exit == west ? n_west : n_east)++;
  }
  EXPECT_EQ(n_west + n_east, 30);
  EXPECT_GT(n_west, 0);
  EXPECT_GT(n_east, 0);
}

TEST(DestinationSet, GeneratedRoutesEndAtDifferentExits) {
  Scenario sc = hall_with_two_exits(30);
  const GeneratedRoutes g = with_generated_routes(sc, sc.routes, false);
  const DemandGroup& d = g.scenario.demand.at(0);
  ASSERT_GE(d.routes.size(), 2u);
  std::vector<std::string> ends;
  for (const RouteChoice& rc : d.routes) ends.push_back(rc.areas.back());
  EXPECT_NE(std::find(ends.begin(), ends.end(), "west"), ends.end());
  EXPECT_NE(std::find(ends.begin(), ends.end(), "east"), ends.end());
  // And the group walks them: everyone on a route ending at an exit leaves by that exit.
  const World world = build_world(g.scenario);
  const RunResult r = simulate(world, RunOptions{});
  for (const PedestrianRecord& p : r.pedestrians) {
    ASSERT_FALSE(std::isnan(p.arrival_s));
    EXPECT_EQ(world.input.geometry.areas[p.exit].name, d.routes[p.route].areas.back());
  }
}

// The four-exit hall (cases/): its origin spans the catchments of all four exits, and no split band
// separates two of them from the origin; still every exit is a route (the direct one where no
// decision leads there).
TEST(DestinationSet, EveryExitNearestForPartOfTheOriginIsARoute) {
  const Scenario sc = load_scenario(std::filesystem::path(PEDROUTE_SOURCE_DIR) / "cases/hall-four-exits/scenario.json");
  const GeneratedRoutes g = with_generated_routes(sc, sc.routes, false);
  std::vector<std::string> ends;
  for (const RouteChoice& rc : g.scenario.demand.at(0).routes) ends.push_back(rc.areas.back());
  for (const std::string& exit : sc.demand.at(0).destinations)
    EXPECT_NE(std::find(ends.begin(), ends.end(), exit), ends.end()) << exit;
}

TEST(DestinationSet, DynamicPotentialHeadsForTheSet) {
  const Scenario sc = hall_with_two_exits(40);
  RunOptions o;
  o.dynamic_potential = true;
  const World world = build_world(sc);
  const RunResult r = simulate(world, o);
  int west = 0;
  for (const PedestrianRecord& p : r.pedestrians) {
    ASSERT_FALSE(std::isnan(p.arrival_s));
    west += p.exit == world.area_index("west");
  }
  EXPECT_GT(west, 5);
  EXPECT_LT(west, 35);
}

// 60 pedestrians due at once in a 2 m × 2 m origin (room for far fewer): they enter as the first
// walk off, never overlapping, and the delay is reported.
TEST(Timetable, BatchWaitsForRoomWithoutOverlap) {
  Scenario sc = test::make_scenario({rect(0, 0, 30, 4)}, {},
                                    {area("platform", AreaKind::Origin, rect(0, 1, 2, 3)),
                                     area("exit", AreaKind::Destination, rect(29, 0, 30, 4))});
  DemandGroup g = test::count_group("platform", "exit", 0);
  g.timetable = {{.time_s = 5.0, .count = 60}};
  sc.demand.push_back(g);
  const World world = build_world(sc);
  // Gap between a newly entered body and everyone present in the frame it first appears in.
  double min_gap = INFINITY;
  std::vector<char> seen(60, 0);
  test::EveryStep sink([&](const AgentsView& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (seen.at(v.id[i])) continue;
      seen[v.id[i]] = 1;
      for (std::size_t j = 0; j < v.size(); ++j)
        if (j != i) min_gap = std::min(min_gap, norm(v.position[i] - v.position[j]) - v.radius[i] - v.radius[j]);
    }
  });
  RunOptions o;
  o.trajectories = &sink;
  const RunResult r = simulate(world, o);
  ASSERT_EQ(r.pedestrians.size(), 60u);
  int delayed = 0;
  for (const PedestrianRecord& p : r.pedestrians) {
    EXPECT_EQ(p.scheduled_s, 5.0);
    EXPECT_GE(p.created_s, p.scheduled_s);
    EXPECT_FALSE(std::isnan(p.arrival_s));
    delayed += p.created_s > p.scheduled_s;
  }
  // A 2 m × 2 m origin holds at most ~4 m² · 1 / (π·0.25²) ≈ 20 bodies placed at random; at most
  // ~ that many entered on time.
  EXPECT_GE(delayed, 30);
  EXPECT_GE(min_gap, 0.0);  // nobody is placed into another
}

TEST(Timetable, PiecewiseFlowCreatesAtEachRate) {
  Scenario sc = test::rimea1_corridor();
  sc.demand[0].count = 0;
  sc.demand[0].flow = {{.start_s = 0.0, .end_s = 10.0, .per_hour = 720}, {.start_s = 10.0, .end_s = 20.0, .per_hour = 1440}};
  const RunResult r = simulate(build_world(sc), RunOptions{});
  int first = 0, second = 0;
  for (const PedestrianRecord& p : r.pedestrians) (p.scheduled_s < 10.0 ? first : second)++;
  EXPECT_EQ(first, 2);    // 720/h: every 5 s
  EXPECT_EQ(second, 4);   // 1440/h: every 2.5 s
}

}  // namespace
}  // namespace pedroute
