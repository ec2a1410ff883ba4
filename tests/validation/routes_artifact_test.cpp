// Seed §1.1 with the full simulation: a single pedestrian walking the shortest route of the case
// study through its generated intermediate areas follows the same trajectory as one walking straight
// to the destination (no artifact), and does not turn on entering an area; naive rectangular areas
// in front of the doors (seed Fig. 3) bend the trajectory. The distance maps to the areas must be
// seeded from the polygons with sub-cell distances (polygon_sources, as build_world does); seeded
// with zeros on the areas' cells the walk deviates by ~0.47 m (recorded below).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../support/paths.hpp"

#include "scenario/scenario.hpp"
#include "scenario/scenario_routes.hpp"
#include "outputs/route_files.hpp"
#include "sim/simulation.hpp"

namespace pedroute {
namespace {

using test_support::PathRecorder;
using test_support::heading_change_deg;
using test_support::max_deviation;

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }


struct CaseWithRoutes {
  Scenario scenario;
  RouteSet routes;
};

// The case study with its generated routes, one pedestrian from a 1 m square at the origin's centre,
// no noise (both runs would draw the same noise anyway; without it the comparison is exact).
CaseWithRoutes case_study_setup() {
  CaseWithRoutes s;
  s.scenario = load_scenario(std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/case-study.json");
  Scenario& sc = s.scenario;
  const Grid grid = rasterise(sc.geometry, sc.grid.cell_size);
  s.routes = generate_scenario_routes(sc, grid, sc.routes);  // as `pedroute routes` and the study do
  apply_routes(sc, s.routes);
  for (Area& a : sc.geometry.areas)
    if (a.kind == AreaKind::Origin) a.polygon = rect(3.5, 7.5, 4.5, 8.5);
  sc.demand.resize(1);
  sc.demand[0].count = 1;
  sc.model.params.noise = 0.0;
  for (PedestrianType& t : sc.model.types) t.params.noise = 0.0;
  return s;
}

// The simulation's world. build_world seeds every target field from its polygon with sub-cell
// distances (polygon_sources); without `subcell` the intermediate areas' fields are re-seeded with
// zero on the areas' cells, the staircase seeding this test shows to bend the walk.
World make_world(Scenario scenario, bool subcell) {
  World world = build_world(std::move(scenario));
  if (subcell) return world;
  const SimulationInput& sc = world.input;
  const std::vector<double> speed = static_field_speed(world.grid, world.walls, sc.grid);
  for (std::size_t a = 0; a < sc.geometry.areas.size(); ++a) {
    if (sc.geometry.areas[a].kind != AreaKind::Intermediate) continue;
    const std::vector<int> cells = cells_in(world.grid, sc.geometry.areas[a].polygon);
    FastMarchingOptions options;
    options.speed = speed;
    world.fields[a] = DistanceField(world.grid.spec, fast_marching(world.grid, cells, options));
  }
  return world;
}

std::vector<Vec2> walk(Scenario scenario, std::vector<RouteChoice> routes, bool subcell = true) {
  scenario.demand[0].routes = std::move(routes);
  const World world = make_world(std::move(scenario), subcell);
  PathRecorder recorder;
  RunOptions options;
  options.seed = 7;
  options.trajectories = &recorder;
  const RunResult result = simulate(world, options);
  EXPECT_FALSE(std::isnan(result.pedestrians.at(0).arrival_s));
  return recorder.path;
}

TEST(RoutesArtifactSim, ShortestRouteThroughAreasMatchesTheDirectWalk) {
  const CaseWithRoutes s = case_study_setup();
  ASSERT_EQ(s.routes.routes.size(), 4u);
  const Route& shortest = s.routes.routes.front();
  const std::vector<Vec2> direct = walk(s.scenario, {});
  const std::vector<Vec2> routed = walk(s.scenario, {{shortest.areas, 1.0, shortest.name}});
  ASSERT_GT(direct.size(), 100u);
  ASSERT_GT(routed.size(), 100u);
  EXPECT_LE(max_deviation(routed, direct), 0.05);
  EXPECT_LE(max_deviation(direct, routed), 0.05);
  // For the record (not a requirement of the route generator): with the fields seeded as zero on
  // the areas' cells, the staircase of the cells bends the walk.
  const std::vector<Vec2> zero_seeded = walk(s.scenario, {{shortest.areas, 1.0, shortest.name}}, false);
  RecordProperty("max_deviation_subcell_m", std::to_string(max_deviation(routed, direct)));
  RecordProperty("max_deviation_zero_seeded_m", std::to_string(max_deviation(zero_seeded, direct)));

  // On entering each intermediate area the heading changes by less than 5° per step.
  for (std::size_t k = 0; k + 1 < shortest.areas.size(); ++k) {
    const Area* area = s.scenario.geometry.find_area(shortest.areas[k]);
    ASSERT_NE(area, nullptr);
    std::size_t entry = 0;
    for (std::size_t i = 1; i < routed.size() && !entry; ++i)
      if (contains(area->polygon, routed[i])) entry = i;
    ASSERT_GT(entry, 2u) << area->name;
    for (std::size_t i = entry - 2; i <= std::min(routed.size() - 2, entry + 3); ++i)
      EXPECT_LT(heading_change_deg(routed[i - 1], routed[i], routed[i + 1]), 5.0) << area->name << " step " << i;
  }

  // Seed Fig. 3: a rectangle in front of the first door instead of the iso-line area.
  Scenario naive = s.scenario;
  naive.geometry.areas.push_back({"box", AreaKind::Intermediate, rect(27.0, 3.5, 29.85, 5.5)});
  std::vector<std::string> via_box = shortest.areas;
  via_box.front() = "box";
  const std::vector<Vec2> bent = walk(naive, {{via_box, 1.0, "box route"}});
  EXPECT_GT(max_deviation(bent, direct), 0.2);
}

}  // namespace
}  // namespace pedroute
