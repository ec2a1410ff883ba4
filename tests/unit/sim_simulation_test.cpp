// Simulation runs on small scenarios built in code: RiMEA tests 1 and 6, invariants, determinism,
// demand, routes, counting lines, density maps.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "sim/simulation.hpp"
#include "../support/sim_test_scenarios.hpp"

namespace pedroute {
namespace {

using test::area;
using test::rect;

// RiMEA test 1: one pedestrian at 1.33 m/s walks 40 m in 26–34 s.
TEST(SimRimea, Test1CorridorTravelTime) {
  const World world = build_world(test::rimea1_corridor());
  for (std::uint64_t seed : {1, 2, 3}) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = simulate(world, o);
    ASSERT_EQ(r.pedestrians.size(), 1u);
    EXPECT_FALSE(r.timed_out);
    const double tt = r.pedestrians[0].arrival_s - r.pedestrians[0].created_s;
    std::printf("RiMEA 1, seed %d: travel time %.2f s\n", static_cast<int>(seed), tt);
    EXPECT_GE(tt, 26.0);
    EXPECT_LE(tt, 34.0);
  }
}

// RiMEA test 6: 20 pedestrians round a left corner; all arrive, nobody is ever off the walkable area.
TEST(SimRimea, Test6CornerAllArriveNeverInsideWalls) {
  const World world = build_world(test::rimea6_corner());
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    int off_walkable = 0;
    long frames = 0;
    test::EveryStep observer([&](const AgentsView& v) {
      ++frames;
      for (std::size_t k = 0; k < v.size(); ++k)
        if (!is_walkable(world.input.geometry, v.position[k])) ++off_walkable;
    });
    RunOptions o;
    o.seed = seed;
    o.trajectories = &observer;
    const RunResult r = simulate(world, o);
    EXPECT_FALSE(r.timed_out) << "seed " << seed;
    EXPECT_EQ(r.present_at_end, 0);
    ASSERT_EQ(r.pedestrians.size(), 20u);
    for (const auto& p : r.pedestrians) EXPECT_TRUE(std::isfinite(p.arrival_s));
    EXPECT_EQ(off_walkable, 0) << "seed " << seed;
    EXPECT_GT(frames, 100);
  }
}

