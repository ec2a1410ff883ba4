// geometry/: point membership, areas, segments, WKT, validity and the CAD clean-up against
// hand-computed shapes and brute force.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "geometry/cleanup.hpp"
#include "geometry/geometry.hpp"

namespace pedroute {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

bool same_ring(const Ring& a, const Ring& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](Vec2 p, Vec2 q) { return p.x == q.x && p.y == q.y; });
}

// A 10 m × 6 m room with a 2 m × 2 m hole at [4, 6] × [2, 4].
Polygon room_with_hole() {
  Polygon p = rect(0, 0, 10, 6);
  p.holes.push_back({{4, 2}, {4, 4}, {6, 4}, {6, 2}});
  return p;
}

TEST(Geometry, ContainsMatchesTheRectanglesWithAHole) {
  const Polygon p = room_with_hole();
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> ux(-1.0, 11.0), uy(-1.0, 7.0);
  for (int k = 0; k < 5000; ++k) {
    const Vec2 q{ux(gen), uy(gen)};
    const bool in_room = q.x > 0 && q.x < 10 && q.y > 0 && q.y < 6;
    const bool in_hole = q.x > 4 && q.x < 6 && q.y > 2 && q.y < 4;
    EXPECT_EQ(contains(p, q), in_room && !in_hole) << q.x << " " << q.y;
  }
  // Edges count as inside, the hole's edges too.
  EXPECT_TRUE(contains(p, {0.0, 3.0}));
  EXPECT_TRUE(contains(p, {10.0, 6.0}));
  EXPECT_TRUE(contains(p, {5.0, 2.0}));
  EXPECT_FALSE(contains(p, {5.0, 3.0}));
}

TEST(Geometry, AreaIsOuterMinusHolesInEitherOrientation) {
  EXPECT_DOUBLE_EQ(area_of(room_with_hole()), 60.0 - 4.0);
  Polygon clockwise = rect(0, 0, 3, 2);
  std::reverse(clockwise.outer.begin(), clockwise.outer.end());
  EXPECT_DOUBLE_EQ(area_of(clockwise), 6.0);
  // An L of two rectangles, 4 × 1 and 1 × 3.
  EXPECT_DOUBLE_EQ(area_of({{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}, {}}), 4.0 + 3.0);
}

TEST(Geometry, IsWalkableIsInsideWalkableAndOutsideObstacles) {
  Geometry g;
  g.walkable = {rect(0, 0, 10, 4)};
  g.obstacles = {rect(4, 1, 5, 3)};
  EXPECT_TRUE(is_walkable(g, {1, 1}));
  EXPECT_FALSE(is_walkable(g, {4.5, 2}));   // inside the obstacle
  EXPECT_TRUE(is_walkable(g, {4.0, 2}));    // on its boundary
  EXPECT_FALSE(is_walkable(g, {11, 2}));    // outside the walkable polygon
  const Box b = bounding_box(g);
  EXPECT_EQ(b.min.x, 0.0);
  EXPECT_EQ(b.max.x, 10.0);
  EXPECT_EQ(b.max.y, 4.0);
}

TEST(Geometry, ClosestPointMatchesDenseSampling) {
  std::mt19937_64 gen(9);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const Segment s{{u(gen), u(gen)}, {u(gen), u(gen)}};
    const Vec2 p{u(gen), u(gen)};
    double best = INFINITY;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) best = std::min(best, norm(s.a + (static_cast<double>(i) / n) * (s.b - s.a) - p));
    const double found = norm(closest_point(s, p) - p);
    EXPECT_LE(found, best + 1e-12);
    EXPECT_GE(found, best - norm(s.b - s.a) / n);
  }
}

TEST(Geometry, SegmentsIntersectCrossingTouchingParallel) {
  const Segment s{{0, 0}, {2, 0}};
  EXPECT_TRUE(segments_intersect({1, -1}, {1, 1}, s));    // crossing
  EXPECT_TRUE(segments_intersect({2, 0}, {3, 1}, s));     // touching at an end point
  EXPECT_TRUE(segments_intersect({1, 1}, {1, 0}, s));     // ending on it
  EXPECT_FALSE(segments_intersect({1, 0.1}, {1, 1}, s));  // stopping short
  EXPECT_FALSE(segments_intersect({3, -1}, {3, 1}, s));   // beyond its end
  EXPECT_FALSE(segments_intersect({0, 1}, {2, 1}, s));    // parallel
  EXPECT_TRUE(segments_intersect({1, 0}, {3, 0}, s));     // collinear, overlapping
  EXPECT_FALSE(segments_intersect({3, 0}, {4, 0}, s));    // collinear, apart
}

