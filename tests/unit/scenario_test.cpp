// The scenario file: every shipped scenario loads and means what its description says, the JSON
// round-trips, and every kind of bad input is rejected with the file name and the exact JSON pointer.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "sim/demand.hpp"
#include "sim/simulation.hpp"
#include <nlohmann/json.hpp>

#include "field/distance_field.hpp"
#include "field/grid.hpp"
#include "common/files.hpp"
#include "scenario/scenario.hpp"
#include "scenario/validate.hpp"
#include "roca2014/case_study.hpp"

namespace pedroute {
namespace {

using json = nlohmann::ordered_json;
const std::filesystem::path kScenarios = std::filesystem::path(PEDROUTE_SOURCE_DIR) / "scenarios";

json rect(double x0, double y0, double x1, double y1) {
  return json::array({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// A small valid scenario: 10 m × 4 m room, origin left, intermediate in the middle, destination right.
json base() {
  return json::parse(R"({
    "name": "base",
    "geometry": {
      "walkable": [[[0,0],[10,0],[10,4],[0,4]]],
      "areas": [
        {"name": "o", "kind": "origin", "polygon": [[0,0],[2,0],[2,4],[0,4]]},
        {"name": "i", "kind": "intermediate", "polygon": [[4,0],[5,0],[5,4],[4,4]]},
        {"name": "d", "kind": "destination", "polygon": [[8,0],[10,0],[10,4],[8,4]]},
        {"name": "m", "kind": "measurement", "polygon": [[6,0],[7,0],[7,4],[6,4]]}
      ]
    },
    "demand": [{"origin": "o", "destination": "d", "count": 10}]
  })");
}

const std::string kFile = "unit-test-scenario.json";

// Parses and expects a ScenarioError at exactly `pointer`; returns the reason.
std::string rejected(const json& j, const std::string& pointer) {
  try {
    parse_scenario(j.dump(), kFile);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kFile);
    EXPECT_EQ(e.pointer(), pointer) << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(kFile), std::string::npos) << what;
    EXPECT_NE(what.find(pointer), std::string::npos) << what;
    return e.reason();
  }
  ADD_FAILURE() << "accepted, expected an error at " << pointer;
  return {};
}

std::string rejected_text(const std::string& text, const std::string& pointer) {
  try {
    parse_scenario(text, kFile);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.pointer(), pointer) << e.what();
    EXPECT_NE(std::string(e.what()).find(kFile), std::string::npos);
    return e.reason();
  }
  ADD_FAILURE() << "accepted, expected an error at " << pointer;
  return {};
}

bool contains_text(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// ---------------------------------------------------------------------------------------------
// Shipped scenarios

TEST(Scenario, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = load_scenario(entry.path());
    EXPECT_EQ(s.source, entry.path());
    EXPECT_FALSE(s.name.empty());
    EXPECT_FALSE(s.description.empty());
    EXPECT_FALSE(s.demand.empty());
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(Scenario, CaseStudyMatchesTheReconstruction) {
  const Scenario s = load_scenario(kScenarios / "case-study.json");
  EXPECT_TRUE(contains_text(s.description, "RECONSTRUCTION"));
  // 321 pedestrians at 2.5 P/m² (seed §3) need 128.4 m².
  ASSERT_EQ(s.demand.size(), 1u);
  EXPECT_EQ(s.demand[0].count, 321);
  const Area* origin = s.geometry.find_area(s.demand[0].origin);
  ASSERT_NE(origin, nullptr);
  EXPECT_NEAR(area_of(origin->polygon), 321 / 2.5, 1e-9);
  ASSERT_NE(s.geometry.find_area("measurement"), nullptr);
  EXPECT_EQ(s.geometry.find_area("measurement")->kind, AreaKind::Measurement);
  ASSERT_EQ(s.demand[0].mix.size(), 2u);
  EXPECT_DOUBLE_EQ(s.demand[0].mix[0].share, s.demand[0].mix[1].share);
  EXPECT_EQ(s.output.density_times_s, (std::vector<double>{50.0, 125.0}));
  // Every door has a counting line across it: its midpoint is walkable, the wall 0.2 m beyond either
  // end is not, and its length is the door width (w_s at x = 12, 20; w_d at x = 30, 40, as calibrated).
  ASSERT_EQ(s.geometry.lines.size(), 6u);
  for (const CountingLine& l : s.geometry.lines) {
    SCOPED_TRACE(l.name);
    const Vec2 a = l.segment.a, b = l.segment.b;
    const double x = a.x;
    // Named by wall and, where a wall has two doors, by door centre: "door-x12", "door-x30-y5".
    const std::string wall = "door-x" + std::to_string(static_cast<int>(x));
    EXPECT_EQ(l.name, x < 25 ? wall : wall + "-y" + std::to_string(static_cast<int>(std::lround(0.5 * (a.y + b.y)))));
    EXPECT_TRUE(is_walkable(s.geometry, 0.5 * (a + b)));
    const Vec2 u = (1.0 / norm(b - a)) * (b - a);
    EXPECT_FALSE(is_walkable(s.geometry, b + 0.2 * u));
    EXPECT_FALSE(is_walkable(s.geometry, a - 0.2 * u));
    EXPECT_NEAR(norm(b - a), x < 25 ? CaseStudyDimensions{}.door_single_m : CaseStudyDimensions{}.door_double_m, 1e-9);
  }
  // Defaults kept for the sections the task leaves at defaults.
  EXPECT_EQ(s.routes.band_width_m, RouteGeneratorSettings{}.band_width_m);
  EXPECT_FALSE(s.dynamic_potential.enabled);
}

TEST(Scenario, CaseStudyFileEqualsTheGenerator) {
  // scenarios/case-study.json and study::case_study_scenario() are two writings of one reconstruction.
  Scenario file = load_scenario(kScenarios / "case-study.json");
  Scenario generated = case_study_scenario(CaseStudyDimensions{});
  file.description = generated.description = "";
  EXPECT_EQ(scenario_to_json(file), scenario_to_json(generated));
}

TEST(Scenario, Figure1ObstacleHasAShorterSide) {
  const Scenario s = load_scenario(kScenarios / "figure1-obstacle.json");
  ASSERT_EQ(s.geometry.obstacles.size(), 1u);
  const Box ob = bounding_box(s.geometry.obstacles[0]);
  const Box all = bounding_box(s.geometry);
  const double below = ob.min.y - all.min.y, above = all.max.y - ob.max.y;
  EXPECT_GT(below, 0.9);  // both sides passable
  EXPECT_GT(above, 0.9);
  // From the corridor's axis, passing below is shorter (as the seed's Figure 1 shows): block one gap
  // at a time and compare geodesic distances to the destination.
  const double y_axis = 0.5 * (all.min.y + all.max.y);
  auto distance_with_gap_blocked = [&](Box gap) {
    Geometry g = s.geometry;
    g.obstacles.push_back({{gap.min, {gap.max.x, gap.min.y}, gap.max, {gap.min.x, gap.max.y}}, {}});
    const Grid grid = rasterise(g, 0.1);
    return distance_to(grid, g.find_area("destination")->polygon).value({2.0, y_axis});
  };
  const double via_below = distance_with_gap_blocked({{ob.min.x, ob.max.y}, {ob.max.x, all.max.y}});
  const double via_above = distance_with_gap_blocked({{ob.min.x, all.min.y}, {ob.max.x, ob.min.y}});
  const double straight = (all.max.x - 2.0) - 2.0;  // axis point to the destination's edge at x = 18
  EXPECT_GT(via_below, straight + 0.01);  // the obstacle is in the way ...
  // Analytic: corner-hugging paths (2,3) → obstacle corner → along it → x = 18.
  auto path = [&](double corner_y) { return norm(Vec2{ob.min.x - 2.0, corner_y - y_axis}) + (ob.max.x - ob.min.x) + (18.0 - ob.max.x); };
  EXPECT_NEAR(via_below, path(ob.min.y), 0.05);
  EXPECT_NEAR(via_above - via_below, path(ob.max.y) - path(ob.min.y), 0.06);  // lower side shorter by ~0.16 m
}

TEST(Scenario, CorridorIsRimeaTest1) {
  const Scenario s = load_scenario(kScenarios / "corridor.json");
  const Box b = bounding_box(s.geometry);
  EXPECT_DOUBLE_EQ(b.max.x - b.min.x, 40.0);
  EXPECT_DOUBLE_EQ(b.max.y - b.min.y, 2.0);
  ASSERT_EQ(s.demand.size(), 1u);
  EXPECT_EQ(s.demand[0].count, 1);
  const PedestrianType* t = s.find_type(s.demand[0].mix[0].type);
  ASSERT_NE(t, nullptr);
  EXPECT_DOUBLE_EQ(t->speed.a, 1.33);  // RiMEA test 1: 1.33 m/s
  EXPECT_DOUBLE_EQ(t->speed.b, 1.33);
}

TEST(Scenario, DocumentedExampleIsValid) {
  // The complete example in docs/scenario-format.md is the first ```json block: it must stay valid.
  const std::string doc = read_file(std::filesystem::path(PEDROUTE_SOURCE_DIR) / "docs" / "scenario-format.md");
  const std::size_t start = doc.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = doc.find("```", start + 8);
  const Scenario s = parse_scenario(doc.substr(start + 8, end - start - 8), "docs/scenario-format.md");
  ASSERT_EQ(s.demand.size(), 3u);
  EXPECT_EQ(s.demand[2].destinations, (std::vector<std::string>{"east", "side-exit"}));
  EXPECT_EQ(scheduled_departures(s.demand[2]).size(), 80u);
  ASSERT_EQ(s.demand[0].routes.size(), 2u);
  EXPECT_EQ(s.demand[0].routes[0].areas, (std::vector<std::string>{"north", "east"}));
  EXPECT_EQ(s.demand[1].flow.at(0).per_hour, 600.0);
  EXPECT_EQ(s.assignment.method, AssignmentMethod::Gawron);
  // 300 m² hall − 4 m² pillar − 8 × 0.3 m of wall = 293.6 m² of walkable ground (obstacles as WKT and
  // as a closed ring both count).
  double walkable = area_of(s.geometry.walkable[0]);
  for (const Polygon& o : s.geometry.obstacles) walkable -= area_of(o);
  EXPECT_NEAR(walkable, 293.6, 1e-9);
  EXPECT_FALSE(is_walkable(s.geometry, {8.15, 2.0}));
  EXPECT_TRUE(is_walkable(s.geometry, {8.15, 5.0}));  // the door
  EXPECT_EQ(s.find_type("runner")->params.tau_s, 0.3);
  EXPECT_EQ(s.find_type("runner")->params.noise, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Parsing details

TEST(Scenario, DefaultsAreTheStructDefaults) {
  const Scenario s = parse_scenario(base().dump(), kFile);
  EXPECT_EQ(s.source, kFile);
  EXPECT_EQ(s.grid.cell_size, GridSettings{}.cell_size);
  EXPECT_EQ(s.model.time_step_s, ModelSettings{}.time_step_s);
  EXPECT_EQ(s.model.params.a_iso, SocialForceParams{}.a_iso);
  EXPECT_EQ(s.model.types.size(), builtin_pedestrian_types(SocialForceParams{}).size());
  EXPECT_EQ(s.assignment.max_iterations, AssignmentSettings{}.max_iterations);
  EXPECT_EQ(s.dynamic_potential.g, DynamicPotentialSettings{}.g);
  EXPECT_EQ(s.output.density.diameter_m, DensitySettings{}.diameter_m);
  ASSERT_EQ(s.demand[0].mix.size(), 2u);  // IMO men and women 30–50, 50/50
  EXPECT_EQ(s.demand[0].mix[0].type, "M30-50");
  EXPECT_EQ(s.demand[0].mix[1].type, "F30-50");
  EXPECT_DOUBLE_EQ(s.demand[0].mix[0].share, 0.5);
}

TEST(Scenario, ThreePolygonNotationsAgree) {
  // A 10 × 4 room with a 0.5 × 2 hole: 39 m² in each notation; the repeated closing point is dropped.
  json a = base();
  a["geometry"]["walkable"][0] = {{"outer", {{0, 0}, {10, 0}, {10, 4}, {0, 4}, {0, 0}}}, {"holes", {{{5.5, 1}, {6, 1}, {6, 3}, {5.5, 3}}}}};
  json b = base();
  b["geometry"]["walkable"][0] = "POLYGON((0 0,10 0,10 4,0 4,0 0),(5.5 1,6 1,6 3,5.5 3,5.5 1))";
  const Scenario sa = parse_scenario(a.dump(), kFile), sb = parse_scenario(b.dump(), kFile);
  EXPECT_EQ(sa.geometry.walkable[0].outer.size(), 4u);
  EXPECT_NEAR(area_of(sa.geometry.walkable[0]), 40.0 - 1.0, 1e-12);
  EXPECT_NEAR(area_of(sb.geometry.walkable[0]), 40.0 - 1.0, 1e-12);
  EXPECT_FALSE(is_walkable(sa.geometry, {5.75, 2.0}));
  EXPECT_FALSE(is_walkable(sb.geometry, {5.75, 2.0}));
}

TEST(Scenario, PresetParametersAndTypes) {
  json j = base();
  j["model"] = json::parse(R"({
    "preset": "johansson-circular",
    "parameters": {"tau_s": 0.5},
    "types": [
      {"name": "M30-50", "radius": {"min": 0.22, "max": 0.24}},
      {"name": "child", "speed": {"distribution": "normal", "mean": 0.9, "sd": 0.1, "min": 0.5, "max": 1.3},
       "parameters": {"noise": 0.0}}
    ]})");
  const Scenario s = parse_scenario(j.dump(), kFile);
  const SocialForceParams circular = *social_force_preset("johansson-circular");
  EXPECT_EQ(s.model.params.a_iso, circular.a_iso);
  EXPECT_FALSE(s.model.params.use_mean);
  EXPECT_EQ(s.model.params.tau_s, 0.5);
  const std::size_t builtins = builtin_pedestrian_types(s.model.params).size();
  ASSERT_EQ(s.model.types.size(), builtins + 1);  // M30-50 replaced, child added
  const PedestrianType* m = s.find_type("M30-50");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->radius_min, 0.22);
  EXPECT_EQ(m->speed.a, 0.97);  // kept from the built-in (IMO)
  EXPECT_EQ(m->params.tau_s, 0.5);
  const PedestrianType* c = s.find_type("child");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->speed.kind, SpeedDistribution::Kind::Normal);
  EXPECT_EQ(c->speed.clip_max, 1.3);
  EXPECT_EQ(c->params.noise, 0.0);
  EXPECT_EQ(c->params.tau_s, 0.5);
}

// model.radius: the body of every built-in type and of a new type that names none; a type's own radius wins.
TEST(Scenario, ModelRadiusIsEveryTypesBodyUnlessATypeSetsItsOwn) {
  json j = base();
  j["model"] = json::parse(R"({
    "radius": {"min": 0.175, "max": 0.225},
    "types": [
      {"name": "M30-50", "radius": {"min": 0.22, "max": 0.24}},
      {"name": "child", "speed": {"distribution": "uniform", "min": 0.6, "max": 1.1}}
    ]})");
  const Scenario s = parse_scenario(j.dump(), kFile);
  for (const PedestrianType& t : s.model.types) {
    const bool own = t.name == "M30-50";
    EXPECT_EQ(t.radius_min, own ? 0.22 : 0.175) << t.name;
    EXPECT_EQ(t.radius_max, own ? 0.24 : 0.225) << t.name;
  }
  ASSERT_NE(s.find_type("weidmann"), nullptr);
  // Written out per type, it reads back to the same bodies.
  const Scenario r = parse_scenario(scenario_to_json(s), kFile);
  for (const PedestrianType& t : s.model.types) {
    const PedestrianType* u = r.find_type(t.name);
    ASSERT_NE(u, nullptr) << t.name;
    EXPECT_EQ(u->radius_min, t.radius_min) << t.name;
    EXPECT_EQ(u->radius_max, t.radius_max) << t.name;
  }
  // Without it, the built-in bodies (our assumption, PedestrianType's defaults).
  EXPECT_EQ(parse_scenario(base().dump(), kFile).find_type("weidmann")->radius_min, PedestrianType{}.radius_min);
  json bad = base();
  bad["model"] = json::parse(R"({"radius": {"min": 0.25, "max": 0.2}})");
  EXPECT_NE(rejected(bad, "/model/radius/max").find("below min"), std::string::npos);
  bad["model"] = json::parse(R"({"radius": {"min": 0.2}})");
  rejected(bad, "/model/radius");
}

// Everything the format can say, so that the round-trip covers every writer branch.
json full() {
  json j = base();
  j["description"] = "all features";
  j["geometry"]["walkable"][0] = {{"outer", {{0, 0}, {10, 0}, {10, 4}, {0, 4}}}, {"holes", {{{5.5, 1}, {5.9, 1}, {5.9, 1.5}}}}};
  j["geometry"]["obstacles"] = {rect(3, 3.5, 3.5, 4)};
  j["geometry"]["lines"] = {{{"name", "mid"}, {"from", {4.5, 0}}, {"to", {4.5, 4}}}};
  j["geometry"]["stairs"] = {{{"name", "flight"}, {"polygon", rect(6, 0, 7.5, 4)}, {"up", {3, 4}},
                              {"speed_factor_up", 0.45}, {"speed_factor_down", 0.6}}};
  j["grid"] = {{"cell_size", 0.1}, {"wall_penalty", false}, {"wall_penalty_range", 0.3}, {"wall_penalty_min_speed", 0.7}};
  j["demand"] = json::parse(R"([
    {"name": "a", "origin": "o", "destination": "d", "count": 7,
     "mix": [{"type": "kid", "share": 2}, {"type": "F>50", "share": 1}],
     "routes": [{"name": "via i", "areas": ["i", "d"], "share": 0.25}, {"areas": ["d"], "share": 0.75}]},
    {"name": "b", "origin": "o", "destination": "d", "flow": {"per_hour": 1800, "start_s": 5, "end_s": 65}}])");
  j["model"] = json::parse(R"({"time_step_s": 0.1, "max_time_s": 600, "parameters": {"a_mean": 0.3, "neighbours": 6},
    "types": [{"name": "kid", "speed": {"distribution": "uniform", "min": 0.6, "max": 1.1}, "radius": {"min": 0.15, "max": 0.18},
               "parameters": {"use_iso": false}}]})");
  j["routes"] = {{"band_width_m", 5.0}, {"slice_m", 0.5}};
  j["assignment"] = {{"method", "msa"}, {"init", "shortest-97"}, {"replications", 3}, {"max_iterations", 20},
                     {"spread_tolerance_s", 1.0}, {"gap_tolerance", 0.01}};
  j["dynamic_potential"] = {{"enabled", true}, {"g", 2.0}, {"h", 0.5}, {"impact_percent", 60}, {"interval_s", 2.0}, {"cell_size", 0.4},
                            {"occupancy", "body-overlap"}, {"saturation_density", 3.0}, {"kernel_radius", 0.5},
                            {"direction", "travel-time"}, {"count", "all"}, {"look_ahead_m", 0.6}};
  j["output"] = {{"fps", 5}, {"density_times_s", {1.5, 3}}, {"density", {{"lattice_m", 0.25}, {"diameter_m", 2}, {"average_s", 2}}},
                 {"trajectories", false}};
  return j;
}