// Invariants in a crowded bottleneck: no NaN, created = arrived + present at every step, no overlap
// deeper than 0.1 m lasting 1 s.
TEST(SimInvariants, BottleneckNoNanConservationNoSustainedOverlap) {
  const World world = build_world(test::room_with_door(6.0, 5.0, 0.8, 60));
  std::set<int> ever;
  int nan_count = 0, conservation_errors = 0;
  std::map<std::pair<int, int>, int> deep;  // pair → consecutive steps deeper than 0.1 m
  int worst_run = 0;
  std::set<int> arrived_so_far;
  const double dt = world.input.model.time_step_s;
  std::set<int> previous;
  test::EveryStep observer([&](const AgentsView& v) {
    std::set<int> now(v.id.begin(), v.id.end());
    for (int id : previous)
      if (!now.count(id)) arrived_so_far.insert(id);
    previous = now;
    ever.insert(v.id.begin(), v.id.end());
    if (static_cast<int>(ever.size()) != static_cast<int>(now.size() + arrived_so_far.size())) ++conservation_errors;
    std::map<std::pair<int, int>, int> next;
    for (std::size_t a = 0; a < v.size(); ++a) {
      if (!std::isfinite(v.position[a].x) || !std::isfinite(v.position[a].y) || !std::isfinite(v.velocity[a].x) ||
          !std::isfinite(v.velocity[a].y))
        ++nan_count;
      for (std::size_t b = a + 1; b < v.size(); ++b) {
        const double overlap = v.radius[a] + v.radius[b] - norm(v.position[a] - v.position[b]);
        if (overlap > 0.1) {
          const auto key = std::make_pair(v.id[a], v.id[b]);
          const int run = (deep.count(key) ? deep[key] : 0) + 1;
          next[key] = run;
          worst_run = std::max(worst_run, run);
        }
      }
    }
    deep = std::move(next);
  });
  RunOptions o;
  o.trajectories = &observer;
  const RunResult r = simulate(world, o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(nan_count, 0);
  EXPECT_EQ(conservation_errors, 0);
  EXPECT_LT(worst_run * dt, 1.0) << "an overlap deeper than 0.1 m lasted " << worst_run * dt << " s";
  int arrived = 0;
  for (const auto& p : r.pedestrians) arrived += std::isfinite(p.arrival_s);
  EXPECT_EQ(static_cast<int>(r.pedestrians.size()), arrived + r.present_at_end);
}

// Adversarial pushing crowd: fast pedestrians jam against a thin wall (2 cm) with a gap narrower than
// a body. No centre may ever cross a wall segment (checked step to step), enter an obstacle or come
// closer than the clearance to a wall.
class SimWallsTest : public ::testing::TestWithParam<double> {};

TEST_P(SimWallsTest, AdversarialPushingCrowdNeverCrossesWalls) {
  Scenario sc = test::make_scenario({rect(0, 0, 10, 6)}, {rect(6, 0, 6.02, 2.8), rect(6, 3.2, 6.02, 6)},
                                    {area("room", AreaKind::Origin, rect(0, 0, 5, 6)),
                                     area("exit", AreaKind::Destination, rect(9, 0, 10, 6))});
  test::add_fixed_speed_type(sc, "pusher", 2.0);
  sc.model.types.back().params.vmax_factor = 2.0;
  sc.model.types.back().params.a_wall = GetParam();  // 0: only the hard constraint holds them
  sc.model.max_time_s = 20.0;
  sc.demand.push_back(test::count_group("room", "exit", 80, {{"pusher", 1.0}}));
  const World world = build_world(sc);
  std::map<int, Vec2> last;
  int crossings = 0, off = 0, too_close = 0;
  long frames = 0;
  test::EveryStep observer([&](const AgentsView& v) {
    ++frames;
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec2 p = v.position[k];
      if (const auto it = last.find(v.id[k]); it != last.end())
        for (const Segment& w : world.walls) crossings += segments_intersect(it->second, p, w);
      last[v.id[k]] = p;
      off += !is_walkable(world.input.geometry, p);
      for (const Segment& w : world.walls) too_close += norm(closest_point(w, p) - p) < 0.05 - 1e-6;
    }
  });
  RunOptions o;
  o.trajectories = &observer;
  const RunResult r = simulate(world, o);
  EXPECT_GT(frames, 100);
  EXPECT_EQ(crossings, 0);
  EXPECT_EQ(off, 0);
  EXPECT_EQ(too_close, 0);
  int arrived = 0;
  for (const auto& p : r.pedestrians) arrived += std::isfinite(p.arrival_s);
  EXPECT_GT(arrived, 0);  // the gap is passable, with squeezing
  std::printf("a_wall %.2f: %d of 80 through the gap in 20 s\n", GetParam(), arrived);
}
INSTANTIATE_TEST_SUITE_P(WallForce, SimWallsTest, ::testing::Values(2.72, 0.0));

bool same_result(const RunResult& a, const RunResult& b) {
  if (a.pedestrians.size() != b.pedestrians.size() || a.end_time_s != b.end_time_s) return false;
  auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
  for (std::size_t k = 0; k < a.pedestrians.size(); ++k) {
    const auto &p = a.pedestrians[k], &q = b.pedestrians[k];
    if (p.v0 != q.v0 || p.radius != q.radius || p.route != q.route || !same(p.arrival_s, q.arrival_s) ||
        !same(p.measurement_entry_s, q.measurement_entry_s))
      return false;
  }
  if (a.lines.size() != b.lines.size()) return false;
  for (std::size_t l = 0; l < a.lines.size(); ++l) {
    if (a.lines[l].crossings.size() != b.lines[l].crossings.size()) return false;
    for (std::size_t k = 0; k < a.lines[l].crossings.size(); ++k)
      if (a.lines[l].crossings[k].time_s != b.lines[l].crossings[k].time_s ||
          a.lines[l].crossings[k].pedestrian != b.lines[l].crossings[k].pedestrian)
        return false;
  }
  return true;
}

