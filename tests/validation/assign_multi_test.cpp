// Multi-class and time-sliced assignment with the real simulator: exit
// choice between two doors (equal: an even split; one twice as wide: its share in the band
// 0.6–0.75, the capacity ratio 2/3 when door flow is proportional to width), flow demand on the
// two-corridor toy, two groups assigned together, and departure-time slices under a flow that is
// light, then heavy. Small crowds and few replications, so that CI runs it in seconds; the
// tolerances come from the replication noise measured here (comments).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "assign/world_assignment.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace pedroute {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

// A 10 m × 10 m room, two doors in its east wall (centred at y = 2.5 and y = 7.5, equally far from
// the origin), each into a 3 m stub that ends in an exit area. The group may leave by either
// (destination set); route 1 = door A, route 2 = door B.
Scenario room_with_two_doors(double width_a, double width_b, int pedestrians) {
  Scenario sc;
  sc.name = "two doors";
  const double a0 = 2.5 - width_a / 2, a1 = 2.5 + width_a / 2, b0 = 7.5 - width_b / 2, b1 = 7.5 + width_b / 2;
  sc.geometry.walkable = {rect(0, 0, 10, 10), rect(9.9, a0, 13, a1), rect(9.9, b0, 13, b1)};
  sc.geometry.areas = {
      {"start", AreaKind::Origin, rect(1, 1, 6, 9)},  // 40 m²
      {"measure", AreaKind::Measurement, rect(0, 0, 7, 10)},
      {"exit A", AreaKind::Destination, rect(12, a0, 13, a1)},
      {"exit B", AreaKind::Destination, rect(12, b0, 13, b1)},
  };
  sc.model.types = builtin_pedestrian_types(sc.model.params);
  DemandGroup g;
  g.name = "room";
  g.origin = "start";
  g.destinations = {"exit A", "exit B"};
  g.count = pedestrians;
  g.routes = {{{"exit A"}, 0.5, "door A"}, {{"exit B"}, 0.5, "door B"}};
  sc.demand = {g};
  return sc;
}

// The two-corridor toy of assign_toy_test.cpp: passage A short and 1 m wide, B ≈ 14 m longer, 2 m.
Scenario two_corridors() {
  Scenario sc;
  sc.name = "two corridors";
  sc.geometry.walkable = {rect(0, 0, 30, 14)};
  sc.geometry.obstacles = {rect(6, 1, 24, 12)};
  sc.geometry.areas = {
      {"start", AreaKind::Origin, rect(0, 0, 5, 8)},
      {"measure", AreaKind::Measurement, rect(0, 0, 5.5, 14)},
      {"via A", AreaKind::Intermediate, rect(23, 0, 24, 1)},
      {"via B", AreaKind::Intermediate, rect(23, 12, 24, 14)},
      {"end", AreaKind::Destination, rect(28, 0, 30, 5)},
  };
  sc.model.types = builtin_pedestrian_types(sc.model.params);
  return sc;
}

DemandGroup corridor_group(const std::string& name) {
  DemandGroup g;
  g.name = name;
  g.origin = "start";
  g.destinations = {"end"};
  g.routes = {{{"via A", "end"}, 0.5, "route 1"}, {{"via B", "end"}, 0.5, "route 2"}};
  return g;
}

// These tests check where the method goes with small crowds and R = 2–4, not the stop rule: at that
// R the noise floor is far above gap_tolerance and the noise-aware rule would stop within it after a
// few iterations (docs/assignment.md, "Stopping rules"), so they keep the stop without a noise margin.
MethodParameters without_noise_margin() {
  MethodParameters p;
  p.gap_noise_z = 0.0;
  return p;
}

AssignmentSettings gawron(const std::string& init, int replications, int iterations) {
  AssignmentSettings s;
  s.method = AssignmentMethod::Gawron;
  s.init = init;
  s.replications = replications;
  s.max_iterations = iterations;
  return s;
}

// Mean share of route `r` of class `c` over the last `n` iterations (the estimate of the
// equilibrium once the curve has settled; one iteration alone jitters by a pedestrian or two).
double settled_share(const ClassAssignmentResult& res, int c, int r, int n) {
  double sum = 0.0;
  const int k0 = std::max(0, static_cast<int>(res.iterations.size()) - n);
  for (int k = k0; k < static_cast<int>(res.iterations.size()); ++k) sum += res.iterations[k].classes[c].shares[r];
  return sum / (static_cast<int>(res.iterations.size()) - k0);
}

double last_gap(const ClassAssignmentResult& res, int n) {  // smallest overall gap of the last n iterations
  double g = INFINITY;
  for (int k = std::max(0, static_cast<int>(res.iterations.size()) - n); k < static_cast<int>(res.iterations.size()); ++k)
    g = std::min(g, res.iterations[k].relative_gap);
  return g;
}

void print(const char* what, const ClassAssignmentResult& res) {
  for (const ClassIterationRecord& it : res.iterations) {
    std::printf("%s it %2d gap %.4f |", what, it.iteration, it.relative_gap);
    for (const IterationRecord& c : it.classes)
      std::printf(" %.3f/%.3f (%.1f, %.1f s, gap %.4f)", c.shares[0], c.shares[1], c.mean_travel_time_s[0],
                  c.mean_travel_time_s[1], c.relative_gap);
    std::printf("\n");
  }
}