TEST(Scenario, RoundTripsThroughJson) {
  std::vector<std::string> texts{full().dump()};
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios))
    if (entry.path().extension() == ".json") texts.push_back(read_file(entry.path()));
  for (const std::string& text : texts) {
    const Scenario s = parse_scenario(text, kFile);
    SCOPED_TRACE(s.name);
    const std::string once = scenario_to_json(s);
    const Scenario r = parse_scenario(once, kFile);
    EXPECT_EQ(scenario_to_json(r), once);  // fixed point: nothing lost or invented
    // Spot checks against the original parse (independent of the writer).
    ASSERT_EQ(r.geometry.areas.size(), s.geometry.areas.size());
    for (std::size_t i = 0; i < s.geometry.areas.size(); ++i) {
      EXPECT_EQ(r.geometry.areas[i].name, s.geometry.areas[i].name);
      EXPECT_EQ(r.geometry.areas[i].kind, s.geometry.areas[i].kind);
      EXPECT_EQ(area_of(r.geometry.areas[i].polygon), area_of(s.geometry.areas[i].polygon));
    }
    ASSERT_EQ(r.geometry.stairs.size(), s.geometry.stairs.size());
    for (std::size_t i = 0; i < s.geometry.stairs.size(); ++i) {
      EXPECT_EQ(r.geometry.stairs[i].name, s.geometry.stairs[i].name);
      EXPECT_EQ(area_of(r.geometry.stairs[i].polygon), area_of(s.geometry.stairs[i].polygon));
      EXPECT_EQ(r.geometry.stairs[i].up.x, s.geometry.stairs[i].up.x);
      EXPECT_EQ(r.geometry.stairs[i].up.y, s.geometry.stairs[i].up.y);
      EXPECT_EQ(r.geometry.stairs[i].up_factor, s.geometry.stairs[i].up_factor);
      EXPECT_EQ(r.geometry.stairs[i].down_factor, s.geometry.stairs[i].down_factor);
    }
    ASSERT_EQ(r.demand.size(), s.demand.size());
    for (std::size_t i = 0; i < s.demand.size(); ++i) {
      EXPECT_EQ(r.demand[i].count, s.demand[i].count);
      EXPECT_EQ(r.demand[i].flow.size(), s.demand[i].flow.size());
      for (std::size_t k = 0; k < s.demand[i].flow.size(); ++k) {
        EXPECT_EQ(r.demand[i].flow[k].end_s, s.demand[i].flow[k].end_s);
        EXPECT_EQ(r.demand[i].flow[k].per_hour, s.demand[i].flow[k].per_hour);
      }
      EXPECT_EQ(r.demand[i].routes.size(), s.demand[i].routes.size());
      EXPECT_EQ(r.demand[i].mix.size(), s.demand[i].mix.size());
    }
    EXPECT_EQ(r.model.types.size(), s.model.types.size());
    for (const PedestrianType& t : s.model.types) {
      const PedestrianType* u = r.find_type(t.name);
      ASSERT_NE(u, nullptr);
      EXPECT_EQ(u->speed.a, t.speed.a);
      EXPECT_EQ(u->radius_max, t.radius_max);
      EXPECT_EQ(u->params.use_iso, t.params.use_iso);
      EXPECT_EQ(u->params.a_mean, t.params.a_mean);
    }
    EXPECT_EQ(r.assignment.method, s.assignment.method);
    EXPECT_EQ(r.dynamic_potential.impact_percent, s.dynamic_potential.impact_percent);
    EXPECT_EQ(r.dynamic_potential.occupancy, s.dynamic_potential.occupancy);
    EXPECT_EQ(r.dynamic_potential.saturation_density, s.dynamic_potential.saturation_density);
    EXPECT_EQ(r.dynamic_potential.kernel_radius, s.dynamic_potential.kernel_radius);
    EXPECT_EQ(r.dynamic_potential.direction, s.dynamic_potential.direction);
    EXPECT_EQ(r.dynamic_potential.count_all, s.dynamic_potential.count_all);
    EXPECT_EQ(r.dynamic_potential.look_ahead_m, s.dynamic_potential.look_ahead_m);
    EXPECT_EQ(r.output.density_times_s, s.output.density_times_s);
    EXPECT_EQ(r.grid.wall_penalty, s.grid.wall_penalty);
  }
}