TEST(SimDeterminism, ThreadsSeedsBitIdentical) {
  Scenario sc = test::room_with_door(8.0, 6.0, 1.0, 80);
  sc.demand[0].count = 0;
  sc.demand[0].flow = {{.start_s = 0.0, .end_s = 10.0, .per_hour = 7200}};  // flow creation too
  sc.demand.push_back(test::count_group("room", "exit", 80));
  sc.demand.back().name = "g2";  // group names are unique (validate())
  const World world = build_world(sc);
  RunOptions o1;
  o1.seed = 5;
  o1.threads = 1;
  o1.density_times_s = {6.0};
  RunOptions o2 = o1;
  o2.threads = 2;
  const RunResult a = simulate(world, o1), b = simulate(world, o2), c = simulate(world, o1);
  EXPECT_TRUE(same_result(a, b)) << "threads=1 vs threads=2";
  EXPECT_TRUE(same_result(a, c)) << "same seed twice";
  ASSERT_EQ(a.density_maps.size(), 1u);
  for (std::size_t k = 0; k < a.density_maps[0].density.size(); ++k) {
    const double x = a.density_maps[0].density[k], y = b.density_maps[0].density[k];
    ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y);
  }
  RunOptions o3 = o1;
  o3.seed = 6;
  EXPECT_FALSE(same_result(a, simulate(world, o3))) << "different seeds";
}

// Above 1000 agents the arrays are reordered spatially every 50 steps: still thread-independent.
TEST(SimDeterminism, LargeCrowdThreadsBitIdentical) {
  Scenario sc = test::make_scenario({rect(0, 0, 40, 30)}, {rect(30, 5, 31, 25)},
                                    {area("origin", AreaKind::Origin, rect(0, 0, 25, 30)),
                                     area("exit", AreaKind::Destination, rect(38, 0, 40, 30))});
  sc.demand.push_back(test::count_group("origin", "exit", 1200));
  sc.model.max_time_s = 3.0;
  const World world = build_world(sc);
  std::vector<Vec2> end1, end2;
  auto capture = [](std::vector<Vec2>& out) {
    return test::EveryStep([&out](const AgentsView& v) { out.assign(v.position.begin(), v.position.end()); });
  };
  test::EveryStep s1 = capture(end1), s2 = capture(end2);
  RunOptions o1;
  o1.trajectories = &s1;
  RunOptions o2 = o1;
  o2.threads = 2;
  o2.trajectories = &s2;
  const RunResult a = simulate(world, o1), b = simulate(world, o2);
  EXPECT_TRUE(same_result(a, b));
  ASSERT_EQ(end1.size(), 1200u);
  ASSERT_EQ(end1.size(), end2.size());
  for (std::size_t k = 0; k < end1.size(); ++k) ASSERT_TRUE(end1[k].x == end2[k].x && end1[k].y == end2[k].y);
}

TEST(SimDemand, PlacementIsNonOverlappingAndInsideOrigin) {
  const World world = build_world(test::room_with_door(8.0, 8.0, 1.0, 150));
  test::EveryStep observer([&](const AgentsView& v) {
    if (v.frame != 0) return;
    EXPECT_EQ(v.size(), 150u);
    const Polygon& origin = world.input.geometry.areas[0].polygon;
    for (std::size_t a = 0; a < v.size(); ++a) {
      EXPECT_TRUE(contains(origin, v.position[a]));
      for (std::size_t b = a + 1; b < v.size(); ++b)
        EXPECT_GE(norm(v.position[a] - v.position[b]), v.radius[a] + v.radius[b]);
    }
  });
  RunOptions o;
  o.trajectories = &observer;
  const RunResult r = simulate(world, o);
  // Types: the default mix is M30-50 / F30-50, speeds within the IMO ranges.
  for (const auto& p : r.pedestrians) {
    EXPECT_GE(p.v0, 0.71);
    EXPECT_LE(p.v0, 1.62);
    EXPECT_GE(p.radius, PedestrianType{}.radius_min);
    EXPECT_LE(p.radius, PedestrianType{}.radius_max);
  }
}