TEST(AssignMulti, TwoEqualDoorsSplitEvenly) {
  const World world = build_world(room_with_two_doors(1.0, 1.0, 80));
  // From 97 % on door A: the symmetric equilibrium must be found, not just kept.
  const WorldAssignment a = assign_world(world, gawron("shortest-97", 4, 10), {}, 3, 2, {}, without_noise_margin());
  print("equal doors", a.result);
  const double share = settled_share(a.result, 0, 0, 4);
  // Tolerance from the replication noise: with R = 4 the settled share over base seeds 1–6 was
  // 0.483–0.522 (sd 0.017, i.e. ±1–2 pedestrians of 80: a door's pooled mean carries ≈ 0.5–1 s of
  // noise, one pedestrian moves it by ≈ 0.4 s); 0.06 is 3.5 sd.
  EXPECT_NEAR(share, 0.5, 0.06);
}

TEST(AssignMulti, ADoorTwiceAsWideTakesTwoThirds) {
  const World world = build_world(room_with_two_doors(1.0, 2.0, 80));
  const WorldAssignment a = assign_world(world, gawron("equal", 4, 10), {}, 3, 2, {}, without_noise_margin());
  print("wide door B", a.result);
  const double share_b = settled_share(a.result, 0, 1, 4);
  // Over base seeds 1–6: 0.630–0.654 (capacity ratio 2/3 minus the wide door's longer approach).
  EXPECT_GT(share_b, 0.6);
  EXPECT_LT(share_b, 0.75);
}

TEST(AssignMulti, FlowDemandOnTheTwoCorridorsConverges) {
  Scenario sc = two_corridors();
  DemandGroup g = corridor_group("inflow");
  g.flow = {{.start_s = 0.0, .end_s = 60.0, .per_hour = 5400.0}};  // 1.5 P/s for 60 s: 90 pedestrians
  sc.demand = {g};
  const World world = build_world(sc);
  const WorldAssignment a = assign_world(world, gawron("equal", 2, 10), {}, 7, 2, {}, without_noise_margin());
  print("flow", a.result);
  ASSERT_EQ(a.classes.list.size(), 1u);
  EXPECT_EQ(a.classes.list[0].pedestrians, 90);
  // Equal shares load each passage with 0.75 P/s, below A's capacity (≈ 0.76 P/s): A (shorter by
  // ≈ 10 s) is faster, so the shares shift towards it ...
  const double share_a = settled_share(a.result, 0, 0, 3);
  EXPECT_GT(share_a, 0.6);
  EXPECT_LT(share_a, 0.99);  // ... but not all of it: 1.5 P/s would queue at A.
  // ... and the gap falls to the noise floor (a pedestrian is ≈ 0.01 of the gap here).
  EXPECT_LE(last_gap(a.result, 3), 0.02);
  EXPECT_LT(last_gap(a.result, 3), a.result.iterations.front().relative_gap);
}

TEST(AssignMulti, TwoGroupsAssignedTogetherBothConverge) {
  Scenario sc = two_corridors();
  DemandGroup crowd = corridor_group("crowd");
  crowd.count = 50;
  DemandGroup inflow = corridor_group("inflow");
  inflow.flow = {{.start_s = 0.0, .end_s = 40.0, .per_hour = 3600.0}};  // 40 more, 1 P/s
  sc.demand = {crowd, inflow};
  const World world = build_world(sc);
  const WorldAssignment a = assign_world(world, gawron("equal", 2, 12), {}, 5, 2, {}, without_noise_margin());
  print("two groups", a.result);
  ASSERT_EQ(a.classes.list.size(), 2u);
  ASSERT_EQ(a.result.groups, (std::vector<int>{0, 1}));
  // Both groups reach a gap at the integer floor: with ≈ 45 pedestrians a group cannot split finer
  // than one pedestrian, which moves a route's mean by ≈ 1.5 s of ≈ 50 s, so the best integer split
  // leaves a gap up to ≈ ½·1.5/50 ≈ 0.015; with R = 2 noise on top, 0.03 (observed: 0.0005 and 0.019).
  double best[2] = {INFINITY, INFINITY};
  for (std::size_t k = a.result.iterations.size() - 3; k < a.result.iterations.size(); ++k)
    for (int g = 0; g < 2; ++g) best[g] = std::min(best[g], a.result.iterations[k].group_gap[g]);
  EXPECT_LE(best[0], 0.03);
  EXPECT_LE(best[1], 0.03);
  EXPECT_LT(a.result.iterations.back().relative_gap, a.result.iterations.front().relative_gap);
}

TEST(AssignMulti, EarlyLightSliceStaysOnTheShortRouteTheHeavySliceSpreads) {
  Scenario sc = two_corridors();
  DemandGroup g = corridor_group("inflow");
  // 0.5 P/s for a minute (30 pedestrians, below A's capacity), then 2 P/s (120, far above it).
  g.flow = {{.start_s = 0.0, .end_s = 60.0, .per_hour = 1800.0}, {.start_s = 60.0, .end_s = 120.0, .per_hour = 7200.0}};
  sc.demand = {g};
  const World world = build_world(sc);
  AssignmentSettings s = gawron("equal", 2, 10);
  s.slice_s = 60.0;
  s.min_class_pedestrians = 20;
  const WorldAssignment a = assign_world(world, s, {}, 11, 2, {}, without_noise_margin());
  print("slices", a.result);
  ASSERT_EQ(a.classes.list.size(), 2u);
  EXPECT_EQ(a.classes.list[0].pedestrians, 30);
  EXPECT_EQ(a.classes.list[1].pedestrians, 120);
  const double early_a = settled_share(a.result, 0, 0, 3), late_a = settled_share(a.result, 1, 0, 3);
  EXPECT_GT(early_a, 0.85);          // the light slice: (nearly) everyone on the short passage
  EXPECT_LT(late_a, early_a - 0.2);  // the heavy slice spreads onto the long one
  EXPECT_GT(1.0 - late_a, 0.2);
}

}  // namespace
}  // namespace pedroute
