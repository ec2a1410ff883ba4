// RiMEA test 12: two bottlenecks in series (room → corridor → room → exit); the corridor limits the
// flow, so no jam may form at the second room's exit.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "geometry/geometry.hpp"
#include "study/tail_diagnostics.hpp"
#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

TestResult rimea_12_bottlenecks(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-12";
  r.guideline = "RiMEA 3.0.0, test 12";
  r.title = "Effect of bottlenecks";
  const int count = 150, seeds = ctx.seeds(1, 5);
  r.layout = fmt::format("{} pedestrians (IMO men and women 30-50) in a room 10 m x 10 m leave through a corridor 9 m x "
                         "1 m into a second room 10 m x 10 m and out through its 1 m exit (room sizes ours; corridor end "
                         "and exit at x = 19 and 29 m, both 1 m wide, as JuPedSim's test measures them). {} seed(s).",
                         count, seeds);
  r.criterion = "Guideline: a jam forms before the corridor, none at the second room's exit. Our numeric reading: a "
                "jam at the exit is a queue that grows while the crowd discharges, so it delays the later "
                "pedestrians more. Pedestrians in the order they leave the corridor; each one's transit from the "
                "corridor's end to the exit line over its free transit (10.2 m / v0); the last third's mean over the "
                "middle third's <= 1.15 in every seed (the validation test shows a 0.5 m exit, which jams, at "
                "1.4); and, read as flow, the exit's steady flow at least 95 % of the flow the corridor's crossings "
                "predict without a queue (each walker crossing the exit its own free transit later, times the "
                "median transit ratio) in every seed. The steady flows at both lines are reported beside it.";
  const World world = ctx.scenario("rimea-12", room_corridor_room(count, "rimea-12"), r.scenarios);
  const std::vector<CountingLine>& lines = world.input.geometry.lines;
  const double free_length = lines[1].segment.a.x - lines[0].segment.a.x;  // both lines run across the x axis
  double j_corridor = 0.0, j_exit = 0.0, j_dispersed = 0.0, worst_delay = 0.0, worst_flow_ratio = INFINITY;
  // A diagnostic: the first room sorts its crowd by free speed, and the slow walkers last lengthen the
  // exit's window (docs/verification.md, rimea-12).
  double sorting = 0.0, first_v0 = 0.0, last_v0 = 0.0;
  PathRecorder paths(10);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    // Each pedestrian's first crossing, as the transit ratio and the measured bottlenecks count them: one
    // pushed back across a line and forward again is one person, not two.
    j_corridor += steady_flow(first_crossing_times(run.lines[0])) / seeds;
    const double exit = steady_flow(first_crossing_times(run.lines[1])), dispersed = dispersed_flow(run, 0, 1, free_length);
    j_exit += exit / seeds;
    j_dispersed += dispersed / seeds;
    worst_flow_ratio = std::isnan(exit / dispersed) ? -INFINITY : std::min(worst_flow_ratio, exit / dispersed);
    const double delay = late_over_middle_transit(run, 0, 1, free_length);
    worst_delay = std::isnan(delay) ? INFINITY : std::max(worst_delay, delay);
    if (seed == 1) groups = groups_of(run);
    const SpeedSorting sorted = speed_sorting(run, 0);
    sorting += sorted.rho / seeds, first_v0 += sorted.first_fifth_v0 / seeds, last_v0 += sorted.last_fifth_v0 / seeds;
  }
  r.notes.push_back(fmt::format("steady flow (10th-90th percentile crossing): corridor {:.3f} P/s, exit {:.3f} P/s "
                                "({:+.1f} %; the exit's window also holds the spread of free speeds over the second "
                                "room, docs/simulation.md)",
                                j_corridor, j_exit, 100.0 * (j_exit / j_corridor - 1.0)));
  r.notes.push_back(fmt::format("the exit's flow without a queue, predicted from the corridor's crossings and each "
                                "walker's own free speed (the median transit ratio for everyone): {:.3f} P/s; measured "
                                "{:.3f} P/s ({:+.1f} %)",
                                j_dispersed, j_exit, 100.0 * (j_exit / j_dispersed - 1.0)));
  r.notes.push_back(fmt::format("diagnostic: the first room sorts its crowd by free speed. Spearman rho between v0 and the "
                                "time through the corridor {:.2f}; the first fifth through walks at {:.2f} m/s, the last "
                                "fifth at {:.2f} m/s. So the exit's transit grows along the crowd although each walker's "
                                "over its own free transit does not (the transit check), and its window lengthens",
                                sorting, first_v0, last_v0));
  r.checks.push_back(make_check("late / middle third's transit to the exit (worst seed)", worst_delay, -INFINITY, 1.15, ""));
  r.checks.push_back(make_check("exit flow over its no-queue prediction (worst seed)", worst_flow_ratio, 0.95, INFINITY, ""));
  render_paths(ctx.figure_path("rimea-12.png"), world.input.geometry, paths.paths(), groups, "rimea-12: paths (seed 1)");
  r.figures.push_back(TestContext::figure_ref("rimea-12.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
