// Route alternatives (seed §2, spec §5): the number of routes the generator finds on geometries whose
// alternatives are obvious by construction, its invariance to where the destination's edge falls on
// the slice lattice, and the invariants of the intermediate areas (iso-line upstream edges, inside
// the walkable region, consecutive along the flow).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include "../support/paths.hpp"

#include "scenario/scenario.hpp"
#include "scenario/scenario_routes.hpp"
#include "routes/route_generator.hpp"
#include "roca2014/case_study.hpp"

namespace pedroute {
namespace {

using test_support::run_cli;

using test_support::heading_change_deg;
using test_support::max_deviation;

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

Geometry corridor(double w, double h, std::vector<Polygon> obstacles, Polygon origin, Polygon destination) {
  Geometry g;
  g.walkable.push_back(rect(0, 0, w, h));
  g.obstacles = std::move(obstacles);
  g.areas.push_back({"origin", AreaKind::Origin, std::move(origin)});
  g.areas.push_back({"destination", AreaKind::Destination, std::move(destination)});
  return g;
}

// A wall across x = x_c (0.3 m thick, spanning y = 0..height) with doors [centre ± width/2].
void add_wall(Geometry& g, double x_c, double height, std::vector<double> door_centres, double width) {
  std::sort(door_centres.begin(), door_centres.end());
  double y = 0.0;
  for (double c : door_centres) {
    g.obstacles.push_back(rect(x_c - 0.15, y, x_c + 0.15, c - width / 2));
    y = c + width / 2;
  }
  g.obstacles.push_back(rect(x_c - 0.15, y, x_c + 0.15, height));
}

// case-study.md: the reconstructed maze (the study's own generator), destination edge shifted right by `shift`.
Geometry case_study(double w_s, double w_d, double shift) {
  Geometry g = case_study_scenario({w_s, w_d}).geometry;
  for (Area& a : g.areas)
    if (a.kind == AreaKind::Destination) a.polygon = rect(54 + shift, 0, 56, 16);
  return g;
}

// Distance maps with F = 1, or with the wall penalty the simulation walks by (spec §2).
RouteSet routes_for(const Geometry& g, bool wall_penalty, double band_width = 2.0, double h = 0.15) {
  RouteGeneratorSettings s;
  s.band_width_m = band_width;
  s.slice_m = 0.25;
  const Grid grid = rasterise(g, h);
  std::vector<double> speed;
  RouteGeneratorOptions options;
  if (wall_penalty) {
    const std::vector<Segment> walls = wall_segments(g);
    speed = wall_penalty_speed(grid, walls, WallPenalty{});
    options.speed = speed;
  }
  return generate_routes(g, grid, s, options);
}

// Parameter: with the wall penalty.
class Routes : public ::testing::TestWithParam<bool> {};

TEST_P(Routes, OpenCorridorHasOneRoute) {
  const RouteSet r = routes_for(corridor(20, 4, {}, rect(0, 0, 2, 4), rect(18, 0, 20, 4)), GetParam());
  ASSERT_EQ(r.routes.size(), 1u);
  EXPECT_TRUE(r.areas.empty());
  EXPECT_EQ(r.routes[0].areas, std::vector<std::string>{"destination"});
  // Mean distance from origin cells (x ≈ 0..2) to the destination edge x = 18: 17 m (F = 1); the
  // wall penalty only lengthens it.
  if (GetParam()) {
    EXPECT_GT(r.routes[0].length_m, 17.0);
  } else {
    EXPECT_NEAR(r.routes[0].length_m, 17.0, 0.1);
  }
}

TEST_P(Routes, LCornerHasOneRoute) {
  Geometry g;
  g.walkable.push_back({{{0, 0}, {12, 0}, {12, 12}, {8, 12}, {8, 4}, {0, 4}}, {}});
  g.areas.push_back({"origin", AreaKind::Origin, rect(0, 0, 2, 4)});
  g.areas.push_back({"destination", AreaKind::Destination, rect(8, 10, 12, 12)});
  EXPECT_EQ(routes_for(g, GetParam()).routes.size(), 1u);
}

TEST_P(Routes, SeedFigure1ObstacleHasTwoRoutes) {
  const Geometry g = corridor(20, 8, {rect(8, 2.5, 12, 6)}, rect(0, 0, 2, 8), rect(18, 0, 20, 8));
  const RouteSet r = routes_for(g, GetParam());
  ASSERT_EQ(r.routes.size(), 2u);
  EXPECT_LE(r.routes[0].length_m, r.routes[1].length_m);
}

TEST_P(Routes, SmallPillarIsNoAlternativeAtTwoMetresButIsAtThirtyCentimetres) {
  const Geometry g = corridor(20, 6, {rect(9.75, 2.75, 10.25, 3.25)}, rect(0, 0, 2, 6), rect(18, 0, 20, 6));
  EXPECT_EQ(routes_for(g, GetParam(), 2.0).routes.size(), 1u);
  EXPECT_EQ(routes_for(g, GetParam(), 0.3).routes.size(), 2u);
}

TEST_P(Routes, LargePillarHasTwoRoutes) {
  const Geometry g = corridor(20, 6, {rect(8.5, 1.5, 11.5, 4.5)}, rect(0, 0, 2, 6), rect(18, 0, 20, 6));
  EXPECT_EQ(routes_for(g, GetParam()).routes.size(), 2u);
}

TEST_P(Routes, DeadEndAlcoveIsNoAlternative) {
  Geometry g;
  g.walkable.push_back({{{0, 0}, {20, 0}, {20, 3}, {10, 3}, {10, 6}, {8, 6}, {8, 3}, {0, 3}}, {}});
  g.areas.push_back({"origin", AreaKind::Origin, rect(0, 0, 2, 3)});
  g.areas.push_back({"destination", AreaKind::Destination, rect(18, 0, 20, 3)});
  EXPECT_EQ(routes_for(g, GetParam()).routes.size(), 1u);
}

TEST_P(Routes, TwoDoorsWithPierHaveTwoRoutesForEveryShift) {
  for (double shift : {0.0, 0.25, 0.5, 0.75}) {
    Geometry g = corridor(20, 10, {}, rect(0, 0, 2, 10), rect(18 + shift, 0, 20, 10));
    add_wall(g, 10, 10, {2.5, 7.5}, 1.0);  // doors [2,3] and [7,8]: a 4 m pier between them
    EXPECT_EQ(routes_for(g, GetParam()).routes.size(), 2u) << "shift " << shift;
  }
}

INSTANTIATE_TEST_SUITE_P(Fields, Routes, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "WallPenalty" : "Geodesic"; });

struct CaseStudyParam {
  double w_s, w_d;
  bool wall_penalty;
};

class CaseStudyRoutes : public ::testing::TestWithParam<CaseStudyParam> {};

// case-study.md: exactly four routes; by length via (y=5, y=4), (14, 12), (5, 12), (14, 4).
TEST_P(CaseStudyRoutes, FourRoutesInTheOrderOfTheReconstruction) {
  const auto [w_s, w_d, wall_penalty] = GetParam();
  for (double shift : {0.0, 0.25, 0.5, 0.75}) {
    const Geometry g = case_study(w_s, w_d, shift);
    const RouteSet r = routes_for(g, wall_penalty);
    ASSERT_EQ(r.routes.size(), 4u) << "shift " << shift;
    // Identify each route by the door its areas stand in front of (the y of the area centroid).
    const double expected[4][2] = {{5, 4}, {14, 12}, {5, 12}, {14, 4}};
    for (int k = 0; k < 4; ++k) {
      const Route& route = r.routes[k];
      EXPECT_EQ(route.name, "route " + std::to_string(k + 1));
      ASSERT_EQ(route.areas.size(), 3u);
      for (int a = 0; a < 2; ++a) {
        const IntermediateArea* area = r.find_area(route.areas[a]);
        ASSERT_NE(area, nullptr);
        double x = 0, y = 0;
        for (int c : area->cells) x += r.spec.centre(c).x, y += r.spec.centre(c).y;
        x /= area->cells.size(), y /= area->cells.size();
        const double wall = a == 0 ? 30.0 : 40.0;
        EXPECT_LT(x, wall) << "upstream of its wall";
        EXPECT_GT(x, wall - 5.0);
        // The closest door of that wall is the expected one.
        const double other = a == 0 ? (expected[k][0] == 5 ? 14 : 5) : (expected[k][1] == 4 ? 12 : 4);
        EXPECT_LT(std::abs(y - expected[k][a]), std::abs(y - other)) << route.name << " area " << a;
      }
      if (k > 0) {
        EXPECT_LT(r.routes[k - 1].length_m, route.length_m);
      }
    }
  }
}

std::vector<CaseStudyParam> case_study_params() {
  std::vector<CaseStudyParam> out;
  for (bool penalty : {false, true})
    for (double w_s : {0.8, 1.2, 2.0})
      for (double w_d : {0.6, 1.0, 1.6}) out.push_back({w_s, w_d, penalty});
  return out;
}

INSTANTIATE_TEST_SUITE_P(DoorWidths, CaseStudyRoutes, ::testing::ValuesIn(case_study_params()));

// Invariants of the intermediate areas on geometries with alternatives.
void check_invariants(const Geometry& g, double h, bool whole_origin_on_shortest_route, bool wall_penalty = false) {
  const Grid grid = rasterise(g, h);
  RouteGeneratorSettings settings;
  RouteGeneratorOptions options;
  std::vector<double> speed;
  if (wall_penalty) {
    const std::vector<Segment> walls = wall_segments(g);
    speed = wall_penalty_speed(grid, walls, WallPenalty{});
    options.speed = speed;
  }
  const RouteSet r = generate_routes(g, grid, settings, options);
  ASSERT_FALSE(r.areas.empty());
  // Neighbouring cells' distances differ by at most h / F (F the slowest speed on the grid).
  double min_speed = 1.0;
  for (double f : speed)
    if (f > 0.0) min_speed = std::min(min_speed, f);
  const double step = h / min_speed;
  const GridSpec& s = grid.spec;
  for (const IntermediateArea& a : r.areas) {
    SCOPED_TRACE(a.name);
    const DistanceField* down = r.field_to(a.downstream);
    ASSERT_NE(down, nullptr);
    std::vector<char> in(s.size(), 0);
    for (int c : a.cells) in[c] = 1;
    // Every cell lies in [t - depth, t) of the downstream target's distance map (one piece of flow),
    // and the cells next to the region upstream of it are on the iso-line D = t (within a cell).
    int edge_cells = 0;
    for (int c : a.cells) {
      const double d = down->at_cell(c);
      EXPECT_GE(d, a.level_m - a.depth_m - 1e-9);
      EXPECT_LT(d, a.level_m);
      const int i = c % s.nx, j = c / s.nx;
      bool on_edge = false;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (!s.inside(i + di, j + dj)) continue;
        const int m = s.index(i + di, j + dj);
        if (!in[m] && std::isfinite(down->at_cell(m)) && down->at_cell(m) >= a.level_m) on_edge = true;
      }
      if (on_edge) {
        ++edge_cells;
        EXPECT_NEAR(d, a.level_m, step);
      }
    }
    EXPECT_GT(edge_cells, 0);
    EXPECT_GE(a.depth_m, 0.5);
    // The outline is a valid polygon inside the walkable region that rasterises back to the cells.
    ASSERT_EQ(a.polygons.size(), 1u);
    EXPECT_EQ(polygon_problem(a.polygons[0]), "");
    EXPECT_TRUE(polygon_within_walkable(g, a.polygons[0]));
    EXPECT_EQ(cells_in(grid, a.polygons[0]), a.cells);
  }
  for (const Route& route : r.routes) {
    SCOPED_TRACE(route.name);
    ASSERT_FALSE(route.areas.empty());
    EXPECT_EQ(route.areas.back(), route.destination);
    // Consecutive in the flow: each area's downstream target is the next one of the route.
    for (std::size_t k = 0; k + 1 < route.areas.size(); ++k) {
      const IntermediateArea* a = r.find_area(route.areas[k]);
      ASSERT_NE(a, nullptr);
      EXPECT_EQ(a->downstream, route.areas[k + 1]);
    }
  }
  // The areas of one decision (same downstream target) are disjoint. Areas cut from different
  // targets may overlap: each upstream edge follows the iso-lines of its own next target.
  std::set<std::string> downstreams;
  for (const IntermediateArea& a : r.areas) downstreams.insert(a.downstream);
  for (const std::string& d : downstreams) {
    std::vector<int> all;
    for (const IntermediateArea& a : r.areas)
      if (a.downstream == d) all.insert(all.end(), a.cells.begin(), a.cells.end());
    std::sort(all.begin(), all.end());
    EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "siblings of " << d;
  }
  if (!whole_origin_on_shortest_route) return;
  // The shortest route through its areas is as long as the unconstrained shortest path (its areas
  // lie on that path), within two cells.
  const DistanceField* direct = r.field_to(r.routes.front().destination);
  double mean = 0.0;
  const std::vector<int> origin = cells_in(grid, g.find_area("origin")->polygon);
  for (int c : origin) mean += direct->at_cell(c);
  mean /= origin.size();
  EXPECT_NEAR(r.routes.front().length_m, mean, 2 * step);
}