TEST(SimDemand, TooManyForTheOriginIsAPlacementError) {
  const World world = build_world(test::room_with_door(3.0, 3.0, 1.0, 200));  // 2.5 × 3 m², 200 people
  try {
    simulate(world, RunOptions{});
    FAIL() << "expected PlacementError";
  } catch (const PlacementError& e) {
    EXPECT_EQ(e.group(), 0);
  }
}

TEST(SimDemand, FlowCreatesAtRegularIntervals) {
  Scenario sc = test::rimea1_corridor();
  sc.demand[0].count = 0;
  sc.demand[0].flow = {{.start_s = 1.0, .end_s = 11.0, .per_hour = 1800}};  // one every 2 s
  const RunResult r = simulate(build_world(sc), RunOptions{});
  ASSERT_EQ(r.pedestrians.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.pedestrians[k].created_s, 1.0 + 2.0 * k, 1e-9);
}

// Two routes around a pillar via intermediate areas: each pedestrian passes its route's area, and the
// route counts are realised exactly.
TEST(SimRoutes, IntermediateAreasAreVisitedInOrder) {
  Scenario sc = test::make_scenario({rect(0, 0, 20, 8)}, {rect(8, 2, 12, 6)},
                                    {area("start", AreaKind::Origin, rect(0, 0, 3, 8)),
                                     area("up", AreaKind::Intermediate, rect(9, 6, 11, 8)),
                                     area("down", AreaKind::Intermediate, rect(9, 0, 11, 2)),
                                     area("end", AreaKind::Destination, rect(18, 0, 20, 8))});
  DemandGroup g = test::count_group("start", "end", 20);
  g.routes = {{{"up", "end"}, 0.5, "up"}, {{"down", "end"}, 0.5, "down"}};
  sc.demand.push_back(g);
  sc.geometry.lines.push_back({"upper", {{10, 6}, {10, 8}}});
  sc.geometry.lines.push_back({"lower", {{10, 0}, {10, 2}}});
  const World world = build_world(sc);
  RunOptions o;
  o.route_counts = {{14, 6}};
  const RunResult r = simulate(world, o);
  int up = 0;
  for (const auto& p : r.pedestrians) up += p.route == 0;
  EXPECT_EQ(up, 14);
  // Lines point up (a→b = +y); their left is −x, so walking +x is left → right: forward.
  EXPECT_EQ(r.lines[0].forward, 14);
  EXPECT_EQ(r.lines[0].backward, 0);
  EXPECT_EQ(r.lines[1].forward, 6);
  std::set<int> upper_ids;
  for (const auto& c : r.lines[0].crossings) upper_ids.insert(c.pedestrian);
  for (const auto& p : r.pedestrians) EXPECT_EQ(upper_ids.count(p.id) == 1, p.route == 0);
  EXPECT_FALSE(r.timed_out);
}

// Density map: a uniform crowd at known density reads back that density in its interior.
TEST(SimDensity, UniformLatticeReadsItsDensity) {
  const Grid grid = rasterise(test::make_scenario({rect(0, 0, 20, 20)}, {}, {}).geometry, 0.15);
  DensityAccumulator acc(grid, 0.2, 2.2, 1.0, 1.0);
  std::vector<int> id;
  std::vector<Vec2> pos, vel;
  std::vector<double> v0, r;
  std::vector<int> dest;
  // Square lattice 0.5 m → 4 P/m².
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      id.push_back(static_cast<int>(id.size()));
      pos.push_back({0.25 + 0.5 * i, 0.25 + 0.5 * j});
      vel.push_back({}), v0.push_back(1), r.push_back(0.2), dest.push_back(0);
    }
  AgentsView v;
  v.id = id, v.position = pos, v.velocity = vel, v.v0 = v0, v.radius = r, v.destination = dest;
  EXPECT_TRUE(acc.wants(0.5));
  EXPECT_FALSE(acc.wants(1.5));
  acc.add(v);
  acc.add(v);
  const DensityMap m = acc.result();
  double sum = 0;
  int n = 0;
  for (int j = 0; j < m.lattice.ny; ++j)
    for (int i = 0; i < m.lattice.nx; ++i) {
      const Vec2 c = m.lattice.centre(i, j);
      if (c.x > 5 && c.x < 15 && c.y > 5 && c.y < 15) sum += m.density[m.lattice.index(i, j)], ++n;
    }
  EXPECT_NEAR(sum / n, 4.0, 0.1);
}

}  // namespace
}  // namespace pedroute

