// Scenarios from WKT (scenario/scenario_wkt.hpp, the Python Scenario.from_wkt): the WKT reader for
// POLYGON and MULTIPOLYGON (geometry.hpp) keeps the coordinates exactly, holes as holes; the scenario
// built from WKT is the one the equivalent file describes; bad WKT and bad areas name pointer and reason.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "geometry/geometry.hpp"
#include "scenario/scenario_error.hpp"
#include "scenario/scenario_wkt.hpp"

namespace pedroute {
namespace {

TEST(WktReader, PolygonAndMultiPolygonWithHoles) {
  const std::vector<Polygon> one = polygons_from_wkt("  polygon((0 0, 10 0, 10 4, 0 4, 0 0), (5.5 1, 6 1, 6 3, 5.5 3, 5.5 1))");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].outer.size(), 4u);  // the closing point is not repeated
  ASSERT_EQ(one[0].holes.size(), 1u);
  EXPECT_DOUBLE_EQ(area_of(one[0]), 40.0 - 1.0);
  const std::vector<Polygon> two =
      polygons_from_wkt("MULTIPOLYGON(((0 0, 0.1 0, 0.1 0.3, 0 0.3, 0 0)), ((2 2, 3 2, 3 3, 2 3, 2 2)))");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(area_of(two[0]), 0.1 * 0.3);
  EXPECT_DOUBLE_EQ(area_of(two[1]), 1.0);
  // Decimal text is read as strtod reads it: 0.1 is the double 0.1, not a neighbour.
  bool has_tenth = false;
  for (Vec2 p : two[0].outer) has_tenth |= p.x == 0.1 && (p.y == 0.0 || p.y == 0.3);
  EXPECT_TRUE(has_tenth);
}

TEST(WktReader, RejectsOtherTypesEmptyAndMalformedText) {
  auto reason = [](const std::string& wkt) {
    try {
      polygons_from_wkt(wkt);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason("LINESTRING(0 0, 1 1)").find("expected POLYGON or MULTIPOLYGON"), std::string::npos);
  EXPECT_NE(reason("").find("expected POLYGON or MULTIPOLYGON"), std::string::npos);
  EXPECT_NE(reason("MULTIPOLYGON EMPTY").find("empty"), std::string::npos);
  EXPECT_NE(reason("POLYGON EMPTY").find("empty"), std::string::npos);
  EXPECT_NE(reason("POLYGON((0 0, 1 0").find("invalid WKT"), std::string::npos);
  EXPECT_NE(reason("POLYGON((0 0, 1 0, 1 1, 0 0)) trailing").find("invalid WKT"), std::string::npos);
  EXPECT_NE(reason("POLYGON((0 0, x 0, 1 1, 0 0))").find("invalid WKT"), std::string::npos);
}

WktGeometry two_rooms() {
  WktGeometry g;
  g.walkable = "MULTIPOLYGON(((0 0, 5 0, 5 6, 0 6, 0 0)), ((5 0, 20 0, 20 6, 5 6, 5 0), (8 2, 12 2, 12 4, 8 4, 8 2)))";
  g.areas = {{.name = "start", .kind = "origin", .wkt = "POLYGON((0 0, 2 0, 2 6, 0 6, 0 0))"},
             {.name = "end", .kind = "destination", .wkt = "MULTIPOLYGON(((18 0, 20 0, 20 6, 18 6, 18 0)))"}};
  g.lines = {{.name = "mid", .segment = {{10, 0}, {10, 2}}}};
  return g;
}

TEST(ScenarioFromWkt, IsTheScenarioTheEquivalentFileDescribes) {
  const Scenario s = scenario_from_wkt(two_rooms(), R"({"name": "two", "demand": [{"origin": "start",
      "destination": "end", "count": 5}]})", "<wkt>");
  const Scenario file = parse_scenario(R"json({"name": "two", "geometry": {
      "walkable": ["POLYGON((0 0, 5 0, 5 6, 0 6, 0 0))",
                   "POLYGON((5 0, 20 0, 20 6, 5 6, 5 0), (8 2, 12 2, 12 4, 8 4, 8 2))"],
      "areas": [{"name": "start", "kind": "origin", "polygon": "POLYGON((0 0, 2 0, 2 6, 0 6, 0 0))"},
                {"name": "end", "kind": "destination", "polygon": "POLYGON((18 0, 20 0, 20 6, 18 6, 18 0))"}],
      "lines": [{"name": "mid", "from": [10, 0], "to": [10, 2]}]},
      "demand": [{"origin": "start", "destination": "end", "count": 5}]})json", "<file>");
  EXPECT_EQ(scenario_to_json(s), scenario_to_json(file));
  EXPECT_FALSE(is_walkable(s.geometry, {10.0, 3.0}));  // the hole is an obstacle
  EXPECT_TRUE(is_walkable(s.geometry, {10.0, 5.0}));
}

ScenarioError error_of(const WktGeometry& g, const std::string& sections = "{}") {
  try {
    scenario_from_wkt(g, sections, "<wkt>");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return ScenarioError("", "", "");
}

TEST(ScenarioFromWkt, ErrorsNameThePointerAndTheReason) {
  WktGeometry g = two_rooms();
  g.walkable = "POLYGON((0 0, 20 0";
  EXPECT_EQ(error_of(g).pointer(), "/geometry/walkable");
  EXPECT_NE(error_of(g).reason().find("invalid WKT"), std::string::npos);
  g = two_rooms();
  g.obstacles = {"POLYGON((1 1, 2 1, 2 2, 1 1))", "POINT(3 3)"};
  EXPECT_EQ(error_of(g).pointer(), "/geometry/obstacles/1");
  g = two_rooms();
  g.areas[1].wkt = "MULTIPOLYGON(((18 0, 20 0, 20 3, 18 0)), ((18 3, 20 3, 20 6, 18 3)))";
  EXPECT_EQ(error_of(g).pointer(), "/geometry/areas/1/polygon");
  EXPECT_NE(error_of(g).reason().find("must be one polygon"), std::string::npos);
  g = two_rooms();
  g.areas[0].kind = "orign";
  EXPECT_EQ(error_of(g).pointer(), "/geometry/areas/0/kind");
  EXPECT_NE(error_of(g).reason().find("did you mean 'origin'"), std::string::npos);
  EXPECT_EQ(error_of(two_rooms(), R"({"geometry": {}})").pointer(), "/geometry");
  EXPECT_EQ(error_of(two_rooms(), "[1]").pointer(), "");
  EXPECT_EQ(error_of(two_rooms(), "[1]").file(), "<wkt>");
}

}  // namespace
}  // namespace pedroute
