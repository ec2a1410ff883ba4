// The static field's wall penalty (spec §2) and its narrow-passage rule (docs/simulation.md, "The
// wall penalty in narrow passages"): against the linear profile the spec defines, the exact half-width of straight corridors,
// and the eikonal equation's refraction (a ray in a laterally varying F bends towards the fast lane,
// so a penalty across a whole passage steers everyone onto its centre line).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../support/sim_test_scenarios.hpp"
#include "../support/transform.hpp"
#include "field/distance_field.hpp"
#include "field/grid.hpp"
#include "geometry/geometry.hpp"

namespace pedroute {
namespace {

constexpr double kH = 0.05;
using test::rect;

// Room 6 × 6 m → corridor 8 m long, `width` wide, centred at y = 3 → room 6 × 6 m.
Geometry room_corridor_room(double width) {
  Geometry g;
  g.walkable = {rect(0, 0, 6, 6), rect(5.9, 3 - 0.5 * width, 14.1, 3 + 0.5 * width), rect(14, 0, 20, 6)};
  return g;
}

// Two rooms 6 × 6 m separated by a wall 0.3 m thick with a door of `width` centred at y = 3.
Geometry door_in_thin_wall(double width) {
  Geometry g;
  g.walkable = {rect(0, 0, 12.3, 6)};
  g.obstacles = {rect(6, 0, 6.3, 3 - 0.5 * width), rect(6, 3 + 0.5 * width, 6.3, 6)};
  return g;
}

struct Fields {
  Grid grid;
  std::vector<double> distance, clearance, speed, old_speed;
};

Fields fields(const Geometry& g) {
  Fields f;
  f.grid = rasterise(g, kH);
  const std::vector<Segment> walls = wall_segments(g);
  f.distance = wall_distance(f.grid, walls, 1.0);
  f.clearance = passage_clearance(f.grid, walls, f.distance);
  f.speed = wall_penalty_speed(f.grid, walls, WallPenalty{});
  f.old_speed = wall_penalty_speed(f.grid, walls, WallPenalty{0.5, 0.5, true});
  return f;
}

int cell_at(const Grid& grid, Vec2 p) {
  return grid.spec.index(static_cast<int>((p.x - grid.spec.x0) / grid.spec.h),
                         static_cast<int>((p.y - grid.spec.y0) / grid.spec.h));
}

// Inside a straight corridor the clearance is its half-width (to a cell), whatever the offset.
TEST(WallPenalty, ClearanceInsideACorridorIsItsHalfWidth) {
  for (double width : {0.8, 1.0, 1.5}) {
    const Fields f = fields(room_corridor_room(width));
    for (double x : {8.0, 10.0, 12.0})
      for (double dy : {-0.3, -0.1, 0.0, 0.2}) {
        if (std::abs(dy) > 0.5 * width - kH) continue;
        const int c = cell_at(f.grid, {x, 3.0 + dy});
        EXPECT_NEAR(f.clearance[c], 0.5 * width, kH) << "width " << width << " at " << x << ", " << dy;
      }
  }
}

// From a room, and from a door in a wall thinner than the door is wide, the ascent leaves into the
// open: the clearance is the distance's cap.
TEST(WallPenalty, RoomsAndDoorsInThinWallsAreOpen) {
  const Fields corridor = fields(room_corridor_room(1.0));
  EXPECT_DOUBLE_EQ(corridor.clearance[cell_at(corridor.grid, {1.0, 1.0})], 1.0);
  EXPECT_DOUBLE_EQ(corridor.clearance[cell_at(corridor.grid, {5.9, 0.1})], 1.0);  // beside the corridor's mouth
  const Fields door = fields(door_in_thin_wall(1.0));
  for (double dy : {-0.4, 0.0, 0.3}) EXPECT_DOUBLE_EQ(door.clearance[cell_at(door.grid, {6.15, 3.0 + dy})], 1.0);
}

// Strength clamp((c − δ)/δ, 0, 1): none in a 1 m corridor, half in a 1.5 m one (F at the wall
// 1 − 0.5·0.5), full in rooms and doors in thin walls, where F is the spec's linear profile.
TEST(WallPenalty, StrengthFollowsThePassageWidth) {
  const Fields narrow = fields(room_corridor_room(1.0));
  for (double dy : {-0.45, -0.2, 0.0, 0.45}) EXPECT_DOUBLE_EQ(narrow.speed[cell_at(narrow.grid, {10.0, 3.0 + dy})], 1.0);
  const Fields mid = fields(room_corridor_room(1.5));
  const int at_wall = cell_at(mid.grid, {10.0, 3.0 - 0.75 + 0.5 * kH});  // centre 0.025 m from the wall
  // The clearance is the half-width to a cell, so the strength to kH/δ.
  EXPECT_NEAR(mid.speed[at_wall], 1.0 - 0.5 * 0.5 * (1.0 - 0.025 / 0.5), (kH / 0.5) * 0.5 * (1.0 - 0.025 / 0.5));
  const Fields door = fields(door_in_thin_wall(1.0));
  for (const Fields* f : {&narrow, &mid, &door})
    for (int idx = 0; idx < f->grid.spec.size(); ++idx) {
      if (!f->grid.walkable[idx]) continue;
      const double own = 0.5 + 0.5 * std::min(f->distance[idx] / 0.5, 1.0);  // the spec's profile
      EXPECT_DOUBLE_EQ(f->old_speed[idx], own);
      ASSERT_GE(f->speed[idx], own - 1e-12);  // the rule only ever weakens the penalty
      ASSERT_LE(f->speed[idx], 1.0);
      if (f->clearance[idx] >= 1.0) {
        ASSERT_DOUBLE_EQ(f->speed[idx], own);
      }
    }
  for (double dy : {-0.45, 0.0, 0.45})
    EXPECT_DOUBLE_EQ(door.speed[cell_at(door.grid, {6.15, 3.0 + dy})],
                     door.old_speed[cell_at(door.grid, {6.15, 3.0 + dy})]);
}

// The reason for the rule. With the penalty across a whole 1 m corridor, the eikonal equation's
// rays bend towards its centre line (Snell: cos θ / F is constant along a ray): someone walking
// 0.25 m from the wall is sent obliquely inwards and two files merge into one. Without it the
// direction in the corridor's body is along the axis, but for the slight pull of the far mouth's
// penalty (a door in a thin wall keeps it), which grows within ~3 m of the mouth.
TEST(WallPenalty, NoLateralSteeringInsideANarrowCorridor) {
  const Geometry g = room_corridor_room(1.0);
  const Fields f = fields(g);
  const Polygon target = rect(19.5, 0, 20, 6);
  FastMarchingOptions with_rule, without_rule;
  with_rule.speed = f.speed;
  without_rule.speed = f.old_speed;
  const DistanceField a = distance_to(f.grid, target, with_rule), b = distance_to(f.grid, target, without_rule);
  for (double x : {7.5, 8.5, 9.5, 10.5}) {
    const Vec2 p{x, 3.0 - 0.25};  // where the right-hand file of two would walk
    EXPECT_LT(std::abs(a.direction(p).y), 0.1) << x;
    EXPECT_GT(b.direction(p).y, 0.5) << x;  // the old field: inwards, about 40° off the axis
  }
}


// The same passages drawn at an angle to the grid. Cells along a slanted crest no longer have exactly
// equal distances, so the crest is followed with exact distances along the passage's axis: a door
// in a thin wall stays open and a corridor keeps its half-width, whatever the angle.
// The rotation by `deg` about `o`.
test_support::RigidMotion turn(double deg, Vec2 o) { return {deg, o - test_support::RigidMotion{deg}(o)}; }

Polygon moved(Polygon p, const test_support::RigidMotion& m) {
  test_support::move_polygon(p, m);
  return p;
}

TEST(WallPenalty, SlantedDoorInAThinWallIsOpen) {
  const Vec2 o{6.15, 3.0};
  for (double deg : {10.0, 20.0, 30.0, 45.0})
    for (double h : {0.05, 0.15}) {
      const test_support::RigidMotion m = turn(deg, o);
      Geometry g;  // door_in_thin_wall(1.0), in a larger room so that the rotated walls stay inside
      g.walkable = {moved(rect(-2, -4, 14, 10), m)};
      g.obstacles = {moved(rect(6, -4, 6.3, 2.5), m), moved(rect(6, 3.5, 6.3, 10), m)};
      const Grid grid = rasterise(g, h);
      const std::vector<Segment> walls = wall_segments(g);
      const std::vector<double> clearance = passage_clearance(grid, walls, wall_distance(grid, walls, 1.0));
      int checked = 0;
      for (double u = -0.15; u <= 0.15; u += 0.03)  // through the wall's thickness
        for (double v = -0.45; v <= 0.45; v += 0.05) {
          const int c = cell_at(grid, m(Vec2{o.x + u, o.y + v}));
          if (!grid.walkable[c]) continue;
          ++checked;
          ASSERT_DOUBLE_EQ(clearance[c], 1.0) << deg << " deg, h " << h << " at " << u << ", " << v;
        }
      EXPECT_GT(checked, 100);
    }
}

TEST(WallPenalty, SlantedCorridorKeepsItsHalfWidth) {
  const Vec2 o{10.0, 3.0};
  for (double deg : {10.0, 20.0, 30.0, 45.0})
    for (double h : {0.05, 0.15}) {
      const test_support::RigidMotion m = turn(deg, o);
      Geometry g;
      for (const Polygon& p : room_corridor_room(1.0).walkable) g.walkable.push_back(moved(p, m));
      const Grid grid = rasterise(g, h);
      const std::vector<Segment> walls = wall_segments(g);
      const std::vector<double> clearance = passage_clearance(grid, walls, wall_distance(grid, walls, 1.0));
      for (double x : {8.0, 10.0, 12.0})
        for (double dy : {-0.3, 0.0, 0.3}) {
          const int c = cell_at(grid, m(Vec2{x, 3.0 + dy}));
          ASSERT_TRUE(grid.walkable[c]);
          EXPECT_NEAR(clearance[c], 0.5, h) << deg << " deg, h " << h << " at " << x << ", " << dy;
        }
    }
}

// The wall distance looks segments up in a wall index (geometry/wall_index.hpp) instead of testing
// all of them; it must give exactly the minimum over all segments. A hall with a scatter of slanted
// pillars (octagons at odd angles, so segments of every direction cross bucket borders) against the
// brute-force minimum, to the last bit, for a cap below and above the bucket-size rounding.
TEST(WallPenalty, WallDistanceIsTheMinimumOverAllSegments) {
  Geometry g;
  g.walkable = {rect(0, 0, 23.7, 17.3)};
  for (int k = 0; k < 40; ++k) {
    const Vec2 c{1.5 + std::fmod(k * 5.37, 21.0), 1.5 + std::fmod(k * 3.11, 14.5)};
    const double r = 0.2 + 0.05 * (k % 5), turn = 0.3 * k;
    Polygon pillar;
    for (int v = 0; v < 8; ++v)
      pillar.outer.push_back({c.x + r * std::cos(turn + v * 0.7853981633974483), c.y + r * std::sin(turn + v * 0.7853981633974483)});
    g.obstacles.push_back(pillar);
  }
  const Grid grid = rasterise(g, 0.1);
  const std::vector<Segment> walls = wall_segments(g);
  ASSERT_GT(walls.size(), 300u);
  for (double cap : {0.5, 1.0, 2.35}) {
    const std::vector<double> d = wall_distance(grid, walls, cap);
    int compared = 0, capped = 0;
    for (int idx = 0; idx < grid.spec.size(); ++idx) {
      if (!grid.walkable[idx]) continue;
      const Vec2 c = grid.spec.centre(idx);
      double ref = cap;
      for (const Segment& w : walls) ref = std::min(ref, norm(closest_point(w, c) - c));
      ASSERT_EQ(d[idx], ref) << "cell " << idx << ", cap " << cap;
      ++compared, capped += ref == cap;
    }
    EXPECT_GT(compared, 30000);
    EXPECT_GT(capped, 0);              // some cells are farther than the cap ...
    EXPECT_LT(capped, compared);       // ... and most are not
  }
}

}  // namespace
}  // namespace pedroute
