// RiMEA test 7 and IMO test 7: the free speeds assigned to a population follow its demographics.
#include <fmt/format.h>

#include "render/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

std::vector<TestResult> rimea_7_imo_7_demographics(const TestContext& ctx) {
  const int count = ctx.quick() ? 500 : 2000;
  const std::vector<TypeShare> mix = {{"F<30", 1}, {"F30-50", 1}, {"F>50", 1}, {"M<30", 1}, {"M30-50", 1}, {"M>50", 1}};
  std::vector<std::string> scenarios;
  const World world = ctx.scenario("rimea-7-imo-7", population_hall(count, mix, "rimea-7-imo-7"), scenarios);
  const RunResult run = ctx.run(world, 1);
  const SimulationInput& s = world.input;
  std::vector<double> v0;
  long outside = 0;
  for (const PedestrianRecord& p : run.pedestrians) {
    v0.push_back(p.v0);
    const SpeedDistribution& d = s.model.types[static_cast<std::size_t>(p.type)].speed;
    if (p.v0 < d.a || p.v0 > d.b) ++outside;
  }
  std::vector<const SpeedDistribution*> dists;
  for (const TypeShare& m : mix) dists.push_back(&s.find_type(m.type)->speed);
  const auto cdf = [&](double x) {
    double f = 0.0;
    for (const SpeedDistribution* d : dists) f += uniform_cdf(x, d->a, d->b) / static_cast<double>(dists.size());
    return f;
  };
  const double d = ks_statistic(v0, cdf), critical = ks_critical_value(static_cast<int>(v0.size()), 0.01);
  const std::string layout = fmt::format(
      "{} pedestrians, the six IMO MSC.1/Circ.1238 age and gender groups in equal shares (uniform free-speed ranges "
      "F<30 0.93-1.55, F30-50 0.71-1.19, F>50 0.56-0.94, M<30 1.11-1.85, M30-50 0.97-1.62, M>50 0.84-1.40 m/s), placed "
      "in a 40 m x 25 m hall; seed 1.",
      v0.size());

  // Figure: empirical CDF against the mixture CDF.
  std::vector<double> sorted = v0;
  std::sort(sorted.begin(), sorted.end());
  Series emp{"assigned free speeds (empirical CDF)", {}, {}, false, 0}, ref{"configured mixture CDF", {}, {}, true, 1};
  for (std::size_t k = 0; k < sorted.size(); ++k)
    emp.x.push_back(sorted[k]), emp.y.push_back(static_cast<double>(k + 1) / static_cast<double>(sorted.size()));
  for (double x = 0.5; x <= 1.9; x += 0.01) ref.x.push_back(x), ref.y.push_back(cdf(x));
  render_plot(ctx.figure_path("rimea-7-imo-7.png"), {emp, ref},
              {"rimea-7 / imo-7: free speeds", "free speed [m/s]", "cumulative share", 900, 520, true});

  TestResult rimea;
  rimea.id = "rimea-7";
  rimea.guideline = "RiMEA 3.0.0, test 7";
  rimea.title = "Allocation of demographic parameters (walking speeds)";
  rimea.layout = layout;
  rimea.criterion = "Guideline: the speeds assigned follow the population's distribution. Our numeric check: "
                    "one-sample Kolmogorov-Smirnov distance to the configured mixture CDF below the 1 % critical "
                    "value 1.628/sqrt(n). (The guideline's population is Weidmann's age curve; we use the IMO groups "
                    "that the scenario format offers.)";
  rimea.checks.push_back(make_check(fmt::format("KS distance D (n = {})", v0.size()), d, 0.0, critical, ""));
  rimea.scenarios = scenarios;
  rimea.figures = {TestContext::figure_ref("rimea-7-imo-7.png")};
  rimea.verdict = verdict_of(rimea.checks);

  TestResult imo = rimea;
  imo.id = "imo-7";
  imo.guideline = "IMO MSC.1/Circ.1533, Annex 3 (verification), test 7";
  imo.criterion = "Guideline: the walking speeds assigned lie within each group's range (MSC.1/Circ.1238 table). "
                  "Checked for every pedestrian; the group shares are checked through the KS test of rimea-7.";
  imo.checks = {make_check("pedestrians whose free speed is outside their group's range", static_cast<double>(outside), 0, 0, "")};
  imo.verdict = verdict_of(imo.checks);
  return {rimea, imo};
}

}  // namespace pedroute::verify