// A stair's `up` is stored at unit length, and expanding twice gives what expanding once gave: for
// the shipped stair with up [1, 1] (normalising 1/√2 again once moved its last bit) and for
// directions all round the circle and of lengths from 0.01 to 1e6.
TEST(Scenario, StairDirectionExpandsToAFixedPoint) {
  json j = json::parse(read_file(kScenarios / "stair-congestion.json"));
  auto up_of = [](const std::string& text) {
    return json::parse(text)["geometry"]["stairs"][0]["up"];
  };
  j["geometry"]["stairs"][0]["up"] = {1, 1};
  const std::string once = scenario_to_json(parse_scenario(j.dump(), kFile));
  const std::string twice = scenario_to_json(parse_scenario(once, kFile));
  EXPECT_EQ(up_of(twice), up_of(once));
  EXPECT_EQ(up_of(once)[0].get<double>(), up_of(once)[1].get<double>());
  EXPECT_NEAR(up_of(once)[0].get<double>(), std::sqrt(0.5), 2e-16);
  for (int k = 0; k < 360; ++k)
    for (const double length : {0.01, 0.7, 1.0, 3.0, 1e6}) {
      const double angle = k * (2.0 * 3.141592653589793 / 360.0) + 1e-3;
      j["geometry"]["stairs"][0]["up"] = {length * std::cos(angle), length * std::sin(angle)};
      const Scenario first = parse_scenario(j.dump(), kFile);
      const Vec2 up = first.geometry.stairs[0].up;
      EXPECT_NEAR(std::hypot(up.x, up.y), 1.0, 1e-15);
      EXPECT_NEAR(std::atan2(up.y, up.x), std::atan2(std::sin(angle), std::cos(angle)), 1e-14);
      const std::string expanded = scenario_to_json(first);
      ASSERT_EQ(scenario_to_json(parse_scenario(expanded, kFile)), expanded) << k << " " << length;
    }
}

