// pedroute routes SCENARIO --out DIR [--band-width M] [--geodesic]
// Automatic route alternatives (seed §2, docs/routes.md): routes.json, routes.png (bands coloured
// simple / split / merging as the seed's Fig. 5, intermediate areas and route lines as its Fig. 6)
// and scenario-with-routes.json, ready for `pedroute simulate`.
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "common/files.hpp"
#include "scenario/scenario.hpp"
#include "outputs/route_files.hpp"
#include "scenario/scenario_routes.hpp"

namespace pedroute::cli {

void add_routes_command(CLI::App& app) {
  struct Args {
    std::string scenario, out;
    double band_width = 0.0;
    bool geodesic = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("routes", "automatic route alternatives with intermediate destination areas");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--band-width", args->band_width, "Δ in metres (default: the scenario's routes.band_width_m)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--geodesic", args->geodesic,
                "cut areas on the plain geodesic distance, even if the scenario uses the wall penalty");
  cmd->callback([args] {
    Scenario scenario = load_scenario(args->scenario);
    RouteGeneratorSettings requested = scenario.routes;
    if (args->band_width > 0.0) requested.band_width_m = args->band_width;
    const GeneratedRoutes generated = with_generated_routes(scenario, requested, args->geodesic);
    const RouteGeneratorSettings& settings = generated.settings;
    const Grid& grid = generated.grid;
    const RouteSet& routes = generated.routes;
    const bool wall_penalty = scenario.grid.wall_penalty && !args->geodesic;

    const std::filesystem::path out(args->out);
    create_output_directory(out);
    write_file_atomically(out / "routes.json", routes_json(routes, grid.spec.h, wall_penalty));
    const std::string name = scenario.name.empty() ? args->scenario : scenario.name;
    render_routes(out / "routes.png", scenario, grid, routes,
                  fmt::format("{}: {} route(s), Δ = {:g} m", name, routes.routes.size(), settings.band_width_m));
    const std::vector<std::filesystem::path> per_exit = render_routes_per_exit(out, scenario, grid, routes, name);
    write_file_atomically(out / "scenario-with-routes.json", scenario_to_json(generated.scenario));

    for (const Route& r : routes.routes) {
      std::string via;
      for (std::size_t k = 0; k + 1 < r.areas.size(); ++k) via += (k ? ", " : "") + r.areas[k];
      fmt::print("{}: {} -> {} {}, {:.2f} m\n", r.name, r.origin, r.destination,
                 via.empty() ? std::string("direct") : "via [" + via + "]", r.length_m);
    }
    std::string pictures = "routes.png";
    for (const std::filesystem::path& p : per_exit) pictures += ", " + p.filename().string();
    fmt::print("wrote {}/routes.json, {}, scenario-with-routes.json ({} areas, δ = {:g} m, h = {:g} m)\n",
               out.string(), pictures, routes.areas.size(), routes.slice_m, grid.spec.h);
  });
}

}  // namespace pedroute::cli