namespace pedroute {
namespace {

// Dynamic potential wiring: two doors, the crowd starts in front of the lower one. With static
// fields most queue at the lower door; with the dynamic potential the queue's cost sends a larger
// share through the upper door, and the room empties sooner.
Scenario two_door_room() {
  Scenario sc = test::make_scenario({rect(0, 0, 14, 12)}, {rect(8, 0, 8.3, 2.5), rect(8, 3.5, 8.3, 8.5), rect(8, 9.5, 8.3, 12)},
                                    {area("room", AreaKind::Origin, rect(0, 0, 6, 6)),
                                     area("exit", AreaKind::Destination, rect(13, 0, 14, 12))});
  sc.geometry.lines.push_back({"lower", {{8.3, 2.5}, {8.3, 3.5}}});
  sc.geometry.lines.push_back({"upper", {{8.3, 8.5}, {8.3, 9.5}}});
  sc.demand.push_back(test::count_group("room", "exit", 100));
  return sc;
}

TEST(SimDynamicPotential, CongestionShiftsPedestriansToTheOtherDoor) {
  const World world = build_world(two_door_room());
  int plain_upper = 0, plain_lower = 0, dynamic_upper = 0;
  double plain_last = 0.0, dynamic_last = 0.0;
  for (std::uint64_t seed : {1, 2, 3}) {
    RunOptions o;
    o.seed = seed;
    const RunResult plain = simulate(world, o);
    o.dynamic_potential = true;
    const RunResult dynamic = simulate(world, o);
    EXPECT_EQ(dynamic.lines[0].forward + dynamic.lines[1].forward, 100);
    plain_upper += plain.lines[1].forward, plain_lower += plain.lines[0].forward;
    dynamic_upper += dynamic.lines[1].forward;
    plain_last += plain.last_arrival_s(), dynamic_last += dynamic.last_arrival_s();
  }
  std::printf("upper door (3 runs): static %d, dynamic %d; mean last arrival %.1f s vs %.1f s\n", plain_upper,
              dynamic_upper, plain_last / 3, dynamic_last / 3);
  EXPECT_LT(plain_upper, plain_lower);  // statically the lower door dominates
  EXPECT_GE(dynamic_upper, plain_upper + 20);
  EXPECT_LT(dynamic_last, plain_last);
}

// The dynamic potential's static part built once by the world and shared by every run (as the study's
// runs share it) gives the runs of one that each run builds for itself: for any thread count and
// however often it is used, so no run changes it.
TEST(SimDynamicPotential, WorldsSetupGivesTheRunsOfOneBuiltPerRun) {
  const World per_run = build_world(two_door_room());
  const World shared = build_world(two_door_room(), /*with_dynamic_potential=*/true);
  ASSERT_FALSE(per_run.dynamic_potential[1].has_value());
  ASSERT_TRUE(shared.dynamic_potential[1].has_value());
  RunOptions o;
  o.seed = 4;
  o.dynamic_potential = true;
  const RunResult reference = simulate(per_run, o);
  EXPECT_TRUE(same_result(reference, simulate(shared, o)));
  o.threads = 2;
  EXPECT_TRUE(same_result(reference, simulate(shared, o)));
  o.dynamic_potential = false;
  EXPECT_FALSE(same_result(reference, simulate(shared, o))) << "the dynamic potential must matter here";
}

}  // namespace
}  // namespace pedroute