TEST(RoutesInvariants, Figure1Obstacle) {
  check_invariants(corridor(20, 8, {rect(8, 2.5, 12, 6)}, rect(0, 0, 2, 8), rect(18, 0, 20, 8)), 0.15, false);
}

TEST(RoutesInvariants, CaseStudy) { check_invariants(case_study(1.2, 1.0, 0.0), 0.15, true); }

TEST(RoutesInvariants, CaseStudyWithWallPenalty) { check_invariants(case_study(1.2, 1.0, 0.0), 0.15, true, true); }

TEST(RoutesInvariants, Figure1ObstacleWithWallPenalty) {
  check_invariants(corridor(20, 8, {rect(8, 2.5, 12, 6)}, rect(0, 0, 2, 8), rect(18, 0, 20, 8)), 0.15, false, true);
}

TEST(RoutesInvariants, CaseStudyCoarseGrid) { check_invariants(case_study(1.2, 1.0, 0.25), 0.2, true); }

// Seed §1.1 at field level (no social forces): walking the shortest route through its intermediate
// areas follows the same path as walking straight to the destination, and does not turn on
// entering an area; naive rectangular areas in front of the doors (seed Fig. 3) bend the path.
class RoutesArtifacts : public ::testing::TestWithParam<bool> {};

TEST_P(RoutesArtifacts, ShortestRouteThroughAreasFollowsTheDirectPath) {
  const Geometry g = case_study(1.2, 1.0, 0.0);
  const Grid grid = rasterise(g, 0.15);
  std::vector<double> speed;
  RouteGeneratorOptions options;
  if (GetParam()) {
    const std::vector<Segment> walls = wall_segments(g);
    speed = wall_penalty_speed(grid, walls, WallPenalty{});
    options.speed = speed;
  }
  const RouteSet r = generate_routes(g, grid, RouteGeneratorSettings{}, options);
  ASSERT_EQ(r.routes.size(), 4u);
  const Route& shortest = r.routes.front();
  const Vec2 start{4.0, 8.0};
  const DestinationField& dest = r.destinations.front();
  const TraceTarget direct_target{&dest.field, dest.cells};
  const std::vector<Vec2> direct = trace_path(start, std::span(&direct_target, 1));
  ASSERT_GT(direct.size(), 100u);
  EXPECT_GT(direct.back().x, 54.0 - 0.2);

  // Segment by segment, to see the turn at each switch of target.
  std::vector<Vec2> routed{start};
  Vec2 p = start;
  for (const std::string& name : shortest.areas) {
    const IntermediateArea* a = r.find_area(name);
    const TraceTarget t = a ? TraceTarget{&a->field, a->cells} : direct_target;
    const std::vector<Vec2> seg = trace_path(p, std::span(&t, 1));
    ASSERT_GE(seg.size(), 2u);
    if (routed.size() >= 2) {
      EXPECT_LT(heading_change_deg(routed[routed.size() - 2], routed.back(), seg[1]), 5.0) << name;
    }
    routed.insert(routed.end(), seg.begin() + 1, seg.end());
    p = seg.back();
  }
  EXPECT_LE(max_deviation(routed, direct), 0.05);
  EXPECT_LE(max_deviation(direct, routed), 0.05);
  EXPECT_EQ(trace_route(r, shortest, start).size(), routed.size());

  // Seed Fig. 3: a rectangle in front of the first door of the route (its upper edge level with the
  // door's) instead of the iso-line area.
  const IntermediateArea* first = r.find_area(shortest.areas[0]);
  const IntermediateArea* second = r.find_area(shortest.areas[1]);
  const std::vector<int> box = cells_in(grid, rect(27.0, 3.5, 29.85, 5.5));
  FastMarchingOptions fm;
  fm.speed = speed;
  const DistanceField box_field(grid.spec, fast_marching(grid, box, fm));
  const TraceTarget naive[3] = {{&box_field, box}, {&second->field, second->cells}, direct_target};
  const std::vector<Vec2> bent = trace_path(start, naive);
  EXPECT_GT(max_deviation(bent, direct), 0.2);
  (void)first;
}

