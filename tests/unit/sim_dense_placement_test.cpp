// Initial placement up to the packing limit: count groups at 4.5 P/m² (default
// radii) and 6 P/m² (radii 0.18-0.20 m) in a room with a door, above random sequential adsorption's
// ~3.4 P/m². Checked against geometry directly (point in polygon, brute-force distances to every
// wall segment and every other body), not against the placement code's own grids.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "scenario/scenario.hpp"
#include "sim/placement.hpp"
#include "sim/simulation.hpp"
#include "../support/sim_test_scenarios.hpp"

namespace pedroute {
namespace {

using test::rect;

constexpr double kRoom = 6.0;  // the origin is kRoom × kRoom m² (room_with_door's origin)

double distance_to_segment(Vec2 p, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double t = std::clamp(dot(p - s.a, e) / dot(e, e), 0.0, 1.0);
  return norm(p - (s.a + t * e));
}

Scenario dense_room(int count) {
  return test::room_with_door(kRoom, kRoom + 0.5, 1.2, count);  // origin [0, 6] × [0, 6]
}

Scenario dense_room_small_bodies(int count) {
  Scenario sc = dense_room(count);
  PedestrianType t = sc.model.types.front();
  t.name = "small";
  t.radius_min = 0.18;
  t.radius_max = 0.20;
  sc.model.types.push_back(t);
  sc.demand[0].mix = {{"small", 1.0}};
  return sc;
}

struct Placed {
  std::vector<Vec2> position;
  std::vector<double> radius;
  RunResult result;
  bool finite = true;  // no NaN/inf position or velocity in any frame
};

Placed run(const World& world, std::uint64_t seed, int threads) {
  Placed out;
  test::EveryStep observer([&](const AgentsView& v) {
    if (v.frame == 0) {
      out.position.assign(v.position.begin(), v.position.end());
      out.radius.assign(v.radius.begin(), v.radius.end());
    }
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v.position[k].x + v.position[k].y + v.velocity[k].x + v.velocity[k].y)) out.finite = false;
  });
  RunOptions o;
  o.seed = seed;
  o.threads = threads;
  o.trajectories = &observer;
  out.result = simulate(world, o);
  return out;
}

// Everyone inside the origin and the walkable area, ≥ R from every wall, no two bodies overlapping
// (exactly: centre distance ≥ R_a + R_b, no tolerance).
void expect_valid_start(const World& world, const Placed& p, std::size_t count) {
  const Geometry& g = world.input.geometry;
  const Polygon& origin = g.find_area("room")->polygon;
  const std::vector<Segment> walls = wall_segments(g);
  ASSERT_EQ(p.position.size(), count);
  int outside = 0, too_close = 0, overlaps = 0;
  for (std::size_t a = 0; a < count; ++a) {
    if (!contains(origin, p.position[a]) || !is_walkable(g, p.position[a])) ++outside;
    double wall = std::numeric_limits<double>::infinity();
    for (const Segment& s : walls) wall = std::min(wall, distance_to_segment(p.position[a], s));
    if (wall < p.radius[a]) ++too_close;
    for (std::size_t b = a + 1; b < count; ++b)
      if (norm(p.position[a] - p.position[b]) < p.radius[a] + p.radius[b]) ++overlaps;
  }
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(too_close, 0);
  EXPECT_EQ(overlaps, 0);
}

void expect_everyone_leaves(const Placed& p) {
  EXPECT_TRUE(p.finite);
  EXPECT_FALSE(p.result.timed_out);
  EXPECT_EQ(p.result.present_at_end, 0);
  for (const PedestrianRecord& r : p.result.pedestrians) EXPECT_TRUE(std::isfinite(r.arrival_s));
}

void expect_identical(const Placed& a, const Placed& b) {
  ASSERT_EQ(a.position.size(), b.position.size());
  for (std::size_t k = 0; k < a.position.size(); ++k) {
    EXPECT_EQ(a.position[k].x, b.position[k].x);
    EXPECT_EQ(a.position[k].y, b.position[k].y);
    EXPECT_EQ(a.radius[k], b.radius[k]);
  }
  ASSERT_EQ(a.result.pedestrians.size(), b.result.pedestrians.size());
  for (std::size_t k = 0; k < a.result.pedestrians.size(); ++k)
    EXPECT_EQ(a.result.pedestrians[k].arrival_s, b.result.pedestrians[k].arrival_s);
}

