// pedroute study SCENARIO --out DIR [--runs 100] [--threads N] [--seed S]
// The seed's case study end to end: routes, assignment from two starts, Table 1, density maps, report.
#include <atomic>
#include <csignal>
#include <optional>

#include <fmt/format.h>

#include "commands.hpp"
#include "rank_output.hpp"
#include "study/study.hpp"

namespace pedroute::cli {
namespace {

// A signal handler can only reach static storage: the one flag Ctrl-C sets for run_study. A second
// Ctrl-C ends the process at once (the stage cache stays consistent: its files are written atomically).
std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int signal) {
  stop_requested.store(true);
  std::signal(signal, SIG_DFL);
}

// Ctrl-C and SIGTERM ask the study to stop while it runs; the previous handlers come back after.
class StopOnSignals {
 public:
  StopOnSignals() : old_int_(std::signal(SIGINT, request_stop)), old_term_(std::signal(SIGTERM, request_stop)) {}
  ~StopOnSignals() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

}  // namespace

void add_study_command(CLI::App& app) {
  auto options = std::make_shared<StudyOptions>();
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/case-study");
  auto config_file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "study", "compare shortest path, equilibrium and dynamic potential on any scenario (the paper: cases/roca2014)");
  cmd->add_option("scenario", *scenario, "scenario JSON file")->required();
  cmd->add_option("--config", *config_file,
                  "study configuration JSON (columns, assignment starts, reference values; docs/study.md). "
                  "Default: shortest path, equilibrium from the equal start, dynamic potential");
  cmd->add_option("--out", *out, "output directory")->capture_default_str();
  cmd->add_option("--runs", options->runs, "seeded runs per column")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--threads", options->threads, "threads (0: all cores; results do not depend on it)");
  cmd->add_option("--seed", options->seed, "first seed")->capture_default_str();
  cmd->add_option("--replications", options->assignment_replications,
                  "replications per assignment iteration (default: the scenario's)");
  cmd->callback([=] {
    const RankOutput rank_out(*out);  // rank 0 writes; other MPI ranks write to scratch
    options->out = rank_out.path();
    // Under mpirun every rank must take the same path through the stages, so nothing is resumed,
    // and Ctrl-C (which mpirun forwards to every rank) keeps its default: ranks stopping at different
    // runs would wait for each other forever.
    const bool single = world_ranks().size == 1;
    options->resume = single;
    options->stop = single ? &stop_requested : nullptr;
    const Scenario loaded = load_scenario(*scenario);
    const StudyConfig config = config_file->empty() ? default_study_config(loaded) : load_study_config(*config_file);
    std::optional<StopOnSignals> stop_on_signals;
    if (single) stop_on_signals.emplace();
    run_study(loaded, config, *options);
    fmt::print("study written to {}/ (report.html, report.md, table1.json, ...)\n", *out);
  });
}

}  // namespace pedroute::cli