INSTANTIATE_TEST_SUITE_P(Fields, RoutesArtifacts, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "WallPenalty" : "Geodesic"; });


// apply_routes: the scenario with generated routes passes the full scenario validation (areas inside
// the walkable region, every leg reachable) and gives each route an equal share.
TEST(RoutesScenario, AppliedRoutesValidate) {
  Scenario sc = case_study_scenario({1.2, 1.0});
  sc.demand[0].count = 10;
  const RouteSet r = generate_routes(sc.geometry, rasterise(sc.geometry, sc.grid.cell_size), sc.routes);
  apply_routes(sc, r);
  const Scenario back = parse_scenario(scenario_to_json(sc), "in-memory");
  ASSERT_EQ(back.demand.size(), 1u);
  ASSERT_EQ(back.demand[0].routes.size(), 4u);
  for (const RouteChoice& c : back.demand[0].routes) {
    EXPECT_DOUBLE_EQ(c.share, 0.25);
    EXPECT_EQ(c.areas.back(), "destination");
    for (std::size_t k = 0; k + 1 < c.areas.size(); ++k) {
      const Area* a = back.geometry.find_area(c.areas[k]);
      ASSERT_NE(a, nullptr);
      EXPECT_EQ(a->kind, AreaKind::Intermediate);
    }
  }
}