TEST(SimDensePlacement, DefaultRadiiAt4_5PerSquareMetre) {
  const int count = static_cast<int>(4.5 * kRoom * kRoom);  // 162
  const World world = build_world(dense_room(count));
  for (std::uint64_t seed : {1, 2}) {
    const Placed p = run(world, seed, 1);
    expect_valid_start(world, p, count);
    expect_everyone_leaves(p);
    if (seed == 1) expect_identical(p, run(world, seed, 2));
  }
}

TEST(SimDensePlacement, SmallBodiesAt6PerSquareMetre) {
  const int count = static_cast<int>(6.0 * kRoom * kRoom);  // 216
  const World world = build_world(dense_room_small_bodies(count));
  const Placed p = run(world, 3, 1);
  for (double r : p.radius) {
    EXPECT_GE(r, 0.18);
    EXPECT_LE(r, 0.20);
  }
  expect_valid_start(world, p, count);
  expect_everyone_leaves(p);
  expect_identical(p, run(world, 3, 2));
  expect_identical(p, run(world, 3, 1));
}

// Different seeds give different dense starts (the lattice is jittered and the sites shuffled).
TEST(SimDensePlacement, SeedChangesTheStart) {
  const World world = build_world(dense_room(162));
  const Placed a = run(world, 1, 1), b = run(world, 2, 1);
  int same = 0;
  for (std::size_t k = 0; k < a.position.size(); ++k) same += a.position[k].x == b.position[k].x && a.position[k].y == b.position[k].y;
  EXPECT_LT(same, 10);
}

// Above the limit: a PlacementError for group 0 naming the maximum count and density. The
// named maximum is below what equal discs of the smallest radius could reach on a hexagonal lattice
// over the whole origin (1/(2√3 r_min²)), above the 4.5 P/m² placed above, and it can itself be placed.
TEST(SimDensePlacement, AboveTheLimitTheErrorNamesIt) {
  const int too_many = static_cast<int>(7.0 * kRoom * kRoom);
  int named = -1;
  try {
    simulate(build_world(dense_room(too_many)), RunOptions{});
    FAIL() << "expected PlacementError";
  } catch (const PlacementError& e) {
    EXPECT_EQ(e.group(), 0);
    const std::string what = e.what();
    std::printf("%s\n", what.c_str());
    const auto at = what.find("at most ");
    ASSERT_NE(at, std::string::npos) << what;
    named = std::stoi(what.substr(at + 8));
    EXPECT_NE(what.find("P/m²"), std::string::npos) << what;
  }
  EXPECT_LT(named, too_many);
  EXPECT_LE(named / (kRoom * kRoom), 1.0 / (2.0 * std::sqrt(3.0) * 0.20 * 0.20));
  EXPECT_GE(named / (kRoom * kRoom), 4.5);
  const World at_limit = build_world(dense_room(named));
  const Placed p = run(at_limit, 1, 1);
  expect_valid_start(at_limit, p, static_cast<std::size_t>(named));
  EXPECT_THROW(simulate(build_world(dense_room(named + 1)), RunOptions{}), PlacementError);
}

