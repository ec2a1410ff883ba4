// pedroute calibrate [--ws LIST] [--wd LIST] [--runs N] [--model FILE] --out DIR [--write-scenario FILE]
// Sweeps the reconstructed case study's door widths against the seed's "before assignment" column.
#include <filesystem>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "commands.hpp"
#include "common/threads.hpp"
#include "rank_output.hpp"
#include "common/files.hpp"
#include "common/progress.hpp"
#include "roca2014/calibration.hpp"
#include "scenario/scenario.hpp"

namespace pedroute::cli {

void add_calibrate_command(CLI::App& app) {
  struct Args {
    std::vector<double> ws{0.8, 1.0, 1.2, 1.4, 1.6, 2.0, 2.4};
    std::vector<double> wd{0.6, 0.8, 1.0, 1.2, 1.4, 1.6};
    int runs = 10, threads = 0;
    std::uint64_t seed = 1;
    std::string out = "out/calibration", write_scenario, model;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("calibrate", "sweep the case study's door widths against the seed's 'before' column");
  cmd->add_option("--ws", args->ws, "single-door widths [m] (walls at x = 12, 20)")->delimiter(',')->capture_default_str();
  cmd->add_option("--wd", args->wd, "double-door widths [m] (walls at x = 30, 40)")->delimiter(',')->capture_default_str();
  cmd->add_option("--runs", args->runs, "seeded runs per point")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "first seed");
  cmd->add_option("--threads", args->threads, "threads (0: all cores)");
  cmd->add_option("--out", args->out, "output directory")->capture_default_str();
  cmd->add_option("--write-scenario", args->write_scenario, "write the best point's scenario JSON here");
  cmd->add_option("--model", args->model,
                  "run the case study with the \"model\" section of this scenario file (as pedroute verify --model)");
  cmd->callback([args] {
    for (double w : args->ws)
      if (w < 0.8 || w > 2.4) throw CLI::ValidationError("--ws", fmt::format("{} m is outside [0.8, 2.4] (case-study.md)", w));
    for (double w : args->wd)
      if (w < 0.6 || w > 1.6) throw CLI::ValidationError("--wd", fmt::format("{} m is outside [0.6, 1.6] (case-study.md)", w));
    std::optional<ModelSettings> model;
    if (!args->model.empty()) model = load_model_section(args->model);  // before any output: a bad file writes nothing
    const ModelSettings* with_model = model ? &*model : nullptr;
    const int threads = thread_count(args->threads);
    const CalibrationTarget target;
    Progress progress("calibration", static_cast<long>(args->ws.size() * args->wd.size()));
    const auto points = calibrate(args->ws, args->wd, args->runs, args->seed, threads, target,
                                  [&](int done, int) { progress.update(done); }, with_model);
    progress.finish();
    const CalibrationPoint& best = best_point(points);
    std::ostringstream csv, md;
    csv << "door_single_m,door_double_m,runs,average_mean_s,average_sd_s,last_mean_s,last_sd_s,error_average,error_last,within_tolerance\n";
    md << fmt::format("Target (seed Table 1, before assignment): average {} s, last {} s, ±{:g} %; {} runs per point, seeds {}…{}; "
                      "model: {}.\n\n",
                      target.average_s, target.last_s, 100 * target.tolerance, args->runs, args->seed,
                      args->seed + static_cast<std::uint64_t>(args->runs) - 1,
                      args->model.empty() ? std::string("the defaults") : "the model section of " + args->model);
    md << "| w_s [m] | w_d [m] | average [s] | last [s] | Δ average | Δ last |\n|---|---|---|---|---|---|\n";
    for (const CalibrationPoint& p : points) {
      const bool ok = p.score() <= target.tolerance;
      csv << fmt::format("{:g},{:g},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{}\n", p.dimensions.door_single_m,
                         p.dimensions.door_double_m, args->runs, p.average.mean, p.average.sd, p.last.mean, p.last.sd,
                         p.error_average, p.error_last, ok ? 1 : 0);
      const bool is_best = &p == &best;
      md << fmt::format("| {}{:g}{} | {}{:g}{} | {:.1f} ± {:.1f} | {:.1f} ± {:.1f} | {:+.1f} % | {:+.1f} % |\n",
                        is_best ? "**" : "", p.dimensions.door_single_m, is_best ? "**" : "", is_best ? "**" : "",
                        p.dimensions.door_double_m, is_best ? "**" : "", p.average.mean, p.average.sd, p.last.mean,
                        p.last.sd, 100 * p.error_average, 100 * p.error_last);
    }
    md << fmt::format("\nBest (lowest worse-of-both error): w_s = {:g} m, w_d = {:g} m ({:+.1f} % / {:+.1f} %){}.\n",
                      best.dimensions.door_single_m, best.dimensions.door_double_m, 100 * best.error_average,
                      100 * best.error_last, best.score() <= target.tolerance ? ", within tolerance" : ", NOT within tolerance");
    const RankOutput rank_out(args->out);  // rank 0 writes; other MPI ranks write to scratch
    const std::filesystem::path& out = rank_out.path();
    write_file_atomically(out / "sweep.csv", csv.str());
    write_file_atomically(out / "sweep.md", md.str());
    if (!args->write_scenario.empty() && world_ranks().root())
      write_file_atomically(args->write_scenario, scenario_to_json(calibration_scenario(best.dimensions, with_model)));
    fmt::print("{}", md.str());
  });
}

}  // namespace pedroute::cli