TEST(RoutesCli, CaseStudyWritesFourRoutesAndARunnableScenario) {
  const auto out = std::filesystem::temp_directory_path() / "pedroute_cli_routes";
  std::filesystem::remove_all(out);
  const std::string scenario = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/case-study.json";
  ASSERT_EQ(run_cli("routes " + scenario + " --out " + out.string()), 0);
  for (const char* f : {"routes.json", "routes.png", "scenario-with-routes.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "routes.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("routes").size(), 4u);
  for (std::size_t k = 1; k < 4; ++k)
    EXPECT_LT(j["routes"][k - 1]["length_m"].get<double>(), j["routes"][k]["length_m"].get<double>());
  std::set<std::string> names;
  for (const auto& a : j.at("areas")) {
    names.insert(a.at("name").get<std::string>());
    EXPECT_GE(a.at("polygon").size(), 3u);
  }
  for (const auto& route : j["routes"])
    for (const auto& a : route["areas"])
      if (a != "destination") {
        EXPECT_TRUE(names.count(a.get<std::string>())) << a;
      }
  const Scenario with_routes = load_scenario(out / "scenario-with-routes.json");
  EXPECT_EQ(with_routes.demand.at(0).routes.size(), 4u);
  std::filesystem::remove_all(out);
}

TEST(RoutesCli, MissingScenarioIsExitStatus2) {
  EXPECT_EQ(run_cli("routes /nonexistent/scenario.json --out /tmp/pedroute_cli_routes_bad"), 2);
}


// Two origins share the decision and its areas; each has its own two routes, its nearer side first.
TEST(RoutesOrigins, TwoOriginsShareAreasAndOrderTheirOwnRoutes) {
  Geometry g = corridor(20, 8, {rect(8, 2.5, 12, 6)}, rect(0, 5.5, 2, 8), rect(18, 0, 20, 8));
  g.areas[0].name = "top";
  g.areas.push_back({"bottom", AreaKind::Origin, rect(0, 0, 2, 2.5)});
  const RouteSet r = generate_routes(g, rasterise(g, 0.15), RouteGeneratorSettings{});
  ASSERT_EQ(r.areas.size(), 2u);
  ASSERT_EQ(r.routes.size(), 4u);
  auto centroid_y = [&](const std::string& name) {
    const IntermediateArea* a = r.find_area(name);
    double y = 0;
    for (int c : a->cells) y += r.spec.centre(c).y;
    return y / a->cells.size();
  };
  for (const char* origin : {"top", "bottom"}) {
    std::vector<const Route*> mine;
    for (const Route& route : r.routes)
      if (route.origin == origin) mine.push_back(&route);
    ASSERT_EQ(mine.size(), 2u) << origin;
    EXPECT_EQ(mine[0]->name, "route 1");
    const double y = centroid_y(mine[0]->areas.front());
    if (std::string(origin) == "top") {
      EXPECT_GT(y, 6.0);
    } else {
      EXPECT_LT(y, 2.5);
    }
  }
}

}  // namespace
}  // namespace pedroute