// ---------------------------------------------------------------------------------------------
// Rejected input: one test per rule, each checking file name and exact pointer.

TEST(ScenarioRejects, MalformedJson) {
  const std::string reason = rejected_text("{\n  \"name\": \"x\",\n  \"geometry\": {,\n}", "/");
  EXPECT_TRUE(contains_text(reason, "line 3")) << reason;
}

TEST(ScenarioRejects, DuplicateKey) {
  const std::string text = R"({"geometry": {"walkable": [[[0,0],[1,0],[1,1]]],
    "areas": [{"name": "a", "kind": "origin", "kind": "destination", "polygon": [[0,0],[1,0],[1,1]]}]}})";
  rejected_text(text, "/geometry/areas/0/kind");
}

TEST(ScenarioRejects, WrongType) {
  json j = base();
  j["grid"] = {{"cell_size", "0.15"}};
  EXPECT_TRUE(contains_text(rejected(j, "/grid/cell_size"), "expected a number"));
  j = base();
  j["demand"] = json::object();
  rejected(j, "/demand");
  j = base();
  j["geometry"]["areas"][1]["polygon"][2] = {4, "x"};
  rejected(j, "/geometry/areas/1/polygon/2/1");
}

TEST(ScenarioRejects, MissingRequiredKey) {
  json j = base();
  j.erase("geometry");
  EXPECT_TRUE(contains_text(rejected(j, "/"), "'geometry'"));
  j = base();
  j["geometry"]["areas"][2].erase("kind");
  EXPECT_TRUE(contains_text(rejected(j, "/geometry/areas/2"), "'kind'"));
  j = base();
  j["demand"][0].erase("count");
  rejected(j, "/demand/0");  // neither count nor flow
}

