// RiMEA test 1 and IMO MSC.1/Circ.1533 test 1: one pedestrian keeps its free speed along a
// straight corridor.
#include <fmt/format.h>

#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

namespace {

struct CorridorSpec {
  std::string id, guideline, criterion;
  double length, width, speed, lo, hi;
};

TestResult corridor_test(const TestContext& ctx, const CorridorSpec& spec) {
  TestResult r;
  r.id = spec.id;
  r.guideline = spec.guideline;
  r.title = "Maintaining the walking speed in a corridor";
  r.layout = fmt::format("Corridor {:g} m x {:g} m, one pedestrian, free speed {:g} m/s; time between the lines at x = 0 "
                         "and x = {:g} m (it starts 1.5-2.5 m before the first, so it is at speed there).",
                         spec.length, spec.width, spec.speed, spec.length);
  r.criterion = spec.criterion;
  const World world = ctx.scenario(spec.id, straight_corridor(spec.length, spec.width, spec.speed, spec.id), r.scenarios);
  judge_walker_times(ctx, world, [&](int seed) { return fmt::format("time for {:g} m (seed {})", spec.length, seed); },
                     spec.lo, spec.hi, r);
  return r;
}

}  // namespace

TestResult rimea_1_corridor(const TestContext& ctx) {
  return corridor_test(ctx, {"rimea-1", "RiMEA 3.0.0, test 1",
                             "Guideline: with 1.33 m/s the 40 m take 26-34 s.",
                             40.0, 2.0, 1.33, 26.0, 34.0});
}

TestResult imo_1_corridor(const TestContext& ctx) {
  return corridor_test(ctx, {"imo-1", "IMO MSC.1/Circ.1533, Annex 3 (verification), test 1",
                             "Guideline: at 1.0 m/s the 40 m take 40 s. The guideline gives no tolerance; ours: "
                             "+-5 % (38-42 s), the noise term's jitter and one time step.",
                             40.0, 2.0, 1.0, 38.0, 42.0});
}

}  // namespace pedroute::verify
