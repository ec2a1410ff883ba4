// RiMEA test 4: the fundamental diagram. A corridor filled at a set density; the mean speed and
// density in a 10 m section, measured after a 5 s start and before the crowd's ends disturb the
// section, against Weidmann (1993).
#include <fmt/format.h>

#include "render/figures.hpp"
#include "sim/placement_error.hpp"
#include "verify/area_meter.hpp"
#include "verify/corridor_band.hpp"
#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {


TestResult rimea_4_fundamental_diagram(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-4";
  r.guideline = "RiMEA 3.0.0, test 4";
  r.title = "Fundamental diagram (speed against density)";
  const std::vector<double> set = ctx.quick() ? std::vector<double>{0.5, 1.0, 2.0, 3.0}
                                              : std::vector<double>{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0};
  const int seeds = ctx.seeds(1, 3);
  r.layout = fmt::format("Instead of the guideline's 1000 m x 10 m: a corridor 70 m x 4 m whose first 50 m are filled "
                         "at the set density (Weidmann free speeds 1.34 +- 0.26 m/s); mean speed and density in "
                         "x = 20-30 m over t = 5-15 s; set densities {} P/m2, {} seed(s) each.",
                         fmt::join(set, ", "), seeds);
  r.criterion = "Guideline: the model reproduces the fundamental diagram (speed falls with density). Our numeric "
                "check: the speed falls from each density to the next, and for every set density from 0.5 to 4 P/m2 "
                "lies within +-30 % of Weidmann (1993) at the density measured (the band of the project's validation "
                "test, docs/simulation.md). Densities that cannot be placed are reported, not checked. "
                "Shown beside it, not judged: the speed band of a corridor experiment (Juelich UO, Zhang et al. "
                "2011, corridor 1.8 m wide; docs/data/uo-corridor-band.csv).";
  Series measured{"measured", {}, {}, false, 0}, ref{"Weidmann (1993)", {}, {}, false, 1},
      lo{"-30 %", {}, {}, true, 1}, hi{"+30 %", {}, {}, true, 1};
  double previous = INFINITY;
  for (double rho : set) {
    const std::string name = fmt::format("rimea-4-rho{:.1f}", rho);
    double d = 0.0, v = 0.0;
    try {
      const World world = ctx.scenario(name, density_corridor(rho, name), r.scenarios);
      for (int seed = 1; seed <= seeds; ++seed) {
        // Density and speed along x in x ∈ [20, 30) m (the whole 4 m width) over t ∈ [5, 15] s.
        AreaMeter meter({{20.0, -1e9}, {30.0, 1e9}}, 40.0, 5.0, 15.0, {1.0, 0.0});
        ctx.run(world, static_cast<std::uint64_t>(seed), &meter);
        d += meter.density() / seeds;
        v += meter.speed() / seeds;
      }
    } catch (const ScenarioError& e) {
      r.notes.push_back(fmt::format("set density {:g} P/m2 not reached: {}", rho, e.reason()));
      continue;
    } catch (const PlacementError& e) {  // past the bodies' packing limit: found when the run places them
      r.notes.push_back(fmt::format("set density {:g} P/m2 not reached: {}", rho, e.what()));
      continue;
    }
    std::string experiment = "outside the experiment's densities";
    if (const auto uo = corridor_experiment_band_at(d))
      experiment = fmt::format("UO experiment {:.3f}-{:.3f} m/s, median {:.3f}", uo->v10, uo->v90, uo->v50);
    r.notes.push_back(fmt::format("set {:g}: measured {:.2f} P/m2, {:.3f} m/s, Weidmann {:.3f} m/s ({:+.0f} %); {}", rho, d,
                                  v, weidmann_speed(d), 100.0 * (v / weidmann_speed(d) - 1.0), experiment));
    measured.x.push_back(d), measured.y.push_back(v);
    if (std::isfinite(previous))
      r.checks.push_back(make_check(fmt::format("speed change from the previous density to {:.2f} P/m2", d), v - previous,
                                    -INFINITY, 0.0, "m/s"));
    previous = v;
    // Which points are judged follows the set density: the measured one scatters around it (3.07 for a
    // set 3), and a bound on the measured value would drop a point by noise.
    if (rho <= 4.0)
      r.checks.push_back(make_check(fmt::format("speed at {:.2f} P/m2 (Weidmann {:.3f})", d, weidmann_speed(d)), v,
                                    0.7 * weidmann_speed(d), 1.3 * weidmann_speed(d), "m/s"));
  }
  for (double d = 0.3; d <= 5.3; d += 0.05) {
    const double w = weidmann_speed(d);
    ref.x.push_back(d), ref.y.push_back(w);
    if (d <= 4.0) lo.x.push_back(d), lo.y.push_back(0.7 * w), hi.x.push_back(d), hi.y.push_back(1.3 * w);
  }
  std::vector<Series> series{measured, ref, lo, hi};
  for (Series& s : corridor_experiment_series(2)) series.push_back(std::move(s));
  render_plot(ctx.figure_path("rimea-4.png"), series,
              {"rimea-4: speed against density", "density [P/m2]", "speed [m/s]", 900, 520, true});
  r.figures.push_back(TestContext::figure_ref("rimea-4.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
