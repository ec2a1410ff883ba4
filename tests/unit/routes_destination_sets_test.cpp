// Route alternatives over destination sets: a route is a topologically distinct way to one exit of
// the set (seed §2: the alternatives are the ways round the obstacles). In a room with k exits and
// nothing in the way there are exactly k, none through an intermediate area; an obstacle in front of
// one exit adds the way round its other side; two routes to the same exit always enclose an obstacle;
// an exit reached only through another exit of the set is no route of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include "routes/route_generator.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_routes.hpp"

namespace pedroute {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

struct Exit {
  std::string name;
  Polygon area;
};

Geometry room(double lx, double ly, Polygon origin, std::vector<Exit> exits, std::vector<Polygon> obstacles = {}) {
  Geometry g;
  g.walkable.push_back(rect(0, 0, lx, ly));
  g.obstacles = std::move(obstacles);
  g.areas.push_back({"room", AreaKind::Origin, std::move(origin)});
  for (Exit& e : exits) g.areas.push_back({e.name, AreaKind::Destination, std::move(e.area)});
  return g;
}

// Exits 1.2 m wide and 0.5 m deep on the middle of each wall of an lx × ly room.
std::vector<Exit> wall_middle_exits(double lx, double ly) {
  const double cx = lx / 2, cy = ly / 2;
  return {{"west", rect(0, cy - 0.6, 0.5, cy + 0.6)},
          {"east", rect(lx - 0.5, cy - 0.6, lx, cy + 0.6)},
          {"north", rect(cx - 0.6, ly - 0.5, cx + 0.6, ly)},
          {"south", rect(cx - 0.6, 0, cx + 0.6, 0.5)}};
}

std::vector<std::string> names(const std::vector<Exit>& exits) {
  std::vector<std::string> out;
  for (const Exit& e : exits) out.push_back(e.name);
  return out;
}

RouteSet set_routes(const Geometry& g, const std::vector<std::string>& set, double band_width = 2.0) {
  RouteGeneratorSettings s;
  s.band_width_m = band_width;
  const Grid grid = rasterise(g, 0.15);
  RouteGeneratorOptions options;
  options.pairs = {{"room", set}};
  const std::vector<double> speed = wall_penalty_speed(grid, wall_segments(g), WallPenalty{});
  options.speed = speed;
  return generate_routes(g, grid, s, options);
}

std::map<std::string, int> routes_per_exit(const RouteSet& r) {
  std::map<std::string, int> count;
  for (const Route& route : r.routes) ++count[route.destination];
  return count;
}

void expect_one_direct_route_per_exit(const Geometry& g, const std::vector<std::string>& set) {
  const RouteSet r = set_routes(g, set);
  EXPECT_EQ(r.routes.size(), set.size());
  EXPECT_TRUE(r.areas.empty()) << r.areas.size() << " intermediate areas in an open room";
  for (const std::string& exit : set) EXPECT_EQ(routes_per_exit(r)[exit], 1) << exit;
  for (const Route& route : r.routes) EXPECT_EQ(route.areas, std::vector<std::string>{route.destination});
}

TEST(RoutesDestinationSet, EmptySquareRoomHasOneRoutePerExit) {
  const std::vector<Exit> exits = wall_middle_exits(20, 20);
  expect_one_direct_route_per_exit(room(20, 20, rect(6, 6, 14, 14), exits), names(exits));
}

TEST(RoutesDestinationSet, OneRoutePerExitWhateverTheOriginAndTheRoom) {
  for (const auto& [lx, ly, origin] : {std::tuple{20.0, 20.0, rect(1, 1, 19, 19)}, std::tuple{20.0, 20.0, rect(2, 3, 8, 9)},
                                       std::tuple{30.0, 20.0, rect(11, 6, 19, 14)}, std::tuple{30.0, 20.0, rect(2, 2, 10, 8)},
                                       std::tuple{12.0, 40.0, rect(1, 30, 11, 38)}}) {
    SCOPED_TRACE(::testing::Message() << lx << " x " << ly);
    const std::vector<Exit> exits = wall_middle_exits(lx, ly);
    expect_one_direct_route_per_exit(room(lx, ly, origin, exits), names(exits));
  }
}

// Six exits (two on each long wall, one on each short wall) and a subset of three.
TEST(RoutesDestinationSet, SixExitsAndASubsetOfThem) {
  const std::vector<Exit> exits = {{"w", rect(0, 9, 0.5, 11)},        {"e", rect(39.5, 9, 40, 11)},
                                   {"n1", rect(9, 19.5, 11, 20)},     {"n2", rect(29, 19.5, 31, 20)},
                                   {"s1", rect(9, 0, 11, 0.5)},       {"s2", rect(29, 0, 31, 0.5)}};
  const Geometry g = room(40, 20, rect(14, 6, 26, 14), exits);
  expect_one_direct_route_per_exit(g, names(exits));
  expect_one_direct_route_per_exit(g, {"w", "n2", "s1"});
}

// The same room turned by 30°: the grid's axes do not make or hide a way.
TEST(RoutesDestinationSet, RotatedRoomHasOneRoutePerExit) {
  const double a = std::numbers::pi / 6, c = std::cos(a), s = std::sin(a);
  auto turn = [&](Polygon p) {
    for (Vec2& v : p.outer) v = {c * v.x - s * v.y + 12.0, s * v.x + c * v.y};
    return p;
  };
  std::vector<Exit> exits = wall_middle_exits(20, 20);
  for (Exit& e : exits) e.area = turn(e.area);
  Geometry g = room(20, 20, turn(rect(6, 6, 14, 14)), exits);
  g.walkable = {turn(rect(0, 0, 20, 20))};
  expect_one_direct_route_per_exit(g, names(exits));
}

// Whether the closed loop "path a, then path b backwards" encloses a point of an obstacle: two
// routes that do are different ways round it; two that do not differ only in open space.
bool enclose_an_obstacle(const Geometry& g, const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Polygon loop;
  loop.outer = a;
  loop.outer.insert(loop.outer.end(), b.rbegin(), b.rend());
  for (const Polygon& o : g.obstacles) {
    Vec2 centre{};
    for (Vec2 v : o.outer) centre = centre + v;
    if (contains(loop, (1.0 / static_cast<double>(o.outer.size())) * centre)) return true;
  }
  return false;
}

// Two routes to one exit, walked as the simulation walks them (walked_fields), enclose an obstacle.
void expect_routes_to_one_exit_go_round_obstacles(const Geometry& g, const Grid& grid, const RouteSet& r) {
  const std::vector<DistanceField> walked = walked_fields(r, grid);
  for (std::size_t i = 0; i < r.routes.size(); ++i)
    for (std::size_t j = i + 1; j < r.routes.size(); ++j) {
      const Route &a = r.routes[i], &b = r.routes[j];
      if (a.origin != b.origin || a.destination != b.destination) continue;
      const Vec2 start = origin_start(g, grid, *g.find_area(a.origin));
      EXPECT_TRUE(enclose_an_obstacle(g, walk_route(r, walked, a, start), walk_route(r, walked, b, start)))
          << a.name << " and " << b.name << " to " << a.destination;
    }
}

// A 1 m × 4 m pillar 2 m in front of the east exit: two ways to it (north and south of the
// pillar), one to each other exit.
TEST(RoutesDestinationSet, PillarInFrontOfOneExitAddsTheWayRoundIt) {
  const std::vector<Exit> exits = wall_middle_exits(20, 20);
  const Geometry g = room(20, 20, rect(6, 6, 14, 14), exits, {rect(17, 8, 18, 12)});
  const RouteSet r = set_routes(g, names(exits));
  std::map<std::string, int> per_exit = routes_per_exit(r);
  EXPECT_EQ(per_exit["east"], 2);
  for (const char* exit : {"west", "north", "south"}) EXPECT_EQ(per_exit[exit], 1) << exit;
  expect_routes_to_one_exit_go_round_obstacles(g, rasterise(g, 0.15), r);
}

// A corridor whose far exit lies behind a near one spanning the corridor: whoever walks to the far
// exit arrives at the near one (entering any exit of the set is the arrival), so there is one route.
TEST(RoutesDestinationSet, ExitBehindAnotherExitIsNoRouteOfItsOwn) {
  Geometry g = room(30, 4, rect(0, 0, 4, 4), {{"near", rect(14, 0, 15, 4)}, {"far", rect(29, 0, 30, 4)}});
  const RouteSet r = set_routes(g, {"near", "far"});
  ASSERT_EQ(r.routes.size(), 1u);
  EXPECT_EQ(r.routes[0].destination, "near");
}

std::filesystem::path source(const char* path) { return std::filesystem::path(PEDROUTE_SOURCE_DIR) / path; }

// The shipped cases with destination sets: every exit of a set is reached by a route, the open hall
// has one route per exit, and the station's two routes to a platform go round its block on either side.
TEST(RoutesDestinationSet, ShippedCases) {
  for (const char* file : {"cases/hall-four-exits/scenario.json", "cases/station-concourse/scenario.json"}) {
    SCOPED_TRACE(file);
    const Scenario sc = load_scenario(source(file));
    const GeneratedRoutes generated = with_generated_routes(sc, sc.routes, false);
    for (const DemandGroup& d : sc.demand)
      for (const std::string& exit : d.destinations)
        EXPECT_TRUE(std::any_of(generated.routes.routes.begin(), generated.routes.routes.end(),
                                [&](const Route& r) { return r.origin == d.origin && r.destination == exit; }))
            << d.origin << " -> " << exit;
    expect_routes_to_one_exit_go_round_obstacles(sc.geometry, generated.grid, generated.routes);
  }
  const Scenario hall = load_scenario(source("cases/hall-four-exits/scenario.json"));
  EXPECT_EQ(with_generated_routes(hall, hall.routes, false).routes.routes.size(), 4u);
}

}  // namespace
}  // namespace pedroute
