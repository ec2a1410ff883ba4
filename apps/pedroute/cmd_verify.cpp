// pedroute verify [--quick] [--threads N] [--model FILE] [--dynamic-potential] --out DIR
// The verification tests of RiMEA and IMO MSC.1/Circ.1533 (docs/verification.md): scenarios,
// figures, results.json, report.md and report.html in DIR. Exit status 0 when every applicable test
// passes, 1 when any fails, 2 for bad arguments.
#include <stdexcept>

#include <fmt/format.h>

#include "commands.hpp"
#include "common/threads.hpp"
#include "scenario/scenario.hpp"
#include "verify/runner.hpp"

namespace pedroute::cli {

void add_verify_command(CLI::App& app) {
  struct Args {
    std::string out;
    int threads = 0;
    bool quick = false;
    bool dynamic_potential = false;
    std::string model;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("verify", "RiMEA and IMO MSC.1/Circ.1533 verification tests with a report");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--threads", args->threads, "threads (0: all cores; results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quick", args->quick, "fewer seeds and densities (what CI runs)");
  cmd->add_flag("--dynamic-potential", args->dynamic_potential,
                "every test's scenario walks by the dynamic potential (as if it were the default navigation)");
  cmd->add_option("--model", args->model,
                  "run every test with the \"model\" section of this scenario file (parameters, radii, time step; "
                  "the tests keep their own populations)");
  cmd->callback([args] {
    verify::VerifyOptions options;
    options.quick = args->quick;
    options.dynamic_potential = args->dynamic_potential;
    options.threads = thread_count(args->threads);
    options.out = args->out;
    if (!args->model.empty()) {  // read before anything is written: a bad file leaves no output
      options.model = load_model_section(args->model);
      options.model_file = args->model;
    }
    const verify::VerifySummary s = verify::run_verification(options);
    for (const verify::TestResult& r : s.results)
      if (r.verdict == verify::Verdict::Fail) fmt::print("FAIL {}: {}\n", r.id, r.title);
    fmt::print("verify{}: {} passed, {} failed, {} not applicable ({:.0f} s) -> {}\n", args->quick ? " --quick" : "",
               s.passed, s.failed, s.not_applicable, s.seconds, (options.out / "report.html").string());
    // main() reports this as "error: ..." with exit status 1, like any other failure.
    if (s.failed > 0) throw std::runtime_error(fmt::format("{} verification test(s) failed", s.failed));
  });
}

}  // namespace pedroute::cli