// The walls the model reads keep the walkable side on their right (the wall force's "seen from
// behind" rule relies on it), for walkable outer rings and obstacles alike.
TEST(WallSegments, KeepWalkableOnTheRight) {
  Geometry g;
  g.walkable = {rect(0, 0, 10, 10), rect(10, 4, 14, 6)};
  g.obstacles = {rect(5, 0, 5.3, 4.5), rect(2, 6, 3, 7)};
  const auto walls = wall_segments(g);
  ASSERT_GT(walls.size(), 12u);
  for (const Segment& s : walls) {
    const Vec2 m = 0.5 * (s.a + s.b), d = (1.0 / norm(s.b - s.a)) * (s.b - s.a);
    const Vec2 right{d.y, -d.x};
    EXPECT_TRUE(is_walkable(g, m + 1e-3 * right));
    EXPECT_FALSE(is_walkable(g, m - 1e-3 * right));
  }
}

// The walkable region unites the obstacles before it cuts them out (near-linear in their number).
// Overlapping obstacles, obstacles sharing an edge and one reaching out of the hall must still give
// the exact region: a 10 m × 10 m hall minus [2,4]² ∪ [3,5]² (7 m²), [6,7]×[2,4] ∪ [7,8]×[2,4] (4 m²,
// no wall along their shared edge) and the 1 m² of [9,11]² inside the hall = 88 m², bounded by
// 40 m (the outer ring, its corner notched) + 12 m + 8 m of wall.
TEST(WallSegments, ObstaclesThatOverlapOrTouchCutOneHoleEach) {
  Geometry g;
  g.walkable = {rect(0, 0, 10, 10)};
  g.obstacles = {rect(2, 2, 4, 4), rect(6, 2, 7, 4), rect(3, 3, 5, 5), rect(7, 2, 8, 4), rect(9, 9, 11, 11)};
  const std::vector<Segment> walls = wall_segments(g);
  double twice_area = 0.0, length = 0.0;
  for (const Segment& w : walls) {
    twice_area += cross(w.a, w.b);
    length += norm(w.b - w.a);
    // Nothing runs along x = 7 between y = 2 and 4 (the shared edge of the two touching blocks).
    EXPECT_FALSE(w.a.x == 7.0 && w.b.x == 7.0 && std::min(w.a.y, w.b.y) >= 2.0 && std::max(w.a.y, w.b.y) <= 4.0);
  }
  EXPECT_NEAR(std::abs(0.5 * twice_area), 88.0, 1e-9);
  EXPECT_NEAR(length, 60.0, 1e-9);
}

TEST(Geometry, WktRoundTripsAndRejectsGarbage) {
  const Polygon p = room_with_hole();
  const Polygon back = polygon_from_wkt(to_wkt(p));
  EXPECT_DOUBLE_EQ(area_of(back), area_of(p));
  ASSERT_EQ(back.holes.size(), 1u);
  for (const Vec2 q : {Vec2{1, 1}, Vec2{5, 3}, Vec2{9.5, 5.5}, Vec2{4, 3}}) EXPECT_EQ(contains(back, q), contains(p, q));
  EXPECT_THROW(polygon_from_wkt("POLYGON((0 0, 1"), std::invalid_argument);
}

TEST(Geometry, PolygonProblemNamesBowTiesAndTooFewPoints) {
  EXPECT_EQ(polygon_problem(rect(0, 0, 1, 1)), "");
  EXPECT_EQ(polygon_problem(room_with_hole()), "");
  EXPECT_NE(polygon_problem({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}}), "");  // self-intersecting
  EXPECT_NE(polygon_problem({{{0, 0}, {1, 0}}, {}}), "");
}

// A hole reaching far beyond its outer ring (found by the run fuzzer: Boost's integer rescaling, set
// by the outer ring's box, overflowed) is named before Boost sees it; one inside stays valid.
TEST(Geometry, PolygonProblemNamesAHoleOutsideTheOuterRing) {
  const Polygon far{{{0, 0}, {30, 0}, {30, 10}, {0, 3}}, {{{14, 4}, {16, -1e7}, {16, 10}, {14, 6}}}};
  EXPECT_EQ(polygon_problem(far), "the hole point (16, -10000000) lies outside the outer ring");
  const Polygon near{{{0, 0}, {30, 0}, {30, 10}, {0, 10}}, {{{14, 4}, {16, 4}, {16, 6}, {14, 6}}}};
  EXPECT_EQ(polygon_problem(near), "");
}

TEST(GeometryCleanup, RedundantPointsGoWithinTheToleranceOnly) {
  const double tol = kGeometryTolerance_m;
  // A square with a repeated corner, a point on an edge and a spike lower than the tolerance.
  const Ring noisy{{0, 0}, {0.5 * tol, 0}, {2, 0}, {4, 0.5 * tol}, {6, 0}, {6, 6}, {0, 6}, {0, 0.3 * tol}};
  const Ring clean = without_redundant_points(noisy);
  ASSERT_EQ(clean.size(), 4u);
  EXPECT_TRUE(same_ring(without_redundant_points(clean), clean));  // idempotent
  // A real corner 10 tolerances deep is kept.
  EXPECT_EQ(without_redundant_points({{0, 0}, {3, 10 * tol}, {6, 0}, {6, 6}, {0, 6}}).size(), 5u);
}