TEST(ScenarioRejects, UnknownKeysWithSuggestion) {
  json j = base();
  j["gird"] = json::object();
  EXPECT_TRUE(contains_text(rejected(j, "/gird"), "did you mean 'grid'"));
  j = base();
  j["model"] = {{"parameters", {{"tau", 0.5}}}};
  EXPECT_TRUE(contains_text(rejected(j, "/model/parameters/tau"), "did you mean 'tau_s'"));
  j = base();
  j["demand"][0]["cuont"] = 3;
  rejected(j, "/demand/0/cuont");
}

// More neighbours than the model keeps (32) is an error at its pointer, not the model's exception
// when the run starts (exit 1; found by the run fuzzer with 10000); 32 itself runs.
TEST(ScenarioRejects, MoreNeighboursThanTheModelKeeps) {
  json j = base();
  j["model"] = {{"parameters", {{"neighbours", 33}}}};
  EXPECT_TRUE(contains_text(rejected(j, "/model/parameters/neighbours"), "[0, 32]"));
  j["model"] = {{"parameters", {{"neighbours", 32}}}, {"max_time_s", 1}};
  RunOptions options;
  EXPECT_NO_THROW(simulate(build_world(parse_scenario(j.dump(), kFile)), options));
}

TEST(ScenarioRejects, NumbersOutOfRange) {
  json j = base();
  j["grid"] = {{"cell_size", 0}};
  rejected(j, "/grid/cell_size");
  j = base();
  j["demand"][0]["count"] = -1;
  rejected(j, "/demand/0/count");
  j = base();
  j["demand"][0]["count"] = 2.5;
  rejected(j, "/demand/0/count");
  j = base();
  j["model"] = {{"time_step_s", 0}};
  rejected(j, "/model/time_step_s");
  j = base();
  j["dynamic_potential"] = {{"impact_percent", 150}};
  rejected(j, "/dynamic_potential/impact_percent");
  j = base();
  j["dynamic_potential"] = {{"occupancy", "cells"}};
  rejected(j, "/dynamic_potential/occupancy");
  j = base();
  j["dynamic_potential"] = {{"saturation_density", 0}};
  rejected(j, "/dynamic_potential/saturation_density");
  j = base();
  j["dynamic_potential"] = {{"count", "some"}};
  rejected(j, "/dynamic_potential/count");
  j = base();
  j["demand"][0]["mix"] = {{{"type", "M30-50"}, {"share", -0.1}}};
  rejected(j, "/demand/0/mix/0/share");
  j = base();
  j["demand"][0]["mix"] = {{{"type", "M30-50"}, {"share", 0}}, {{"type", "F30-50"}, {"share", 0}}};
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/mix"), "sum"));
  j = base();
  j["model"] = {{"types", {{{"name", "x"}, {"speed", {{"distribution", "uniform"}, {"min", 1.2}, {"max", 1.0}}}}}}};
  rejected(j, "/model/types/0/speed/max");
  j = base();
  j["demand"][0].erase("count");
  j["demand"][0]["flow"] = {{"per_hour", 100}, {"start_s", 10}, {"end_s", 5}};
  rejected(j, "/demand/0/flow/end_s");
}

