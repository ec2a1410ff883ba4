#include "verify/runner.hpp"

#include <chrono>
#include <functional>

#include "common/progress.hpp"
#include "verify/report_writer.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

VerifySummary run_verification(const VerifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const TestContext ctx(options);
  using One = std::function<TestResult(const TestContext&)>;
  using Many = std::function<std::vector<TestResult>(const TestContext&)>;
  struct Step {
    std::string label;
    Many run;
  };
  auto one = [](One f) -> Many { return [f](const TestContext& c) { return std::vector<TestResult>{f(c)}; }; };
  const std::vector<Step> steps = {
      {"rimea-1", one(rimea_1_corridor)},           {"imo-1", one(imo_1_corridor)},
      {"rimea-2", one(rimea_2_stairs_up)},          {"rimea-3", one(rimea_3_stairs_down)},
      {"rimea-4", one(rimea_4_fundamental_diagram)}, {"rimea-5/imo-5", rimea_5_imo_5_premovement},
      {"rimea-6", one(rimea_6_corner)},
      {"imo-6", one(imo_6_corner)},                 {"rimea-7/imo-7", rimea_7_imo_7_demographics},
      {"imo-4", one(imo_4_exit_flow)},              {"rimea-9/imo-9", rimea_9_imo_9_large_room},
      {"rimea-10", one(rimea_10_assigned_exits)},   {"imo-10", one(imo_10_assigned_exits)},
      {"rimea-11", one(rimea_11_route_choice)},     {"rimea-12", one(rimea_12_bottlenecks)},
      {"rimea-13", one(rimea_13_stair_congestion)},
      {"rimea-15", one(rimea_15_crowd_corner)},     {"rimea-16", one(rimea_16_single_file)},
      {"imo-8", one(imo_8_counterflow)},            {"bottleneck", one(bottleneck_band)},
      {"exit-widths", one(exits_of_unequal_width)},
  };
  VerifySummary summary;
  Progress progress(options.quick ? "verify --quick" : "verify", static_cast<long>(steps.size()));
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (options.stop != nullptr && options.stop->load()) throw VerifyInterrupted();
    progress.update(static_cast<long>(k), steps[k].label);
    for (TestResult& r : steps[k].run(ctx)) summary.results.push_back(std::move(r));
  }
  progress.update(static_cast<long>(steps.size()), "report");
  progress.finish();
  for (TestResult& r : not_applicable_tests()) summary.results.push_back(std::move(r));
  for (const TestResult& r : summary.results) {
    summary.passed += r.verdict == Verdict::Pass;
    summary.failed += r.verdict == Verdict::Fail;
    summary.not_applicable += r.verdict == Verdict::NotApplicable;
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_verification_report(options, summary);
  return summary;
}

}  // namespace pedroute::verify