TEST(GeometryCleanup, MeanWidthTellsSliversFromStrips) {
  // 2·area/perimeter: a 10 m × w strip has width ≈ w; a 2 m square 1 m.
  EXPECT_NEAR(mean_width(rect(0, 0, 10, 0.2)), 2.0 * 2.0 / 20.4, 1e-12);
  EXPECT_NEAR(mean_width(rect(0, 0, 2, 2)), 1.0, 1e-12);
  EXPECT_LT(mean_width(rect(0, 0, 10, 0.5 * kGeometryTolerance_m)), kGeometryTolerance_m);
}

TEST(GeometryCleanup, SnappedMovesNearVerticesExactlyOntoEarlierPolygons) {
  const double tol = kGeometryTolerance_m;
  const Polygon a = rect(0, 0, 4, 4);
  // b shares a's right edge up to rounding: its left corners lie 0.3·tol off a's corner and edge.
  const Polygon b{{{4 + 0.3 * tol, 0.2 * tol}, {8, 0}, {8, 4}, {4 - 0.3 * tol, 2}}, {}};
  const std::vector<Polygon> s = snapped({a, b});
  EXPECT_EQ(s[1].outer[0].x, 4.0);
  EXPECT_EQ(s[1].outer[0].y, 0.0);  // onto a's vertex
  EXPECT_DOUBLE_EQ(s[1].outer[3].x, 4.0);  // onto a's edge
  EXPECT_EQ(s[1].outer[1].x, 8.0);  // far vertices stay
  // The first polygon is the reference: its corners stay, and the point snapped onto its edge (a
  // T-junction) is put into that edge, bit for bit the same in both polygons.
  ASSERT_EQ(s[0].outer.size(), a.outer.size() + 1);
  int shared = 0;
  for (const Vec2& p : s[0].outer) shared += (p.x == s[1].outer[3].x && p.y == s[1].outer[3].y);
  EXPECT_EQ(shared, 1);
  for (const Vec2& corner : a.outer)
    EXPECT_TRUE(std::any_of(s[0].outer.begin(), s[0].outer.end(), [&](Vec2 p) { return p.x == corner.x && p.y == corner.y; }));
  // Farther than the tolerance: untouched.
  const Polygon c{{{4 + 2 * tol, 1}, {8, 1}, {8, 3}}, {}};
  EXPECT_TRUE(same_ring(snapped({a, c})[1].outer, c.outer));
}

// snapped skips the earlier polygons whose box (grown by the tolerance) a vertex is outside of, so
// that a plan of thousands of pillars does not compare every vertex with every vertex. The skip
// must keep every match: a vertex just outside a polygon's box, within the tolerance of its corner
// or edge, still snaps; the first match in polygon order still wins over a later one.
TEST(GeometryCleanup, SnappedFindsMatchesJustOutsideAPolygonsBox) {
  const double tol = kGeometryTolerance_m;
  const Polygon far = rect(100, 100, 101, 101);  // first, nowhere near: skipped by its box
  const Polygon a = rect(0, 0, 4, 4);
  // Outside a's box by 0.6·tol diagonally off its corner (distance 0.85·tol): onto the corner.
  // Outside by 0.5·tol beside its right edge: onto the edge.
  const Polygon b{{{4 + 0.6 * tol, -0.6 * tol}, {8, 0}, {8, 4}, {4 + 0.5 * tol, 2}}, {}};
  // A later polygon d with a vertex at b's far corner: matches b (order 2), not a later one.
  const Polygon d{{{8 + 0.2 * tol, 4}, {12, 4}, {12, 8}}, {}};
  const Polygon e{{{8 + 0.4 * tol, 4 + 0.1 * tol}, {12, 9}, {13, 9}}, {}};
  const std::vector<Polygon> s = snapped({far, a, b, d, e});
  EXPECT_EQ(s[2].outer[0].x, 4.0);
  EXPECT_EQ(s[2].outer[0].y, 0.0);
  EXPECT_EQ(s[2].outer[3].x, 4.0);
  EXPECT_EQ(s[2].outer[3].y, 2.0);
  ASSERT_EQ(s[1].outer.size(), a.outer.size() + 1);  // the T-junction is put into a's edge
  EXPECT_EQ(s[3].outer[0].x, 8.0);
  EXPECT_EQ(s[3].outer[0].y, 4.0);
  EXPECT_EQ(s[4].outer[0].x, 8.0);  // b's corner, which comes before d's (now the same point)
  EXPECT_EQ(s[4].outer[0].y, 4.0);
  EXPECT_TRUE(same_ring(s[0].outer, far.outer));
}

}  // namespace
}  // namespace pedroute
