// Flow through exits: IMO test 4 (exit flow rate), the bottleneck band test (specific flow of a room
// emptied through one door, with two measured bottlenecks beside it) and RiMEA test 9 / IMO test 9 (a large room with four exits, then two).
#include <fmt/format.h>

#include <algorithm>

#include "render/figures.hpp"
#include "verify/area_meter.hpp"
#include "verify/bottleneck_experiment.hpp"
#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/start_positions.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

namespace {

Series cumulative(const std::vector<double>& sorted, const std::string& label, int colour) {
  Series s{label, {}, {}, false, colour};
  for (std::size_t k = 0; k < sorted.size(); ++k) s.x.push_back(sorted[k]), s.y.push_back(static_cast<double>(k + 1));
  return s;
}

std::vector<double> arrival_times(const RunResult& run) {
  std::vector<double> t;
  for (const PedestrianRecord& p : run.pedestrians)
    if (std::isfinite(p.arrival_s)) t.push_back(p.arrival_s);
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

TestResult imo_4_exit_flow(const TestContext& ctx) {
  TestResult r;
  r.id = "imo-4";
  r.guideline = "IMO MSC.1/Circ.1533, Annex 3 (verification), test 4";
  r.title = "Exit flow rate";
  r.layout = "Room 8 m x 5 m, one 1 m exit centred in the 5 m wall (0.3 m thick); 100 pedestrians (IMO men and women "
             "30-50) placed at random in the room.";
  r.criterion = "Guideline: the flow rate over the whole period does not exceed 1.33 P/s. Flow = (n - 1)/(last - "
                "first crossing of the exit line); every seed checked.";
  const World world = ctx.scenario("imo-4", room_with_door(8.0, 5.0, 1.0, 100, {}, "imo-4"), r.scenarios);
  const int seeds = ctx.seeds(2, 10);
  std::vector<Series> curves;
  PathRecorder paths(10);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    const std::vector<double> t = crossing_times(run.lines[0]);
    r.checks.push_back(make_check(fmt::format("flow over the whole period (seed {})", seed), overall_flow(t), 0.0, 1.33, "P/s"));
    r.checks.push_back(make_check(fmt::format("pedestrians through the exit (seed {})", seed), static_cast<double>(t.size()), 100, 100, ""));
    if (seed == 1) {
      curves.push_back(cumulative(t, "crossings of the exit (seed 1)", 0));
      if (!t.empty()) curves.push_back({"1.33 P/s from the first crossing", {t.front(), t.front() + 99.0 / 1.33}, {1.0, 100.0}, true, 1});
      groups = groups_of(run);
    }
  }
  render_plot(ctx.figure_path("imo-4.png"), curves, {"imo-4: exit crossings", "time [s]", "pedestrians", 900, 520, true});
  render_paths(ctx.figure_path("imo-4-paths.png"), world.input.geometry, paths.paths(), groups, "imo-4: paths (seed 1)");
  r.figures = {TestContext::figure_ref("imo-4.png"), TestContext::figure_ref("imo-4-paths.png")};
  r.verdict = verdict_of(r.checks);
  return r;
}

TestResult bottleneck_band(const TestContext& ctx) {
  TestResult r;
  r.id = "bottleneck";
  r.guideline = "pedroute: bottleneck band";
  r.title = "Specific flow of a room emptied through one door";
  const std::vector<double> widths = {0.8, 1.2, 1.6, 2.0, 2.4};
  const int seeds = ctx.seeds(1, 5), count = 150;
  r.layout = fmt::format("Room 8 m deep x 10 m wide, one door (widths {} m) centred in a 0.3 m wall, {} pedestrians; "
                         "two populations: IMO men and women 30-50 (50/50) and Weidmann free speeds (1.34 +- 0.26 "
                         "m/s); {} seed(s) each.", fmt::join(widths, ", "), count, seeds);
  r.criterion = "Ours (the project's band): steady specific flow (10th-90th percentile crossings) per metre "
                "of door within 1.15-1.6 P/(m s) for the IMO 30-50 mix and 1.4-2.0 P/(m s) for Weidmann speeds, "
                "for every width 0.8-2.4 m. Empirical bottleneck flows of young adults cluster at 1.4-2.0 P/(m s) "
                "(Seyfried et al. 2009; Kretz et al. 2006; Liddle et al. 2011); the slower IMO population's band is "
                "the task's. Shown beside it, not judged: two measured bottlenecks in their own walls (a 3 m gap, Juelich "
                "2009_AO_300; a 0.5 m entrance gate, Adrian et al. 2020).";
  struct Population {
    std::string name;
    std::vector<TypeShare> mix;
    double lo, hi;
  };
  const std::vector<Population> pops = {{"IMO 30-50", {}, 1.15, 1.6}, {"Weidmann", {{"weidmann", 1.0}}, 1.4, 2.0}};
  std::vector<Series> series;
  for (std::size_t p = 0; p < pops.size(); ++p) {
    Series s{pops[p].name + " (measured)", {}, {}, false, static_cast<int>(p)};
    for (double w : widths) {
      const std::string name = fmt::format("bottleneck-{}-w{:.1f}", p == 0 ? "imo" : "weidmann", w);
      const World world = ctx.scenario(name, room_with_door(8.0, 10.0, w, count, pops[p].mix, name), r.scenarios);
      double flow = 0.0;
      for (int seed = 1; seed <= seeds; ++seed)
        flow += steady_flow(crossing_times(ctx.run(world, static_cast<std::uint64_t>(seed)).lines[0])) / seeds;
      r.checks.push_back(make_check(fmt::format("{}, door {:.1f} m: specific flow", pops[p].name, w), flow / w, pops[p].lo,
                                    pops[p].hi, "P/(m s)"));
      s.x.push_back(w), s.y.push_back(flow / w);
    }
    series.push_back(s);
    for (Series& b : band(pops[p].name + " band", widths.front(), widths.back(), pops[p].lo, pops[p].hi, static_cast<int>(p)))
      series.push_back(b);
  }
  // Beside the band, not judged: two measured bottlenecks (verify/bottleneck_experiment.hpp) in their own
  // walls, from their start, with Weidmann's free speeds (the laboratory population).
  double widest = widths.back();
  bool first = true;
  for (const BottleneckExperiment& e : bottleneck_experiments()) {
    const std::string name = fmt::format("bottleneck-{}", e.run);
    const World world = ctx.scenario(name, measured_bottleneck(e, {{"weidmann", 1.0}}, name), r.scenarios);
    double flow = 0.0, density = 0.0, speed = 0.0, order = 0.0, order_v0 = 0.0;
    const Segment& gap_line = world.input.geometry.lines[0].segment;
    const Vec2 gap_centre = 0.5 * (gap_line.a + gap_line.b);
    for (int seed = 1; seed <= seeds; ++seed) {
      AreaMeter gap = measured_bottleneck_gap(e);
      StartPositions start;
      FrameSinks sinks{&gap, &start};
      const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), &sinks);
      flow += steady_flow(first_crossing_times(run.lines[0])) / seeds;
      density += gap.density() / seeds, speed += gap.speed() / seeds;
      const OrderKept kept = order_kept(run, 0, start.by_id(), e.waiting_area, gap_centre);
      order += kept.rho / seeds, order_v0 += kept.with_v0 / seeds;
    }
    r.notes.push_back(fmt::format(
        "not judged, measured bottleneck {} ({} persons, gap {:.2f} m wide and {:.2f} m long, start {:.1f} P/m2; "
        "docs/data/bottleneck-experiments.csv), Weidmann speeds: specific flow {:.3f} P/(m s) against the experiment's "
        "{:.3f} ({:+.0f} %); in the gap {:.2f} P/m2 at {:.2f} m/s against {:.2f} P/m2 at {:.2f} m/s",
        e.run, e.persons, e.width_m, e.length_m, e.start_density_p_per_m2, flow / e.width_m, e.specific_flow_p_per_ms,
        100.0 * (flow / e.flow_p_per_s - 1.0), density, speed, e.density_in_bottleneck_p_per_m2, e.speed_in_bottleneck_m_per_s));
    r.notes.push_back(fmt::format(
        "not judged, the order kept through {}: Spearman rho between the start distance from the gap and the first "
        "crossing, over those who start in the experiment's waiting area: model {:.2f} against the experiment's {:.2f} "
        "(1: the nearest first); the model's order follows the free speed instead (rho with v0 {:.2f})",
        e.run, order, e.order_rho, order_v0));
    // Points, not curves (each run is its own layout); the legend names the first of each kind.
    series.push_back({first ? "Weidmann, measured bottlenecks' walls (model)" : "", {e.width_m}, {flow / e.width_m}, false, 1});
    series.push_back({first ? "measured bottlenecks (experiments)" : "", {e.width_m}, {e.specific_flow_p_per_ms}, false, 2});
    widest = std::max(widest, e.width_m), first = false;
  }
  render_plot(ctx.figure_path("bottleneck.png"), series,
              {"bottleneck: specific flow against door width", "door width [m]", "specific flow [P/(m s)]", 900, 520, true,
               widest + 0.4});
  r.figures.push_back(TestContext::figure_ref("bottleneck.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

std::vector<TestResult> rimea_9_imo_9_large_room(const TestContext& ctx) {
  const int count = 1000, seeds = ctx.seeds(1, 3);
  std::vector<std::string> scenarios;
  const World four = ctx.scenario("rimea-9-four-exits", four_exit_room(count, false, "rimea-9-four-exits"), scenarios);
  const World two = ctx.scenario("rimea-9-two-exits", four_exit_room(count, true, "rimea-9-two-exits"), scenarios);
  double t4 = 0.0, t2 = 0.0;
  std::vector<Series> curves;
  PathRecorder paths(20);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult a = ctx.run(four, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    const RunResult b = ctx.run(two, static_cast<std::uint64_t>(seed));
    t4 += (a.timed_out ? NAN : a.last_arrival_s()) / seeds;
    t2 += (b.timed_out ? NAN : b.last_arrival_s()) / seeds;
    if (seed == 1) {
      curves.push_back(cumulative(arrival_times(a), "four exits open", 0));
      curves.push_back(cumulative(arrival_times(b), "two exits open", 1));
      groups = groups_of(a);
    }
  }
  render_plot(ctx.figure_path("rimea-9.png"), curves, {"rimea-9 / imo-9: arrivals (seed 1)", "time [s]", "pedestrians out", 900, 520, true});
  render_paths(ctx.figure_path("rimea-9-paths.png"), four.input.geometry, paths.paths(), groups,
               "rimea-9: four exits, paths of every 4th pedestrian (seed 1)", 250);
  TestResult r;
  r.id = "rimea-9";
  r.guideline = "RiMEA 3.0.0, test 9";
  r.title = "Crowd leaving a large public room";
  r.layout = fmt::format("Room 30 m x 20 m in 0.3 m walls, {} pedestrians (IMO men and women 30-50) at random; two 1 m "
                         "exits in each long wall at x = 7-8 m and 22-23 m (positions ours). Then the two exits of one "
                         "long wall are closed. {} seed(s).", count, seeds);
  r.criterion = "Guideline: with two exits closed the evacuation time roughly doubles. Band: ratio 1.6-2.4 (the band of "
                "JuPedSim's RiMEA 9 system test). Evacuation time = last arrival.";
  r.notes.push_back(fmt::format("evacuation time: four exits {:.1f} s, two exits {:.1f} s", t4, t2));
  r.checks.push_back(make_check("evacuation time ratio two exits / four exits", t2 / t4, 1.6, 2.4, ""));
  r.scenarios = scenarios;
  r.figures = {TestContext::figure_ref("rimea-9.png"), TestContext::figure_ref("rimea-9-paths.png")};
  r.verdict = verdict_of(r.checks);
  TestResult imo = r;
  imo.id = "imo-9";
  imo.guideline = "IMO MSC.1/Circ.1533, Annex 3 (verification), test 9";
  imo.criterion = "Guideline: with the exits of one side closed the evacuation time approximately doubles. Same runs and "
                  "band (1.6-2.4) as rimea-9.";
  return {r, imo};
}

}  // namespace pedroute::verify
