// libFuzzer target for the run (docs/robustness.md): an input that parses and validates is capped to
// a few pedestrians, a few simulated seconds and a small grid (validated again, so that the capped
// scenario is itself a valid one), then simulated twice, on one thread and on two. After every step:
// positions and velocities are finite, every centre is on the walkable region, nobody is lost (created
// = arrived + present); the two runs must agree bit for bit. A crash, a sanitizer report or a broken
// property is a failure; a crowd that does not fit its origin (PlacementError) is an answer.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "common/hash.hpp"
#include "field/grid_size.hpp"
#include "json_mutator.hpp"
#include "scenario/scenario.hpp"
#include "scenario/validate.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace pedroute;

// Caps that keep one execution within tens of milliseconds.
constexpr int kMaxPerGroup = 20;       // pedestrians of a count group, of a batch, due from a flow
constexpr double kMaxTime_s = 4.0;     // simulated time
constexpr int kMaxSteps = 60;         // steps, whatever the time step
constexpr std::int64_t kMaxCells = 12000;  // static grid cells (and so the dynamic potential's)

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "run fuzzer: %s\n", what.c_str());
  std::abort();
}

void cap_demand(DemandGroup& d, double max_time_s) {
  d.count = std::min(d.count, kMaxPerGroup);
  for (Batch& b : d.timetable) b.count = std::min(b.count, kMaxPerGroup);
  for (FlowPeriod& f : d.flow) {
    // Only what is due before the end matters; at most kMaxPerGroup of it.
    f.end_s = std::min(f.end_s, std::max(f.start_s, max_time_s));
    const double span_s = f.end_s - f.start_s;
    if (span_s > 0.0) f.per_hour = std::min(f.per_hour, kMaxPerGroup * 3600.0 / span_s);
  }
}

// The scenario made small, or false if the small one no longer validates (a coarser grid can close
// a door): then the input is skipped, not failed.
bool cap(Scenario& s) {
  ModelSettings& m = s.model;
  m.max_time_s = std::min({m.max_time_s, kMaxTime_s, kMaxSteps * m.time_step_s});
  for (DemandGroup& d : s.demand) cap_demand(d, m.max_time_s);
  const Box box = bounding_box(s.geometry);
  if (grid_size(box, s.grid.cell_size).cells() > kMaxCells) {
    const double area = (box.max.x - box.min.x) * (box.max.y - box.min.y);
    s.grid.cell_size = std::ceil(std::sqrt(area / kMaxCells) * 1000.0) / 1000.0 + 0.001;
  }
  if (grid_size(box, s.dynamic_potential.cell_size).cells() > kMaxCells) return false;
  // Density maps: a few, within the run, on a lattice no finer than the grid's cap allows.
  std::vector<double>& times = s.output.density_times_s;
  std::erase_if(times, [&](double t) { return t > m.max_time_s; });
  if (times.size() > 3) times.resize(3);
  if (grid_size(box, s.output.density.lattice_m).cells() > kMaxCells) s.output.density.lattice_m = s.grid.cell_size;
  try {
    validate(s);
  } catch (const ScenarioError&) {
    return false;
  }
  return true;
}

// FNV-1a continued over the bytes of a value: equal traces mean bit-identical states.
template <class T>
void mix(std::uint64_t& h, const T& value) {
  unsigned char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
}

// The walkable region the walls bound (polygons joined and snapped within the geometry tolerance,
// obstacles cut out): what a pedestrian must stay in. The raw polygons can leave gaps below 1 mm
// that the region closes.
bool on_walkable_region(const std::vector<Polygon>& region, Vec2 p) {
  return std::any_of(region.begin(), region.end(), [&](const Polygon& piece) { return contains(piece, p); });
}

void check_step(const Simulation& sim, const std::vector<Polygon>& region, std::uint64_t& trace) {
  const AgentsView a = sim.agents();
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec2 p = a.position[k], v = a.velocity[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(v.x) || !std::isfinite(v.y))
      fail("pedestrian " + std::to_string(a.id[k]) + " has a non-finite position or velocity at t = " + std::to_string(sim.time_s()));
    if (!on_walkable_region(region, p))
      fail("pedestrian " + std::to_string(a.id[k]) + " left the walkable area at t = " + std::to_string(sim.time_s()) +
           ": (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")");
    mix(trace, a.id[k]), mix(trace, p), mix(trace, v);
  }
  std::size_t arrived = 0;
  for (const PedestrianRecord& r : sim.pedestrians()) arrived += std::isnan(r.arrival_s) ? 0 : 1;
  if (sim.pedestrians().size() != arrived + a.size())
    fail("created " + std::to_string(sim.pedestrians().size()) + " != arrived " + std::to_string(arrived) +
         " + present " + std::to_string(a.size()) + " at t = " + std::to_string(sim.time_s()));
}

// The run's trace: a hash of every step's state and of the final records.
std::uint64_t run(const World& world, const std::vector<Polygon>& region, std::uint64_t seed, int threads) {
  RunOptions options;
  options.seed = seed;
  options.threads = threads;
  options.density_times_s = world.input.output.density_times_s;
  Simulation sim(world, options);
  std::uint64_t trace = fnv1a("");
  check_step(sim, region, trace);
  while (sim.step()) check_step(sim, region, trace);
  const RunResult result = sim.finish();
  for (const PedestrianRecord& r : result.pedestrians) mix(trace, r.arrival_s), mix(trace, r.created_s), mix(trace, r.exit);
  mix(trace, result.end_time_s), mix(trace, result.present_at_end);
  return trace;
}

// How far inputs get, printed at exit when PEDROUTE_FUZZ_STATS is set (docs/robustness.md quotes it).
struct Reach {
  long inputs = 0, valid = 0, capped_valid = 0, placed = 0;
  ~Reach() {
    if (std::getenv("PEDROUTE_FUZZ_STATS"))
      std::fprintf(stderr, "run fuzzer: %ld inputs, %ld valid, %ld valid once capped, %ld simulated\n", inputs, valid,
                   capped_valid, placed);
  }
} reach;

// Only mutants that parse and validate: the parser's target fuzzes the rest.
bool parses(const std::string& text) {
  try {
    parse_scenario(text, "fuzz.json");
    return true;
  } catch (const ScenarioError&) {
    return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The runs' parallel loops: at most two threads, so that a campaign takes what it was given.
  static tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  const std::string text(reinterpret_cast<const char*>(data), size);
  ++reach.inputs;
  Scenario s;
  try {
    s = parse_scenario(text, "fuzz.json");
  } catch (const ScenarioError&) {
    return -1;  // the parser's own target covers this
  }
  ++reach.valid;
  if (!cap(s)) return -1;  // not added to the corpus
  ++reach.capped_valid;
  const World world = build_world(static_cast<const SimulationInput&>(s));
  const std::vector<Polygon> region = polygons_from_wkt(world.walkable_wkt);
  const std::uint64_t seed = fnv1a(text);
  try {
    const std::uint64_t one = run(world, region, seed, 1);
    if (run(world, region, seed, 2) != one) fail("two runs of the same scenario and seed differ");
    ++reach.placed;
  } catch (const PlacementError&) {
  }
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned seed) {
  return pedroute::fuzz::mutate(data, size, max_size, seed, 0, parses);
}

extern "C" std::size_t LLVMFuzzerCustomCrossOver(const std::uint8_t* a, std::size_t a_size, const std::uint8_t* b,
                                                 std::size_t b_size, std::uint8_t* out, std::size_t max_out,
                                                 unsigned seed) {
  return pedroute::fuzz::cross_over(a, a_size, b, b_size, out, max_out, seed, parses);
}
