// Fast Marching kernel throughput (cells/s) on open and obstructed grids, first vs second order;
// the static field's wall-penalty speed map with and without the narrow-passage rule (its passage
// clearance is the extra work), against one Fast Marching solve of the same grid.
#include <benchmark/benchmark.h>

#include "field/distance_field.hpp"
#include "field/grid.hpp"

namespace pedroute {
namespace {

Geometry hall(double size, bool obstacles) {
  Geometry g;
  g.walkable.push_back({{{0, 0}, {size, 0}, {size, size}, {0, size}}, {}});
  if (obstacles) {
    g.obstacles.push_back({{{0.3 * size, 0}, {0.32 * size, 0}, {0.32 * size, 0.4 * size}, {0.3 * size, 0.4 * size}}, {}});
    g.obstacles.push_back({{{0.6 * size, 0.5 * size}, {0.62 * size, 0.5 * size}, {0.62 * size, size}, {0.6 * size, size}}, {}});
  }
  return g;
}

void BM_FastMarching(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int order = static_cast<int>(state.range(1));
  const Grid grid = rasterise(hall(n * 0.1, true), 0.1);
  const int source = grid.spec.index(1, n / 2);
  FastMarchingOptions options;
  options.order = order;
  for (auto _ : state) benchmark::DoNotOptimize(fast_marching(grid, std::span<const int>(&source, 1), options));
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(grid.spec.size()) * state.iterations(),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FastMarching)->Args({100, 2})->Args({373, 2})->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond);

void BM_DirectionSample(benchmark::State& state) {
  const Grid grid = rasterise(hall(40.0, true), 0.15);
  const Polygon target{{{39, 0}, {40, 0}, {40, 40}, {39, 40}}, {}};
  const DistanceField field = distance_to(grid, target);
  double x = 0.5;
  for (auto _ : state) {
    x = x > 38.0 ? 0.5 : x + 0.37;
    benchmark::DoNotOptimize(field.direction({x, 0.61 * x}));
  }
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DirectionSample);

// The map every static field of a scenario shares, built once per scenario, on `g` at 0.15 m: with
// `rule` the narrow-passage rule (wall distance to 2δ and the passage clearance), else the penalty
// everywhere (wall distance to δ only).
void penalty_map(benchmark::State& state, const Geometry& g, bool rule) {
  const Grid grid = rasterise(g, 0.15);
  const std::vector<Segment> walls = wall_segments(g);
  WallPenalty penalty;
  penalty.in_narrow_passages = !rule;
  for (auto _ : state) benchmark::DoNotOptimize(wall_penalty_speed(grid, walls, penalty));
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(grid.spec.size()) * state.iterations(),
                                                 benchmark::Counter::kIsRate);
}

// Hall n × n m with two thin walls; arg 1: 0 penalty everywhere, 1 the rule.
void BM_WallPenaltySpeed(benchmark::State& state) {
  penalty_map(state, hall(static_cast<double>(state.range(0)), true), state.range(1) == 1);
}
BENCHMARK(BM_WallPenaltySpeed)->Args({40, 0})->Args({40, 1})->Args({150, 0})->Args({150, 1})->Unit(benchmark::kMillisecond);

// The rule's worst case: nothing but narrow corridors, so every crest cell follows its crest. A
// 40 m × 40 m floor cut by 0.3 m walls into 1 m corridors 38 m long (30 of them).
void BM_WallPenaltySpeedCorridors(benchmark::State& state) {
  Geometry g;
  g.walkable.push_back({{{0, 0}, {40, 0}, {40, 40}, {0, 40}}, {}});
  for (double x = 1.0; x + 0.3 < 40.0; x += 1.3) g.obstacles.push_back({{{x, 1}, {x + 0.3, 1}, {x + 0.3, 39}, {x, 39}}, {}});
  penalty_map(state, g, state.range(0) == 1);
}
BENCHMARK(BM_WallPenaltySpeedCorridors)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Many walls: a 150 m × 150 m hall (1 M cells at 0.15 m) with a forest of square pillars 0.5 m wide
// every `arg` m, 4 segments each (arg 3: 2500 pillars, 10 000 segments; arg 6: 625 pillars), with the
// narrow-passage rule. The wall distance looks up nearby segments only, so the cost should follow the
// cells, not cells × segments.
Geometry pillar_hall(double pitch) {
  Geometry g;
  g.walkable.push_back({{{0, 0}, {150, 0}, {150, 150}, {0, 150}}, {}});
  for (double x = 1.0; x + 0.5 < 150.0; x += pitch)
    for (double y = 1.0; y + 0.5 < 150.0; y += pitch)
      g.obstacles.push_back({{{x, y}, {x + 0.5, y}, {x + 0.5, y + 0.5}, {x, y + 0.5}}, {}});
  return g;
}

void BM_WallPenaltySpeedPillars(benchmark::State& state) {
  const Geometry g = pillar_hall(static_cast<double>(state.range(0)));
  state.counters["segments"] = static_cast<double>(wall_segments(g).size());
  penalty_map(state, g, true);
}
BENCHMARK(BM_WallPenaltySpeedPillars)->Arg(6)->Arg(3)->Unit(benchmark::kMillisecond);

// The walkable region's polygon algebra on the same pillar forests (wall_segments builds it once):
// what a command with thousands of obstacles still spends per region (docs/performance.md).
void BM_WallSegmentsPillars(benchmark::State& state) {
  const Geometry g = pillar_hall(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(wall_segments(g));
  state.counters["obstacles"] = static_cast<double>(g.obstacles.size());
}
BENCHMARK(BM_WallSegmentsPillars)->Arg(12)->Arg(6)->Arg(3)->Unit(benchmark::kMillisecond);

// One Fast Marching solve on the same grids, for the ratio.
void BM_FastMarchingHall(benchmark::State& state) {
  const Grid grid = rasterise(hall(static_cast<double>(state.range(0)), true), 0.15);
  const int source = grid.spec.index(1, grid.spec.ny / 2);
  for (auto _ : state) benchmark::DoNotOptimize(fast_marching(grid, std::span<const int>(&source, 1), {}));
}
BENCHMARK(BM_FastMarchingHall)->Arg(40)->Arg(150)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pedroute