TEST(ScenarioRejects, UnknownEnumValues) {
  json j = base();
  j["model"] = {{"preset", "viswalc"}};
  EXPECT_TRUE(contains_text(rejected(j, "/model/preset"), "did you mean 'viswalk'"));
  j = base();
  j["assignment"] = {{"method", "frank-wolfe"}};
  rejected(j, "/assignment/method");
  j = base();
  j["geometry"]["areas"][0]["kind"] = "start";
  rejected(j, "/geometry/areas/0/kind");
}

TEST(ScenarioRejects, SelfIntersectingOrDegeneratePolygon) {
  json j = base();
  j["geometry"]["areas"][1]["polygon"] = {{4, 0}, {5, 4}, {5, 0}, {4, 4}};  // bow tie
  EXPECT_TRUE(contains_text(rejected(j, "/geometry/areas/1/polygon"), "self-intersecting"));
  j = base();
  j["geometry"]["walkable"][0] = {{0, 0}, {5, 0}, {10, 0}};  // collinear: zero area
  rejected(j, "/geometry/walkable/0");
  j = base();
  j["geometry"]["obstacles"] = {{{1, 1}, {2, 1}}};  // two points
  rejected(j, "/geometry/obstacles/0");
  j = base();
  j["geometry"]["walkable"][0] = "POLYGON((0 0, 1 0";
  rejected(j, "/geometry/walkable/0");
}

TEST(ScenarioRejects, AreaOutsideWalkableOrInsideObstacle) {
  json j = base();
  j["geometry"]["areas"][1]["polygon"] = rect(9, 1, 11, 2);  // sticks out on the right
  EXPECT_TRUE(contains_text(rejected(j, "/geometry/areas/1/polygon"), "walkable"));
  j = base();
  j["geometry"]["obstacles"] = {rect(4.2, 1, 4.8, 2)};  // obstacle inside the intermediate area
  rejected(j, "/geometry/areas/1/polygon");
}

TEST(ScenarioRejects, DuplicateAreaNames) {
  json j = base();
  j["geometry"]["areas"][3]["name"] = "i";
  rejected(j, "/geometry/areas/3/name");
}

TEST(ScenarioRejects, UnknownAreas) {
  json j = base();
  j["demand"][0]["origin"] = "0";
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/origin"), "did you mean 'o'"));
  j = base();
  j["demand"][0]["routes"] = {{{"areas", {"j", "d"}}, {"share", 1}}};
  rejected(j, "/demand/0/routes/0/areas/0");
}

TEST(ScenarioRejects, AreasOfTheWrongKind) {
  json j = base();
  j["demand"][0]["destination"] = "i";  // intermediate, not a destination
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/destination"), "intermediate"));
  j = base();
  j["demand"][0]["origin"] = "m";
  rejected(j, "/demand/0/origin");
  j = base();
  j["demand"][0]["routes"] = {{{"areas", {"m", "d"}}, {"share", 1}}};  // measurement is no waypoint
  rejected(j, "/demand/0/routes/0/areas/0");
  j = base();
  j["demand"][0]["routes"] = {{{"areas", {"i"}}, {"share", 1}}};  // must end at the destination
  rejected(j, "/demand/0/routes/0/areas/0");
}

