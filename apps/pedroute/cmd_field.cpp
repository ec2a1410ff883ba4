// pedroute field SCENARIO --target AREA --out DIR [--csv] [--order 1|2] [--no-wall-penalty]
// The distance map to one area: field.bin + field.json (+ field.csv) and field.png.
#include <filesystem>

#include <fmt/format.h>

#include "commands.hpp"
#include "field/distance_field.hpp"
#include "outputs/field_files.hpp"
#include "scenario/scenario.hpp"
#include "render/figures.hpp"

namespace pedroute::cli {

void add_field_command(CLI::App& app) {
  struct Args {
    std::string scenario, target, out;
    bool csv = false;
    int order = 2;
    bool no_wall_penalty = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("field", "distance map (Fast Marching) to one area, with a picture");
  cmd->add_option("scenario", args->scenario, "scenario JSON file")->required();
  cmd->add_option("--target", args->target, "name of the target area")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_flag("--csv", args->csv, "also write field.csv (x,y,value per walkable cell centre)");
  cmd->add_option("--order", args->order, "Fast Marching order (1 or 2)")->check(CLI::Range(1, 2));
  cmd->add_flag("--no-wall-penalty", args->no_wall_penalty, "plain geodesic distance (no slower band near walls)");
  cmd->callback([args] {
    const Scenario scenario = load_scenario(args->scenario);
    const Area* target = scenario.geometry.find_area(args->target);
    if (!target) throw ScenarioError(args->scenario, "/geometry/areas", fmt::format("no area named '{}'", args->target));
    const Grid grid = rasterise(scenario.geometry, scenario.grid.cell_size);
    const std::vector<double> speed =
        args->no_wall_penalty ? std::vector<double>{} : static_field_speed(grid, wall_segments(scenario.geometry), scenario.grid);
    FastMarchingOptions options;
    options.order = args->order;
    options.speed = speed;
    const DistanceField field = distance_to(grid, target->polygon, options);
    const std::filesystem::path out(args->out);
    write_field(out, field, target->name, grid, args->csv);
    render_field(out / "field.png", scenario.geometry, field, target->polygon,
                 fmt::format("{}: distance to '{}'{}", scenario.name.empty() ? args->scenario : scenario.name,
                             target->name, options.speed.empty() ? "" : " (with wall penalty)"));
    fmt::print("wrote {}/field.bin, field.json{}, field.png ({}x{} cells, h = {} m)\n", out.string(),
               args->csv ? ", field.csv" : "", grid.spec.nx, grid.spec.ny, grid.spec.h);
  });
}

}  // namespace pedroute::cli