// The shipped bottleneck with bodies of radius 0.45-0.5 m, wider than the model's wall index looks
// (its pad is the 0.5 m wall range): the limit is still measured against the real walls.
Scenario bottleneck_with_wide_bodies(int count) {
  nlohmann::json j = nlohmann::json::parse(read_file(std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/bottleneck.json"));
  j["model"]["radius"] = {{"min", 0.45}, {"max", 0.5}};
  j["demand"][0]["count"] = count;
  return parse_scenario(j.dump(), "bottleneck-wide.json");
}

int named_maximum(const Scenario& sc) {
  try {
    simulate(build_world(sc), RunOptions{});
  } catch (const PlacementError& e) {
    const std::string what = e.what();
    const auto at = what.find("at most ");
    if (at == std::string::npos) return -1;
    return std::stoi(what.substr(at + 8));
  }
  return -2;  // placed
}

// 150 such bodies do not fit the 7.5 m × 9 m room; the error names a maximum that places (checked
// body by body against every wall and body), that is more than the 30 known to place and at most
// what equal discs of the smallest radius reach on a hexagonal lattice over the whole room
// (67.5 m² / (2√3 · 0.45²) = 96), and that the error for 20 % more names too.
TEST(SimDensePlacement, BodiesWiderThanTheWallIndexPadHaveTheRealLimit) {
  const int named = named_maximum(bottleneck_with_wide_bodies(150));
  EXPECT_GT(named, 30);
  EXPECT_LE(named, 96);
  const World at_limit = build_world(bottleneck_with_wide_bodies(named));
  for (std::uint64_t seed : {1, 2, 3}) {
    RunOptions o;
    o.seed = seed;
    Simulation sim(at_limit, o);
    const AgentsView v = sim.agents();
    Placed p;
    p.position.assign(v.position.begin(), v.position.end());
    p.radius.assign(v.radius.begin(), v.radius.end());
    expect_valid_start(at_limit, p, static_cast<std::size_t>(named));
  }
  EXPECT_EQ(named_maximum(bottleneck_with_wide_bodies(named * 6 / 5)), named);
}

// place_dense on its own: bodies of an earlier group are fixed obstacles, nobody overlaps them or
// each other, and everyone obeys the rule (here: centre ≥ R inside a 5 m × 5 m box).
TEST(SimDensePlacement, PlaceDenseAvoidsFixedDiscs) {
  const double side = 5.0;
  const Box box{{0.0, 0.0}, {side, side}};
  const auto inside = [&](Vec2 p, double r) { return p.x >= r && p.x <= side - r && p.y >= r && p.y <= side - r; };
  const std::vector<Disc> fixed = {{{1.0, 1.0}, 0.25}, {{2.5, 2.5}, 0.25}, {{4.0, 1.5}, 0.22}};
  SplitMix64 rng(7);
  std::vector<double> radii;
  for (int k = 0; k < 90; ++k) radii.push_back(rng.uniform(0.20, 0.25));  // 3.6 P/m² beside the fixed three
  DensePlacementInput in;
  in.box = box;
  in.radii = radii;
  in.clearance = 0.25;
  in.min_spacing = densest_lattice_spacing(std::sqrt((0.2 * 0.2 + 0.2 * 0.25 + 0.25 * 0.25) / 3.0));
  in.fixed = fixed;
  const auto centres = place_dense(in, inside, rng);
  ASSERT_TRUE(centres.has_value());
  ASSERT_EQ(centres->size(), radii.size());
  int broken = 0;
  for (std::size_t a = 0; a < radii.size(); ++a) {
    if (!inside((*centres)[a], radii[a])) ++broken;
    for (const Disc& f : fixed)
      if (norm((*centres)[a] - f.centre) < radii[a] + f.radius) ++broken;
    for (std::size_t b = a + 1; b < radii.size(); ++b)
      if (norm((*centres)[a] - (*centres)[b]) < radii[a] + radii[b]) ++broken;
  }
  EXPECT_EQ(broken, 0);
}

// The lattice's density in open space is the analytic hexagonal one, 2/(√3 s²).
TEST(SimDensePlacement, HexLatticeDensityInTheBulk) {
  const double s = 0.5, side = 20.0;
  const Box box{{0.0, 0.0}, {side, side}};
  const auto inner = [&](Vec2 p, double) { return p.x >= 0.0 && p.x <= side && p.y >= 0.0 && p.y <= side; };
  const std::vector<Vec2> sites = hex_lattice_sites(box, s, 0.25, inner, {});
  const double expected = 2.0 / (std::sqrt(3.0) * s * s) * (side - 0.25) * (side - 0.25);
  EXPECT_NEAR(static_cast<double>(sites.size()), expected, 0.03 * expected);
  // Nearest neighbours exactly s apart.
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t b = 1; b < sites.size(); ++b) nearest = std::min(nearest, norm(sites[b] - sites[0]));
  EXPECT_NEAR(nearest, s, 1e-12);
}

}  // namespace
}  // namespace pedroute
