// RiMEA tests 2 and 3 (one pedestrian keeps its speed up / down a flight of stairs) and 13
// (congestion in front of a stair). Stairs are plan areas that scale the free speed
// (docs/simulation.md, "Stairs"); the stair speeds are the tests' settings, not the model's.
#include <cmath>

#include <fmt/format.h>

#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

namespace {

constexpr double kFlight_m = 10.0;
constexpr double kFlatSpeed = 1.0;  // m/s on the flat
constexpr double kTolerance_s = 1.0;  // JuPedSim's reading of tests 2 and 3

TestResult flight_test(const TestContext& ctx, bool up) {
  TestResult r;
  const double factor = up ? 0.5 : 0.65;  // stair speeds 0.5 / 0.65 m/s, as in JuPedSim's tests 2 and 3
  const double stair_speed = kFlatSpeed * factor, expected = kFlight_m / stair_speed;
  r.id = up ? "rimea-2" : "rimea-3";
  r.guideline = up ? "RiMEA 3.0.0, test 2" : "RiMEA 3.0.0, test 3";
  r.title = up ? "Maintaining the walking speed up a staircase" : "Maintaining the walking speed down a staircase";
  r.layout = fmt::format("Corridor 2 m wide, a flight of stairs {:g} m long in plan ({} it), one pedestrian at {:g} m/s on "
                         "the flat and {:g} m/s on the stair (stair factor {:g}, the test's setting); time between the "
                         "flight's ends (it walks 5 m on the flat before it).",
                         kFlight_m, up ? "up" : "down", kFlatSpeed, stair_speed, factor);
  r.criterion = fmt::format("Guideline: the person keeps its speed on the stair. Our numeric reading (JuPedSim's): the "
                            "{:g} m take {:g} m / {:g} m/s = {:.2f} s, within +-{:g} s (the change of speed where the flight begins "
                            "takes about tau = 0.4 s).",
                            kFlight_m, kFlight_m, stair_speed, expected, kTolerance_s);
  const World world = ctx.scenario(r.id, stair_corridor(kFlight_m, kFlatSpeed, up, factor, r.id), r.scenarios);
  judge_walker_times(ctx, world, [](int seed) { return fmt::format("time on the flight (seed {})", seed); },
                     expected - kTolerance_s, expected + kTolerance_s, r);
  return r;
}

}  // namespace

TestResult rimea_2_stairs_up(const TestContext& ctx) { return flight_test(ctx, true); }
TestResult rimea_3_stairs_down(const TestContext& ctx) { return flight_test(ctx, false); }

TestResult rimea_13_stair_congestion(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-13";
  r.guideline = "RiMEA 3.0.0, test 13";
  r.title = "Congestion in front of a staircase";
  const int count = 150, seeds = ctx.seeds(1, 5);
  // Weidmann's upward stair speed 0.61 m/s (horizontal) against his 1.34 m/s on the flat: the
  // handbook value JuPedSim's test 13 takes from Burghardt et al. (2014), Table 1.
  const double up_factor = 0.61 / 1.34;
  r.layout = fmt::format("{} pedestrians (IMO men and women 30-50) leave a room 5 m x 8 m through a corridor 12 m x 2 m "
                         "that ends in a flight of stairs up, 3 m in plan, then a 1 m landing and the exit (JuPedSim's "
                         "layout). Stair factor up {:.3f} (Weidmann's 0.61 m/s on stairs over his 1.34 m/s). Lines "
                         "0.5 m into the corridor and at the stair's foot. {} seed(s).",
                         count, up_factor, seeds);
  r.criterion = "Guideline: a jam forms in front of the stair. Our numeric reading (JuPedSim's): the steady flow "
                "(10th-90th percentile of each person's first crossing) onto the stair is lower than into the corridor by at least "
                "0.05 P/s in every seed, i.e. a queue grows between them; and everybody arrives.";
  const World world = ctx.scenario(r.id, corridor_to_stair(count, up_factor, r.id), r.scenarios);
  PathRecorder paths(10);
  int arrived = 0;
  double j_corridor_sum = 0.0, j_stair_sum = 0.0, j_stair_every_sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    // First crossings: the queue at the stair's foot is pushed back over the line and steps forward
    // again, and counting each crossing would inflate the stair's flow.
    const double j_corridor = steady_flow(first_crossing_times(run.lines[0]));
    const double j_stair = steady_flow(first_crossing_times(run.lines[1]));
    j_corridor_sum += j_corridor, j_stair_sum += j_stair;
    j_stair_every_sum += steady_flow(crossing_times(run.lines[1]));
    r.checks.push_back(make_check(fmt::format("corridor minus stair flow (seed {})", seed), j_corridor - j_stair, 0.05, INFINITY, "P/s"));
    arrived += arrived_count(run);
  }
  r.checks.push_back(make_check(fmt::format("pedestrians arrived ({} seeds x {})", seeds, count), arrived,
                                static_cast<double>(seeds * count), static_cast<double>(seeds * count), ""));
  r.notes.push_back(fmt::format("steady flow, mean over seeds: into the corridor {:.3f} P/s, onto the stair {:.3f} P/s "
                                "(counting every forward crossing of the stair's line instead of each person's first: "
                                "{:.3f} P/s)",
                                j_corridor_sum / seeds, j_stair_sum / seeds, j_stair_every_sum / seeds));
  render_paths(ctx.figure_path("rimea-13.png"), world.input.geometry, paths.paths(), {}, "rimea-13: paths (seed 1)");
  r.figures.push_back(TestContext::figure_ref("rimea-13.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
