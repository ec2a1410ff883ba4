// RiMEA test 6 / IMO test 6 (20 pedestrians round a corner, nobody crosses a wall) and RiMEA
// test 15 (a large crowd round a corner: its evacuation time lies between those of a straight
// corridor as long as the corner's inner path and one as long as its outer path).
#include <fmt/format.h>

#include "render/figures.hpp"
#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

namespace {

TestResult corner_test(const TestContext& ctx, const std::string& id, const std::string& guideline) {
  TestResult r;
  r.id = id;
  r.guideline = guideline;
  r.title = "Movement around a corner";
  r.layout = "Left corner, arms 2 m wide, outer 12 m x 12 m; 20 pedestrians (IMO men and women 30-50) start in the "
             "first half of the first arm and leave at the end of the second.";
  r.criterion = "Guideline: the pedestrians go round the corner without crossing walls. Checked every time step: no "
                "step crosses a wall segment, no centre leaves the walkable area; all 20 arrive.";
  const World world = ctx.scenario(id, left_corner(2.0, 12.0, 20, id), r.scenarios);
  const int seeds = ctx.seeds(2, 10);
  long crossings = 0, off = 0, checked = 0;
  int arrived = 0;
  PathRecorder first(10, &world.input.geometry);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    PathRecorder local(10, &world.input.geometry);
    PathRecorder& rec = seed == 1 ? first : local;
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), &rec);
    crossings += rec.wall_crossings();
    off += rec.off_area();
    checked += rec.positions_checked();
    for (const PedestrianRecord& p : run.pedestrians) arrived += std::isfinite(p.arrival_s) ? 1 : 0;
    if (seed == 1) groups = groups_of(run);
  }
  r.checks.push_back(make_check(fmt::format("steps crossing a wall ({} seeds)", seeds), crossings, 0, 0, ""));
  r.checks.push_back(make_check(fmt::format("positions off the walkable area, of {}", checked), off, 0, 0, ""));
  r.checks.push_back(make_check(fmt::format("pedestrians arrived ({} seeds x 20)", seeds), arrived, 20.0 * seeds, 20.0 * seeds, ""));
  const std::string fig = id + ".png";
  render_paths(ctx.figure_path(fig), world.input.geometry, first.paths(), groups, id + ": paths (seed 1)");
  r.figures.push_back(TestContext::figure_ref(fig));
  r.verdict = verdict_of(r.checks);
  return r;
}

// Arrivals over time, for the cumulative plots.
Series arrivals(const RunResult& run, const std::string& label) {
  std::vector<double> t;
  for (const PedestrianRecord& p : run.pedestrians)
    if (std::isfinite(p.arrival_s)) t.push_back(p.arrival_s);
  std::sort(t.begin(), t.end());
  Series s;
  s.label = label;
  for (std::size_t k = 0; k < t.size(); ++k) s.x.push_back(t[k]), s.y.push_back(static_cast<double>(k + 1));
  return s;
}

}  // namespace

TestResult rimea_6_corner(const TestContext& ctx) { return corner_test(ctx, "rimea-6", "RiMEA 3.0.0, test 6"); }
TestResult imo_6_corner(const TestContext& ctx) {
  return corner_test(ctx, "imo-6", "IMO MSC.1/Circ.1533, Annex 3 (verification), test 6");
}

TestResult rimea_15_crowd_corner(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-15";
  r.guideline = "RiMEA 3.0.0, test 15";
  r.title = "Movement of a large crowd around a corner";
  const int count = 500;
  r.layout = fmt::format("{} pedestrians (IMO men and women 30-50) start in a 40 m x 5 m section (2.5 P/m2) and walk (a) "
                         "round a left corner with 5 m wide arms (inner path 19 m, outer path 29 m past the section), "
                         "(b) along a straight 5 m corridor 19 m long (short), (c) 29 m long (long). Dimensions ours.",
                         count);
  r.criterion = "Guideline (as JuPedSim's system test reads it): the corner's evacuation time lies between the short "
                "and the long corridor's. Evacuation time = last arrival, mean over the seeds.";
  const World corner = ctx.scenario("rimea-15-corner", crowd_path(CrowdPath::Corner, count, "rimea-15-corner"), r.scenarios);
  const World shorter = ctx.scenario("rimea-15-short", crowd_path(CrowdPath::Short, count, "rimea-15-short"), r.scenarios);
  const World longer = ctx.scenario("rimea-15-long", crowd_path(CrowdPath::Long, count, "rimea-15-long"), r.scenarios);
  const int seeds = ctx.seeds(1, 5);
  double t[3] = {0, 0, 0};
  std::vector<Series> curves;
  PathRecorder paths(10);
  std::vector<int> groups;
  const World* worlds[3] = {&shorter, &corner, &longer};
  const char* names[3] = {"short corridor", "corner", "long corridor"};
  for (int k = 0; k < 3; ++k)
    for (int seed = 1; seed <= seeds; ++seed) {
      const bool keep = k == 1 && seed == 1;
      const RunResult run = ctx.run(*worlds[k], static_cast<std::uint64_t>(seed), keep ? &paths : nullptr);
      t[k] += (run.timed_out ? NAN : run.last_arrival_s()) / seeds;
      if (seed == 1) curves.push_back(arrivals(run, names[k]));
      if (keep) groups = groups_of(run);
    }
  r.notes.push_back(fmt::format("evacuation time: short {:.1f} s, corner {:.1f} s, long {:.1f} s ({} seeds)", t[0], t[1], t[2], seeds));
  r.checks.push_back(make_check("corner minus short corridor", t[1] - t[0], 0.0, INFINITY, "s"));
  r.checks.push_back(make_check("long corridor minus corner", t[2] - t[1], 0.0, INFINITY, "s"));
  render_paths(ctx.figure_path("rimea-15-corner.png"), corner.input.geometry, paths.paths(), groups,
               "rimea-15: paths round the corner (seed 1, every 2nd pedestrian)", 250);
  render_plot(ctx.figure_path("rimea-15-arrivals.png"), curves,
              {"rimea-15: arrivals (seed 1)", "time [s]", "pedestrians arrived", 900, 520, true});
  r.figures = {TestContext::figure_ref("rimea-15-corner.png"), TestContext::figure_ref("rimea-15-arrivals.png")};
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
