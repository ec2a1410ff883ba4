// Cost of the route generator (docs/perf-routes.md) on the case study (scenarios/case-study.json):
// the whole generate_routes (7 distance maps, 3 slice graphs, 6 outlines), and its parts.
#include <benchmark/benchmark.h>

#include "scenario/scenario.hpp"
#include "routes/route_generator.hpp"
#include "routes/slice_graph.hpp"

namespace pedroute {
namespace {

struct CaseStudy {
  Scenario scenario = load_scenario(std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/case-study.json");
  Grid grid = rasterise(scenario.geometry, scenario.grid.cell_size);
  std::vector<double> speed;
  CaseStudy() {
    const auto walls = wall_segments(scenario.geometry);
    speed = static_field_speed(grid, walls, scenario.grid);
  }
};

const CaseStudy& case_study() {
  static const CaseStudy cs;  // loaded once per benchmark binary run
  return cs;
}

void BM_GenerateRoutesGeodesic(benchmark::State& state) {
  const CaseStudy& cs = case_study();
  for (auto _ : state) {
    const RouteSet r = generate_routes(cs.scenario.geometry, cs.grid, cs.scenario.routes);
    benchmark::DoNotOptimize(r.routes.size());
  }
  state.counters["cells"] = cs.grid.spec.size();
}
BENCHMARK(BM_GenerateRoutesGeodesic)->Unit(benchmark::kMillisecond);

void BM_GenerateRoutesWallPenalty(benchmark::State& state) {
  const CaseStudy& cs = case_study();
  RouteGeneratorOptions options;
  options.speed = cs.speed;
  for (auto _ : state) {
    const RouteSet r = generate_routes(cs.scenario.geometry, cs.grid, cs.scenario.routes, options);
    benchmark::DoNotOptimize(r.routes.size());
  }
}
BENCHMARK(BM_GenerateRoutesWallPenalty)->Unit(benchmark::kMillisecond);

// One level's parts: the distance map to the destination, its slice graph and decisions.
void BM_DestinationDistanceMap(benchmark::State& state) {
  const CaseStudy& cs = case_study();
  const std::vector<int> dest = cells_in(cs.grid, cs.scenario.geometry.find_area("destination")->polygon);
  for (auto _ : state) benchmark::DoNotOptimize(fast_marching(cs.grid, dest).data());
}
BENCHMARK(BM_DestinationDistanceMap)->Unit(benchmark::kMillisecond);

void BM_SliceGraphAndDecisions(benchmark::State& state) {
  const CaseStudy& cs = case_study();
  const std::vector<int> dest = cells_in(cs.grid, cs.scenario.geometry.find_area("destination")->polygon);
  const std::vector<double> d = fast_marching(cs.grid, dest);
  for (auto _ : state) {
    const auto graph = routes_detail::build_slice_graph(cs.grid.spec, d, 0.25);
    benchmark::DoNotOptimize(routes_detail::find_decisions(graph, 8).size());
  }
}
BENCHMARK(BM_SliceGraphAndDecisions)->Unit(benchmark::kMillisecond);

void BM_AreaOutline(benchmark::State& state) {
  const CaseStudy& cs = case_study();
  const RouteSet r = generate_routes(cs.scenario.geometry, cs.grid, cs.scenario.routes);
  const IntermediateArea& a = r.areas.front();
  for (auto _ : state) benchmark::DoNotOptimize(cells_outline(cs.scenario.geometry, cs.grid, a.cells).size());
  state.counters["area_cells"] = static_cast<double>(a.cells.size());
}
BENCHMARK(BM_AreaOutline)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pedroute