TEST(ScenarioRejects, UnknownPedestrianType) {
  json j = base();
  j["demand"][0]["mix"] = {{{"type", "M30-50"}, {"share", 1}}, {{"type", "M31-50"}, {"share", 1}}};
  rejected(j, "/demand/0/mix/1/type");
  j["demand"][0]["mix"][1]["type"] = "f30-50";  // a case slip suggests the right type
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/mix/1/type"), "did you mean 'F30-50'"));
  j = base();
  j["model"] = {{"types", {{{"name", "new"}}}}};  // a new type needs a speed
  rejected(j, "/model/types/0");
}

TEST(ScenarioRejects, UnreachableDestination) {
  json j = base();
  j["geometry"]["obstacles"] = {rect(6, 0, 6.3, 4)};  // wall across the room, no door
  j["geometry"]["areas"][3]["polygon"] = rect(3, 0, 3.5, 4);  // keep the measurement area clear
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/destination"), "cannot be reached"));
  // A door of one cell is enough.
  j["geometry"]["obstacles"] = {rect(6, 0, 6.3, 1.7), rect(6, 2.3, 6.3, 4)};
  EXPECT_NO_THROW(parse_scenario(j.dump(), kFile));
}

TEST(ScenarioRejects, UnreachableRouteLeg) {
  // The intermediate area lies in a second, disconnected room: the first leg cannot be walked.
  json j = base();
  j["geometry"]["walkable"].push_back(rect(20, 0, 24, 4));
  j["geometry"]["areas"][1]["polygon"] = rect(21, 1, 23, 3);
  j["demand"][0]["routes"] = {{{"areas", {"i", "d"}}, {"share", 1}}};
  rejected(j, "/demand/0/routes/0/areas/0");
  // Direct group to the same destination is fine.
  j["demand"][0].erase("routes");
  EXPECT_NO_THROW(parse_scenario(j.dump(), kFile));
}

// ---------------------------------------------------------------------------------------------
// CLI

struct CliResult {
  int status = -1;
  std::string out, err;
};

CliResult run_validate(const std::filesystem::path& scenario, const std::string& flags = "") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path out = dir / ("pedroute-validate-" + tag + ".out");
  const std::filesystem::path err = dir / ("pedroute-validate-" + tag + ".err");
  const std::string cmd = std::string("'") + PEDROUTE_CLI + "' validate " + flags + " '" + scenario.string() + "' >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  CliResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

