// Large scenarios (grids, density lattices) are refused before anything is allocated, with the file,
// the pointer, the cells, the bytes and a cell size that fits — and that cell size does fit while one millimetre less does
// not. Grids past 2^31 cells (more than int indices address) and coordinates near the largest
// double are clean errors, not crashes.
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "field/grid_size.hpp"
#include "field/reachable_cells.hpp"
#include "field/distance_field.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {
namespace {

using json = nlohmann::ordered_json;

json rect(double x0, double y0, double x1, double y1) {
  return json::array({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// A square hall of side `side` metres, origin and destination in opposite corners.
json hall(double side) {
  json j;
  j["geometry"]["walkable"] = json::array({rect(0, 0, side, side)});
  j["geometry"]["areas"] = json::array(
      {{{"name", "o"}, {"kind", "origin"}, {"polygon", rect(0, 0, 10, 10)}},
       {{"name", "d"}, {"kind", "destination"}, {"polygon", rect(side - 10, side - 10, side, side)}}});
  j["demand"] = json::array({{{"origin", "o"}, {"destination", "d"}, {"count", 1}}});
  return j;
}

ScenarioError error_of(const json& j) {
  try {
    parse_scenario(j.dump(), "big.json");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return ScenarioError("", "", "");
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(GridLimits, HundredKilometreSquareIsRefusedWithACellSizeThatFits) {
  const ScenarioError e = error_of(hall(100'000));
  EXPECT_EQ(e.file(), "big.json");
  EXPECT_EQ(e.pointer(), "/grid/cell_size");
  EXPECT_TRUE(has(e.reason(), "666667 x 666667")) << e.reason();
  EXPECT_TRUE(has(e.reason(), "cannot index")) << e.reason();  // 4.4e11 cells: past 2^31
}

TEST(GridLimits, MemoryLimitNamesBytesAndTheCellSizeThatFits) {
  json j = hall(300);
  j["grid"]["memory_limit_mb"] = 100;
  const ScenarioError e = error_of(j);
  EXPECT_EQ(e.pointer(), "/grid/cell_size");
  // 2000 x 2000 cells at 0.15 m, one destination field: (9 + 17 + 23) bytes per cell.
  EXPECT_TRUE(has(e.reason(), "2000 x 2000 = 4000000 cells")) << e.reason();
  EXPECT_TRUE(has(e.reason(), fmt::format("({} bytes", 4000000LL * 49))) << e.reason();
  EXPECT_TRUE(has(e.reason(), "memory limit of 100 MB")) << e.reason();
  const std::size_t at = e.reason().find("a cell size of ");
  ASSERT_NE(at, std::string::npos) << e.reason();
  const double fits = std::stod(e.reason().substr(at + 15));
  j["grid"]["cell_size"] = fits;
  EXPECT_NO_THROW(parse_scenario(j.dump(), "big.json"));
  j["grid"]["cell_size"] = fits - 0.001;
  EXPECT_THROW(parse_scenario(j.dump(), "big.json"), ScenarioError);
}

TEST(GridLimits, PastTwoToTheThirtyOneCellsIsRefusedWhateverTheMemoryLimit) {
  json j = hall(10'000);  // 66667^2 = 4.4e9 cells of 0.15 m
  j["grid"]["memory_limit_mb"] = 1e12;
  EXPECT_TRUE(has(error_of(j).reason(), "more than 2^31 cells")) << error_of(j).reason();
  // At the edge: 46340^2 = 2 147 395 600 padded cells fit below 2^31, 46341^2 = 2 147 488 281 do not.
  EXPECT_TRUE(grid_is_addressable({46'340 - 4, 46'340 - 4}));
  EXPECT_FALSE(grid_is_addressable({46'341 - 4, 46'341 - 4}));
}

TEST(GridLimits, DynamicPotentialGridIsCheckedToo) {
  json j = hall(200);
  j["dynamic_potential"]["cell_size"] = 0.001;  // 2e5 x 2e5 cells
  EXPECT_EQ(error_of(j).pointer(), "/dynamic_potential/cell_size");
}

// The density maps' lattice (16 B per point and map, one map per density time) is refused at its
// pointer before a run allocates it (found by the run fuzzer: 1 mm over the case study asked for
// 29 GB), with a lattice that fits, and that fits while one millimetre less does not.
TEST(GridLimits, DensityLatticeIsCheckedWithALatticeThatFits) {
  json j = hall(100);
  j["grid"]["memory_limit_mb"] = 100;
  j["output"]["density_times_s"] = {10, 20};
  j["output"]["density"]["lattice_m"] = 0.01;
  const ScenarioError e = error_of(j);
  EXPECT_EQ(e.pointer(), "/output/density/lattice_m");
  EXPECT_TRUE(has(e.reason(), "10000 x 10000 = 100000000 points of 0.01 m")) << e.reason();
  EXPECT_TRUE(has(e.reason(), "3.2 GB for 2 map(s)")) << e.reason();  // 1e8 x 16 B x 2
  const std::size_t at = e.reason().find("a lattice of ");
  ASSERT_NE(at, std::string::npos) << e.reason();
  const double fits = std::stod(e.reason().substr(at + 13));
  j["output"]["density"]["lattice_m"] = fits;
  EXPECT_NO_THROW(parse_scenario(j.dump(), "big.json"));
  j["output"]["density"]["lattice_m"] = fits - 0.001;
  EXPECT_EQ(error_of(j).pointer(), "/output/density/lattice_m");
}

TEST(GridLimits, CoordinatesNearTheLargestDoubleAreAnErrorAtThePoint) {
  json j = hall(100);
  j["geometry"]["walkable"][0] = rect(0, 0, 1e308, 1e308);
  const ScenarioError e = error_of(j);
  EXPECT_EQ(e.pointer(), "/geometry/walkable/0/1/0");
  EXPECT_TRUE(has(e.reason(), "too large")) << e.reason();
  j["geometry"]["walkable"][0] = "POLYGON((0 0, 1e300 0, 1e300 1e300, 0 0))";
  EXPECT_EQ(error_of(j).pointer(), "/geometry/walkable/0");
  // A number a double cannot hold is an error at its place in the file.
  std::string text = hall(100).dump();
  text.replace(text.find("[100.0,100.0]"), 13, "[1e999,100.0]");
  try {
    parse_scenario(text, "big.json");
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& err) {
    EXPECT_EQ(err.pointer(), "/geometry/walkable/0/2/0") << err.what();
    EXPECT_TRUE(has(err.reason(), "1e999")) << err.what();
  }
}

// The flood fill reachability uses is finite exactly where Fast Marching from the same cells is.
TEST(ReachableCells, SameCellsAsFiniteFastMarching) {
  Grid grid;
  grid.spec = {0.0, 0.0, 1.0, 61, 47};
  grid.walkable.assign(static_cast<std::size_t>(grid.spec.size()), 1);
  std::uint32_t state = 12345u;  // a maze of random walls, ~35 % blocked
  for (auto& w : grid.walkable) {
    state = state * 1664525u + 1013904223u;
    w = (state >> 24) % 100 < 35 ? 0 : 1;
  }
  const std::vector<int> sources{grid.spec.index(30, 23), grid.spec.index(3, 40)};
  const std::vector<std::uint8_t> reached = reachable_cells(grid, sources);
  const std::vector<double> t = fast_marching(grid, sources, {.order = 1});
  int finite = 0;
  for (int c = 0; c < grid.spec.size(); ++c) {
    EXPECT_EQ(reached[c] != 0, std::isfinite(t[c])) << c;
    finite += std::isfinite(t[c]);
  }
  EXPECT_GT(finite, 20);                    // the maze is not trivial either way
  EXPECT_LT(finite, grid.spec.size() / 2);
}

}  // namespace
}  // namespace pedroute
