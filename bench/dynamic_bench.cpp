// Cost of the dynamic potential (spec §7) on the case-study geometry (docs/perf-dynamic.md):
// update() with 321 pedestrians in the origin area, and the per-step direction() lookups.
#include <cmath>

#include <benchmark/benchmark.h>

#include "dynamic/dynamic_potential.hpp"
#include "roca2014/case_study.hpp"

namespace pedroute {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

// The reconstructed case study at the spec's starting door widths (1.2 m / 1.0 m).
Geometry case_study() { return case_study_scenario({1.2, 1.0}).geometry; }

struct Fixture {
  Geometry geometry = case_study();
  Polygon destination = rect(54, 0, 56, 16);
  GridSettings grid;
  DistanceField static_field;
  std::vector<int> id, dest;
  std::vector<Vec2> pos, vel;
  std::vector<double> v0, radius;

  explicit Fixture(int count) {
    const Grid g = rasterise(geometry, grid.cell_size);
    const auto speed = static_field_speed(g, wall_segments(geometry), grid);
    FastMarchingOptions opt;
    opt.speed = speed;
    static_field = distance_to(g, destination, opt);
    // 321 pedestrians on a 0.63 m lattice in the origin [0, 8.025] × [0, 16] (2.5 P/m²), walking
    // towards the goal with speeds 1.0–1.6 m/s.
    const int cols = 12;
    for (int k = 0; k < count; ++k) {
      const Vec2 p{0.33 + 0.66 * (k % cols), 0.3 + 0.6 * (k / cols)};
      const double s = 1.0 + 0.6 * ((k * 37) % 100) / 100.0;
      id.push_back(k);
      dest.push_back(0);
      pos.push_back(p);
      vel.push_back(s * static_field.direction(p));
      v0.push_back(s);
      radius.push_back(0.2 + 0.05 * ((k * 13) % 10) / 10.0);
    }
  }
  AgentsView view() const {
    AgentsView a;
    a.id = id;
    a.position = pos;
    a.velocity = vel;
    a.v0 = v0;
    a.radius = radius;
    a.destination = dest;
    return a;
  }
};

void BM_DynamicUpdate(benchmark::State& state) {
  const Fixture f(static_cast<int>(state.range(0)));
  DynamicPotentialSettings settings;
  settings.cell_size = static_cast<double>(state.range(1)) / 100.0;
  const DynamicPotentialSetup setup = dynamic_potential_setup(f.geometry, f.destination, settings, f.grid);
  DynamicPotential dp(setup, f.static_field);
  const AgentsView view = f.view();
  for (auto _ : state) {
    dp.update(view, 0);
    benchmark::DoNotOptimize(dp.travel_time().values().data());
  }
  int walkable = 0;
  for (auto w : dp.grid().walkable) walkable += w;
  state.counters["cells"] = walkable;
  state.counters["cells/s"] = benchmark::Counter(walkable, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DynamicUpdate)->Args({321, 30})->Args({0, 30})->Args({321, 15})->Unit(benchmark::kMillisecond);

// One simulation step's worth of direction() lookups (321 pedestrians).
void BM_DynamicDirection(benchmark::State& state) {
  const Fixture f(321);
  const DynamicPotentialSetup setup = dynamic_potential_setup(f.geometry, f.destination, DynamicPotentialSettings{}, f.grid);
  DynamicPotential dp(setup, f.static_field);
  dp.update(f.view(), 0);
  for (auto _ : state) {
    Vec2 sum{};
    for (Vec2 p : f.pos) sum = sum + dp.direction(p);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(f.pos.size()));
}
BENCHMARK(BM_DynamicDirection)->Unit(benchmark::kMicrosecond);

void BM_StaticDirection(benchmark::State& state) {
  const Fixture f(321);
  for (auto _ : state) {
    Vec2 sum{};
    for (Vec2 p : f.pos) sum = sum + f.static_field.direction(p);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(f.pos.size()));
}
BENCHMARK(BM_StaticDirection)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace pedroute
namespace pedroute {
namespace {
// The solver alone on the same coarse grid (unit speed), to split update() into its parts.
void BM_CoarseFastMarching(benchmark::State& state) {
  const Fixture f(0);
  const Grid g = rasterise(f.geometry, 0.3);
  const std::vector<int> src = cells_in(g, f.destination);
  std::vector<double> speed(g.spec.size(), 1.0);
  FastMarchingOptions opt;
  opt.speed = speed;
  for (auto _ : state) benchmark::DoNotOptimize(fast_marching(g, src, opt).data());
}
BENCHMARK(BM_CoarseFastMarching)->Unit(benchmark::kMillisecond);
void BM_CoarseGradient(benchmark::State& state) {
  const Fixture f(0);
  const Grid g = rasterise(f.geometry, 0.3);
  const std::vector<int> src = cells_in(g, f.destination);
  const std::vector<double> t = fast_marching(g, src);
  for (auto _ : state) {
    DistanceField d(g.spec, t);
    benchmark::DoNotOptimize(d.values().data());
  }
}
BENCHMARK(BM_CoarseGradient)->Unit(benchmark::kMillisecond);
}  // namespace
}  // namespace pedroute
