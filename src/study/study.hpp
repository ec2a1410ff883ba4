// The whole case study of the seed (§3): routes (Fig. 6), assignment from two initial conditions
// (Figs. 7, 8), many seeded runs of the three configurations of Table 1 (before assignment = all on
// the shortest path, equilibrium shares, dynamic potential), density maps at given times (Figs. 9–11),
// door usage, and a report (HTML with embedded figures, Markdown, CSV, JSON).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "scenario/scenario.hpp"
#include "study/study_config.hpp"

namespace pedroute {

struct StudyOptions {
  std::filesystem::path out;
  int runs = 100;           // seeded runs per Table 1 column
  int threads = 0;          // 0: all cores; results do not depend on it
  std::uint64_t seed = 1;   // first seed; runs use seed, seed + 1, ...
  int assignment_replications = 0;  // 0: the scenario's assignment.replications
  bool resume = true;       // reuse finished stages of an interrupted study (off under mpirun)
  // When set (e.g. by Ctrl-C), the study stops after the runs in flight with StudyInterrupted.
  const std::atomic<bool>* stop = nullptr;
};

// Thrown by run_study when options.stop is set: the finished stages stay cached in
// "<out>.partial/cache" and a rerun of the same command resumes from them.
class StudyInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs everything and writes the study into options.out. Output is assembled in "<out>.partial" and
// swapped into place only when complete, so an interrupted study never leaves a mix of old and new
// files; a rerun after an interruption reuses the finished stages of the partial directory when the
// scenario and options are unchanged (a key file records them). If the study fails or is stopped,
// "<out>.partial" keeps only that cache: no output file of an unfinished study is left behind.
void run_study(const Scenario& scenario, const StudyConfig& config, const StudyOptions& options);

// The study a scenario gets without a configuration file: the seed's three columns and, where a
// group may leave by any of several exits, the dynamic potential's capacity estimate beside its
// reference definition (docs/dynamic-potential.md, "Queues and capacity").
StudyConfig default_study_config(const Scenario& scenario);

}  // namespace pedroute
