// pedroute assign SCENARIO --out DIR [--group NAME] [--method M] [--init equal|shortest-97|both]
//                 [--replications R] [--max-iterations K] [--seed S] [--threads T]
// Travel-time user equilibrium over the routes a demand group lists (route 1 = the shortest; a
// scenario without routes gets them from the route generator):
// iterations_<eq|s>.csv, assignment_<eq|s>.json, and with --init both the seed's Figs. 7 and 8.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "assign/assignment.hpp"
#include "outputs/assignment_files.hpp"
#include "assign/simulation_costs.hpp"
#include "commands.hpp"
#include "scenario/assignment_group.hpp"
#include "rank_output.hpp"
#include "common/progress.hpp"
#include "scenario/scenario.hpp"
#include "outputs/route_files.hpp"
#include "scenario/scenario_routes.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace pedroute::cli {

void add_assign_command(CLI::App& app) {
  struct Args {
    std::string scenario, out, group, method, init = "both";
    int replications = 0, max_iterations = 0, threads = 0;
    std::uint64_t seed = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("assign", "travel-time user-equilibrium route assignment (seed §3)");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--group", args->group, "demand group to assign (default: the first with routes)");
  cmd->add_option("--method", args->method, "seed | gawron | msa | vissim (default: the scenario's)")
      ->check(CLI::IsMember(method_names()));
  cmd->add_option("--init", args->init, "equal | shortest-97 | both (both: Figs. 7 and 8)")
      ->check(CLI::IsMember({"equal", "shortest-97", "both"}));
  cmd->add_option("--replications", args->replications, "runs averaged per iteration (default: the scenario's)")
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
    const AssignmentGroup job = assignment_group(scenario, args->group, args->scenario);
    const int group = job.index;

    AssignmentSettings settings = scenario.assignment;
    if (!args->method.empty()) settings.method = *method_from_name(args->method);
    if (args->replications > 0) settings.replications = args->replications;
    if (args->max_iterations > 0) settings.max_iterations = args->max_iterations;
    const std::vector<std::string>& names = job.route_names;
    const int n_routes = static_cast<int>(names.size());
    const int total = job.total;

    const World world = build_world(std::move(scenario));
    const RunFunction run = simulation_run_function(world, group, RunOptions{});
    const RankOutput rank_out(args->out);  // rank 0 writes; other MPI ranks write to scratch
    const std::filesystem::path& out = rank_out.path();
    std::map<std::string, AssignmentResult> results;
    const std::vector<std::string> inits =
        args->init == "both" ? std::vector<std::string>{"equal", "shortest-97"} : std::vector<std::string>{args->init};
    for (const std::string& init : inits) {
      settings.init = init;
      const std::string tag = init == "equal" ? "eq" : "s";
      Progress progress(fmt::format("assign ({}, {})", method_name(settings.method), tag), settings.max_iterations);
      const AssignmentResult res =
          assign(settings, total, n_routes, initial_shares(init, n_routes), run, args->seed, args->threads,
                 [&](const IterationRecord& it) {
                   progress.update(it.iteration, fmt::format("gap {:.4f}, spread {:.1f} s", it.relative_gap, it.spread_s));
                 });
      progress.finish();
      write_iterations_csv(out / fmt::format("iterations_{}.csv", tag), res);
      write_assignment_json(out / fmt::format("assignment_{}.json", tag), res, names);
      fmt::print("{} ({}): {} after {} iterations ({} runs); shares", method_name(res.method), tag,
                 res.converged ? "converged" : "stopped", res.iterations.size(), res.iterations.back().runs);
      for (int r = 0; r < n_routes; ++r) fmt::print(" {}={:.3f}", names[r], res.final_shares[r]);
      fmt::print("; overall mean {:.1f} s, relative gap {:.4f}\n", res.iterations.back().overall_mean_s,
                 res.iterations.back().relative_gap);
      results.emplace(tag, res);
    }
    if (results.size() == 2) {
      render_assignment_figures(out / "fig7.png", out / "fig8.png", results.at("eq"), results.at("s"), names);
      fmt::print("wrote {}/fig7.png, fig8.png\n", out.string());
    }
  });
}

}  // namespace pedroute::cli
