// pedroute assign SCENARIO --out DIR [--group NAME]... [--slice S] [--method M]
//                 [--init equal|shortest-97|both] [--replications R] [--max-iterations K] [--seed S] [--threads T]
// Travel-time user equilibrium of every demand group with routes (or the named ones) together, each
// group, or each group's departure-time slice, a class with its own shares (route 1 = the shortest;
// a scenario without routes gets them from the route generator). Per start: iterations_<eq|s>.csv
// and assignment_<eq|s>.json per class (suffixed _c<k> with several classes), gaps_<eq|s>.csv,
// classes_<eq|s>.json; convergence.png; with one class and --init both the seed's Figs. 7 and 8.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "assign/world_assignment.hpp"
#include "commands.hpp"
#include "common/progress.hpp"
#include "outputs/assignment_files.hpp"
#include "outputs/class_assignment_files.hpp"
#include "rank_output.hpp"
#include "scenario/assignment_group.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_routes.hpp"
#include "sim/world.hpp"

namespace pedroute::cli {

namespace {

// The gap beyond noise and the noise floor, when the replications give one (R ≥ 2).
std::string noise_text(double significant_gap, double noise_floor) {
  if (!std::isfinite(noise_floor)) return "";
  return fmt::format(" (beyond noise {:.4f}, noise floor {:.4f})", significant_gap, noise_floor);
}

}  // namespace

namespace {

// The printout of one start: the stop, every class's shares, overall mean and gaps, and a warning
// where the noise floor is far above the tolerance.
void print_assignment(const WorldAssignment& a, const std::string& tag, const std::vector<DemandGroup>& demand,
                      double gap_tolerance) {
  const ClassAssignmentResult& res = a.result;
  const std::vector<ClassLabel> labels = class_labels(a.classes, demand);
  const ClassIterationRecord& last = res.iterations.back();
  fmt::print("{} ({}): {} after {} iterations ({} runs)", method_name(res.method), tag,
             res.converged ? "converged" : "stopped", res.iterations.size(), last.runs);
  if (labels.size() > 1) {
    fmt::print(", {} classes; relative gap {:.4f}{}, overall mean {:.1f} s\n", labels.size(), last.relative_gap,
               noise_text(last.significant_gap, last.noise_floor), last.overall_mean_s);
  }
  for (std::size_t c = 0; c < labels.size(); ++c) {
    const IterationRecord& it = last.classes[c];
    if (labels.size() > 1)
      fmt::print("  {} ({}, {} pedestrians{}):", labels[c].key, labels[c].group, a.classes.list[c].pedestrians,
                 std::isfinite(labels[c].start_s) ? fmt::format(", [{:g}, {:g}) s", labels[c].start_s, labels[c].end_s) : "");
    else
      fmt::print(";");
    fmt::print(" shares");
    for (std::size_t r = 0; r < labels[c].route_names.size(); ++r)
      fmt::print(" {}={:.3f}", labels[c].route_names[r], res.final_shares[c][r]);
    fmt::print("; overall mean {:.1f} s, relative gap {:.4f}{}\n", it.overall_mean_s, it.relative_gap,
               noise_text(it.significant_gap, it.noise_floor));
  }
  fmt::print("  stop: {}\n", res.stop_reason);
  if (const std::string warning = noise_warning(res, gap_tolerance); !warning.empty())
    fmt::print("  warning: {}\n", warning);
}

}  // namespace

void add_assign_command(CLI::App& app) {
  struct Args {
    std::string scenario, out, method, init = "both";
    std::vector<std::string> groups;
    int replications = 0, max_iterations = 0, threads = 0, min_class = 0;
    double slice_s = -1.0;
    std::uint64_t seed = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("assign", "travel-time user-equilibrium route assignment (seed §3)");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--group", args->groups, "demand group to assign, repeatable (default: every group with routes)");
  cmd->add_option("--slice", args->slice_s, "departure-time slice width in s, 0 = none (default: the scenario's)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--min-class-pedestrians", args->min_class,
                  "merge slices with fewer pedestrians (default: the scenario's, 40)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--method", args->method, "seed | gawron | msa | vissim (default: the scenario's)")
      ->check(CLI::IsMember(method_names()));
  cmd->add_option("--init", args->init, "equal | shortest-97 | both (both: Figs. 7 and 8)")
      ->check(CLI::IsMember({"equal", "shortest-97", "both"}));
  cmd->add_option("--replications", args->replications, "runs pooled per iteration (default: the scenario's)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--max-iterations", args->max_iterations, "iteration limit (default: the scenario's)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", args->seed, "base seed");
  cmd->add_option("--threads", args->threads, "worker threads (0: all cores)");
  cmd->callback([args] {
    Scenario scenario = load_scenario(args->scenario);
    // A scenario without routes gets them from the route generator (as `pedroute routes` would).
    if (std::none_of(scenario.demand.begin(), scenario.demand.end(), [](const DemandGroup& d) { return !d.routes.empty(); })) {
      GeneratedRoutes generated = with_generated_routes(scenario, scenario.routes);
      fmt::print("the scenario lists no routes: generated {} (as `pedroute routes` does)\n", generated.routes.routes.size());
      scenario = std::move(generated.scenario);
    }
    WorldAssignmentOptions options;
    for (const AssignmentGroup& g : assignment_groups(scenario, args->groups, args->scenario))
      options.groups.push_back(g.index);

    AssignmentSettings settings = scenario.assignment;
    if (!args->method.empty()) settings.method = *method_from_name(args->method);
    if (args->replications > 0) settings.replications = args->replications;
    if (args->max_iterations > 0) settings.max_iterations = args->max_iterations;
    if (args->slice_s >= 0.0) settings.slice_s = args->slice_s;
    if (args->min_class > 0) settings.min_class_pedestrians = args->min_class;

    const World world = build_world(std::move(scenario));
    const std::vector<DemandGroup>& demand = world.input.demand;
    const RankOutput rank_out(args->out);  // rank 0 writes; other MPI ranks write to scratch
    const std::filesystem::path& out = rank_out.path();
    std::map<std::string, WorldAssignment> results;
    const std::vector<std::string> inits =
        args->init == "both" ? assignment_start_names() : std::vector<std::string>{args->init};
    for (const std::string& init : inits) {
      settings.init = init;
      const std::string tag(find_assignment_start(init)->tag);  // --init is checked against the names
      Progress progress(fmt::format("assign ({}, {})", method_name(settings.method), tag), settings.max_iterations);
      WorldAssignment a = assign_world(world, settings, options, args->seed, args->threads, [&](const ClassIterationRecord& it) {
        progress.update(it.iteration, std::isfinite(it.noise_floor)
                                          ? fmt::format("gap {:.4f} (beyond noise {:.4f}, noise floor {:.4f})",
                                                        it.relative_gap, it.significant_gap, it.noise_floor)
                                          : fmt::format("gap {:.4f}", it.relative_gap));
      });
      progress.finish();
      write_class_assignment_files(out, tag, a, demand);
      print_assignment(a, tag, demand, settings.gap_tolerance);
      results.emplace(tag, std::move(a));
    }
    std::vector<ConvergencePanel> panels;
    for (const std::string& tag : {std::string("eq"), std::string("s")})
      if (results.count(tag)) panels.push_back({&results.at(tag), tag == "eq" ? "from equal shares (eq)" : "from 97 % on route 1 (s)"});
    render_convergence_figure(out / "convergence.png", panels, demand);
    fmt::print("wrote {}/convergence.png\n", out.string());
    if (results.size() == 2 && results.at("eq").classes.list.size() == 1) {
      const AssignmentResult eq = results.at("eq").result.class_result(0), s = results.at("s").result.class_result(0);
      render_assignment_figures(out / "fig7.png", out / "fig8.png", eq, s, class_labels(results.at("eq").classes, demand)[0].route_names);
      fmt::print("wrote {}/fig7.png, fig8.png\n", out.string());
    }
  });
}

}  // namespace pedroute::cli
