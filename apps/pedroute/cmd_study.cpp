// pedroute study SCENARIO --out DIR [--runs 100] [--threads N] [--seed S]
// The seed's case study end to end: routes, assignment from two starts, Table 1, density maps, report.
#include <fmt/format.h>

#include "commands.hpp"
#include "rank_output.hpp"
#include "study/study.hpp"

namespace pedroute::cli {

void add_study_command(CLI::App& app) {
  auto options = std::make_shared<StudyOptions>();
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/case-study");
  CLI::App* cmd = app.add_subcommand("study", "the paper's case study end to end (Table 1, Figs. 6-11, report)");
  cmd->add_option("scenario", *scenario, "scenario JSON file")->required();
  cmd->add_option("--out", *out, "output directory")->capture_default_str();
  cmd->add_option("--runs", options->runs, "seeded runs per Table 1 column")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", options->threads, "threads (0: all cores; results do not depend on it)");
  cmd->add_option("--seed", options->seed, "first seed")->capture_default_str();
  cmd->add_option("--replications", options->assignment_replications,
                  "replications per assignment iteration (default: the scenario's)");
  cmd->callback([=] {
    const RankOutput rank_out(*out);  // rank 0 writes; other MPI ranks write to scratch
    options->out = rank_out.path();
    // Under mpirun every rank must take the same path through the stages, so nothing is resumed.
    options->resume = world_ranks().size == 1;
    run_study(load_scenario(*scenario), *options);
    fmt::print("study written to {}/ (report.html, report.md, table1.json, ...)\n", *out);
  });
}

}  // namespace pedroute::cli
