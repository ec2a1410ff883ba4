// RiMEA test 11: choice of escape route. A crowd next to the nearer of two exits: most should use
// it, some (spontaneously) the other one.
#include <fmt/format.h>

#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

TestResult rimea_11_route_choice(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-11";
  r.guideline = "RiMEA 3.0.0, test 11";
  r.title = "Choice of escape route";
  const int count = 150, seeds = ctx.seeds(1, 5);
  r.layout = fmt::format("Room 20 m x 10 m, two 1 m exits in the east wall (near: y = 1-2 m, far: y = 8-9 m); {} "
                         "pedestrians (IMO men and women 30-50) start in the south half (x 0-12 m, y 0-5 m, 2.5 P/m2) "
                         "and walk by the dynamic potential (the model's travel-time route choice; with the static "
                         "field alone everyone takes the nearer exit). Layout and count ours. {} seed(s).", count, seeds);
  r.criterion = "Guideline: most use the nearer exit, some the other. Our numeric reading: the share through the "
                "nearer exit is above one half, and the share through the other is at least 5 %.";
  const World world = ctx.scenario("rimea-11", two_exit_room(count, true, "rimea-11"), r.scenarios);
  double near = 0.0, far = 0.0;
  PathRecorder paths(10);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    near += static_cast<double>(crossing_times(run.lines[0]).size()) / (count * seeds);
    far += static_cast<double>(crossing_times(run.lines[1]).size()) / (count * seeds);
    if (seed == 1) groups = groups_of(run);
  }
  r.notes.push_back(fmt::format("through the nearer exit {:.1f} %, through the other {:.1f} %", 100 * near, 100 * far));
  r.checks.push_back(make_check("share through the nearer exit", near, 0.5, 1.0, ""));
  r.checks.push_back(make_check("share through the other exit", far, 0.05, 1.0, ""));
  render_paths(ctx.figure_path("rimea-11.png"), world.input.geometry, paths.paths(), groups, "rimea-11: paths (seed 1)");
  r.figures.push_back(TestContext::figure_ref("rimea-11.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