TEST(ValidateCommand, GoodFileExitsZeroWithSummary) {
  const CliResult r = run_validate(kScenarios / "case-study.json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // The walkable area is 56 × 16 minus four 0.3 m walls plus their doors (2 of w_s, 4 of w_d).
  const CaseStudyDimensions d;
  const double walkable = 56.0 * 16.0 - 4 * 0.3 * 16.0 + 0.3 * (2 * d.door_single_m + 4 * d.door_double_m);
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.2f m²", walkable);
  EXPECT_TRUE(contains_text(r.out, expected)) << r.out << " expected " << expected;
  EXPECT_TRUE(contains_text(r.out, "128.40 m²")) << r.out;
  EXPECT_TRUE(contains_text(r.out, "door-x30-y5")) << r.out;
}

TEST(ValidateCommand, ExpandPrintsTheScenarioWithDefaults) {
  const CliResult r = run_validate(kScenarios / "l-corner.json", "--expand");
  EXPECT_EQ(r.status, 0) << r.err;
  const Scenario from_cli = parse_scenario(r.out, "expanded");
  EXPECT_EQ(r.out, scenario_to_json(load_scenario(kScenarios / "l-corner.json")));
  EXPECT_EQ(from_cli.demand[0].count, 20);  // RiMEA test 6: 20 pedestrians
  EXPECT_TRUE(contains_text(r.out, "\"cell_size\": 0.15"));  // a default made explicit
}

TEST(ValidateCommand, BadFileExitsTwoWithMessageOnStderr) {
  json j = base();
  j["demand"][0]["count"] = -3;
  const std::filesystem::path bad =
      std::filesystem::temp_directory_path() / ("pedroute-bad-" + std::to_string(::getpid()) + ".json");
  write_file_atomically(bad, j.dump(2));
  const CliResult r = run_validate(bad);
  std::filesystem::remove(bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains_text(r.err, "error: " + bad.string() + ": /demand/0/count: ")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(ValidateCommand, MissingFileExitsTwo) {
  const CliResult r = run_validate("/nonexistent/pedroute/scenario.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains_text(r.err, "/nonexistent/pedroute/scenario.json")) << r.err;
}

}  // namespace
}  // namespace pedroute

namespace pedroute {
namespace {

// Destination sets, flow periods and timetables in the file format.
json two_exits() {
  json j = base();
  j["geometry"]["areas"].push_back({{"name", "d2"}, {"kind", "destination"}, {"polygon", rect(0, 3.5, 2, 4)}});
  j["geometry"]["areas"][0]["polygon"] = rect(0, 0, 2, 3);
  j["demand"][0]["destination"] = {"d", "d2"};
  return j;
}

TEST(ScenarioDemandOverTime, SetsPeriodsAndTimetablesParseAndRoundTrip) {
  json j = two_exits();
  j["demand"][0].erase("count");
  j["demand"][0]["flow"] = json::parse(R"([{"per_hour": 600, "end_s": 60}, {"per_hour": 1200, "start_s": 60, "end_s": 90}])");
  j["demand"].push_back(json::parse(R"({"name": "train", "origin": "o", "destination": "d",
                                        "timetable": [{"time_s": 120, "count": 40}, {"time_s": 300, "count": 25}]})"));
  const Scenario s = parse_scenario(j.dump(), kFile);
  EXPECT_EQ(s.demand[0].destinations, (std::vector<std::string>{"d", "d2"}));
  ASSERT_EQ(s.demand[0].flow.size(), 2u);
  EXPECT_EQ(s.demand[0].flow[1].start_s, 60.0);
  EXPECT_EQ(scheduled_departures(s.demand[0]).size(), 10u + 10u);
  ASSERT_EQ(s.demand[1].timetable.size(), 2u);
  EXPECT_EQ(s.demand[1].timetable[1].count, 25);
  const Scenario r = parse_scenario(scenario_to_json(s), kFile);
  EXPECT_EQ(r.demand[0].destinations, s.demand[0].destinations);
  EXPECT_EQ(r.demand[0].flow.size(), 2u);
  EXPECT_EQ(scheduled_departures(r.demand[1]), scheduled_departures(s.demand[1]));
}

TEST(ScenarioDemandOverTime, ErrorsNameThePointer) {
  json j = two_exits();
  j["demand"][0]["destination"] = {"d", "i"};
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/destination/1"), "intermediate"));
  j["demand"][0]["destination"] = {"d", "d"};
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/destination/1"), "twice"));
  j["demand"][0]["destination"] = json::array();
  rejected(j, "/demand/0/destination");
  j = two_exits();
  j["demand"][0]["routes"] = {{{"areas", {"i", "m"}}, {"share", 1}}};  // must end at one of the set
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/routes/0/areas/1"), "one of the group's destinations"));
  j = base();
  j["demand"][0]["timetable"] = {{{"time_s", 5}, {"count", 3}}};  // count and timetable
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0"), "exactly one"));
  j["demand"][0].erase("count");
  j["demand"][0]["timetable"][0]["count"] = -1;
  rejected(j, "/demand/0/timetable/0/count");
  j = base();
  j["demand"][0].erase("count");
  j["demand"][0]["flow"] = json::parse(R"([{"per_hour": 600, "end_s": 60}, {"per_hour": 60, "start_s": 30, "end_s": 90}])");
  EXPECT_TRUE(contains_text(rejected(j, "/demand/0/flow/1"), "overlaps"));
}

// ---------------------------------------------------------------------------------------------
// Stairs

TEST(ScenarioStairs, ParseTheirDirectionAndFactors) {
  const Scenario s = parse_scenario(full().dump(), kFile);
  ASSERT_EQ(s.geometry.stairs.size(), 1u);
  const Stair& st = s.geometry.stairs[0];
  EXPECT_EQ(st.name, "flight");
  EXPECT_DOUBLE_EQ(st.up.x, 0.6);  // (3, 4) normalised
  EXPECT_DOUBLE_EQ(st.up.y, 0.8);
  EXPECT_EQ(st.up_factor, 0.45);
  EXPECT_EQ(st.down_factor, 0.6);
  EXPECT_DOUBLE_EQ(area_of(st.polygon), 6.0);
}

TEST(ScenarioStairs, BadStairsAreRejectedAtTheirPointer) {
  const json stair = {{"name", "s"}, {"polygon", rect(6, 0, 7, 4)}, {"up", {1, 0}}, {"speed_factor_up", 0.5}, {"speed_factor_down", 0.6}};
  auto with = [&](const std::function<void(json&)>& change) {
    json j = base();
    j["geometry"]["stairs"] = {stair};
    change(j["geometry"]["stairs"][0]);
    return j;
  };
  EXPECT_TRUE(contains_text(rejected(with([](json& s) { s["speed_factor_up"] = 0; }), "/geometry/stairs/0/speed_factor_up"), "(0, 1]"));
  EXPECT_TRUE(contains_text(rejected(with([](json& s) { s["speed_factor_down"] = 1.2; }), "/geometry/stairs/0/speed_factor_down"), "(0, 1]"));
  EXPECT_TRUE(contains_text(rejected(with([](json& s) { s["up"] = {0, 0}; }), "/geometry/stairs/0/up"), "length"));
  EXPECT_TRUE(contains_text(rejected(with([](json& s) { s.erase("up"); }), "/geometry/stairs/0"), "up"));
  EXPECT_TRUE(contains_text(rejected(with([](json& s) { s["polygon"] = rect(6, 0, 7, 9); }), "/geometry/stairs/0/polygon"), "outside"));
  json twice = base();
  twice["geometry"]["stairs"] = {stair, stair};
  EXPECT_TRUE(contains_text(rejected(twice, "/geometry/stairs/1/name"), "twice"));
}

TEST(ScenarioStairs, StairsBuiltInCodeAreCheckedLikeFiles) {
  Scenario s = parse_scenario(full().dump(), kFile);
  auto pointer_of = [](const Scenario& bad) {
    try {
      validate(bad);
    } catch (const ScenarioError& e) {
      return e.pointer();
    }
    return std::string("accepted");
  };
  Scenario zero = s;
  zero.geometry.stairs[0].up_factor = 0.0;
  EXPECT_EQ(pointer_of(zero), "/geometry/stairs/0/speed_factor_up");
  Scenario unnormalised = s;
  unnormalised.geometry.stairs[0].up = {3, 4};
  EXPECT_EQ(pointer_of(unnormalised), "/geometry/stairs/0/up");
  Scenario twice = s;
  twice.geometry.stairs.push_back(twice.geometry.stairs[0]);
  EXPECT_EQ(pointer_of(twice), "/geometry/stairs/1/name");
  EXPECT_EQ(pointer_of(s), "accepted");
}

}  // namespace
}  // namespace pedroute
