// pedroute simulate SCENARIO [--seed N] [--out DIR] [--threads N] [--dynamic-potential] [--view] ...
// One run: trajectories (SQLite, JuPedSim v2 layout, and CSV), per-pedestrian records, summary.json,
// counting-line series, density maps (CSV + PNG) at the scenario's or the given times.
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "common/threads.hpp"
#include "common/files.hpp"
#include "outputs/run_results.hpp"
#include "scenario/scenario.hpp"
#include "render/figures.hpp"
#include "sim/simulation.hpp"
#include "outputs/trajectory_writer.hpp"

namespace pedroute::cli {

void add_simulate_command(CLI::App& app) {
  struct Args {
    std::string scenario, out = "out/simulate";
    std::uint64_t seed = 1;
    int threads = 0;
    bool dynamic = false, no_trajectories = false, view = false;
    std::vector<double> density_times;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("simulate", "one simulation run with trajectories, summary and density maps");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--seed", args->seed, "random seed (a run is a pure function of scenario and seed)");
  cmd->add_option("--out", args->out, "output directory")->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads (0: all cores; the result does not depend on it)");
  cmd->add_flag("--dynamic-potential", args->dynamic, "walk by the dynamic potential (scenario settings or defaults)");
  cmd->add_flag("--no-trajectories", args->no_trajectories, "skip the trajectory files");
  cmd->add_flag("--view", args->view, "also write view.html, a player of the run (pedroute view)");
  cmd->add_option("--density-times", args->density_times, "density maps at these times [s] (default: the scenario's)")
      ->delimiter(',');
  cmd->callback([args] {
    const Scenario scenario = load_scenario(args->scenario);
    const World world = build_world(scenario);
    const SimulationInput& s = world.input;
    if (args->view && (args->no_trajectories || !s.output.trajectories))
      throw CLI::ValidationError("--view", "needs the trajectory file (no --no-trajectories, output.trajectories true)");
    const std::filesystem::path out(args->out);
    create_output_directory(out);
    RunOptions options;
    options.seed = args->seed;
    options.threads = thread_count(args->threads);
    options.dynamic_potential = args->dynamic;
    options.density_times_s = args->density_times.empty() ? s.output.density_times_s : args->density_times;
    std::unique_ptr<TrajectoryWriter> writer;
    if (s.output.trajectories && !args->no_trajectories) {
      writer = std::make_unique<TrajectoryWriter>(out / "trajectories.sqlite", world.walkable_wkt, s.output.fps,
                                                  s.model.time_step_s, out / "trajectories.csv");
      options.trajectories = writer.get();
    }
    RunResult result;
    try {
      result = simulate(world, options);
    } catch (const PlacementError& e) {
      throw ScenarioError(args->scenario, fmt::format("/demand/{}/count", e.group()), e.what());
    }
    if (writer) writer->finish();
    write_run_outputs(out, world, result, args->seed);
    if (args->view) write_run_view({out}, out / "view.html", 5.0, &scenario, "");
    for (const DensityMap& m : result.density_maps) {
      std::string png = density_file_name(m.time_s);
      png.replace(png.size() - 4, 4, ".png");
      render_density(out / png, s.geometry, m.lattice, m.density,
                     fmt::format("{}: density at t = {:g} s (seed {})", s.name, m.time_s, args->seed));
    }
    const TimeStats global = travel_time_stats(result, false);
    // Without arrivals there is no travel time to state (summary.json has null).
    const std::string arrivals =
        global.count == 0 ? std::string("nobody arrived")
                          : fmt::format("{} arrived, mean travel time {:.1f} s, last arrival {:.1f} s", global.count,
                                        global.mean, result.last_arrival_s());
    fmt::print("{}: {} pedestrians, {}{} -> {}\n", s.name, result.pedestrians.size(), arrivals,
               result.timed_out ? fmt::format(" (stopped at {:g} s with {} present)", result.end_time_s, result.present_at_end) : "",
               out.string());
    const std::vector<int> exits = destination_areas(world);
    if (exits.size() > 1)
      for (int area : exits) {
        const auto n = std::count_if(result.pedestrians.begin(), result.pedestrians.end(),
                                     [&](const PedestrianRecord& p) { return p.exit == area; });
        fmt::print("  left by {}: {} pedestrians\n", s.geometry.areas[area].name, n);
      }
  });
}

}  // namespace pedroute::cli
