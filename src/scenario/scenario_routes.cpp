#include "scenario/scenario_routes.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace pedroute {

RouteSet generate_scenario_routes(const Scenario& scenario, const Grid& grid, const RouteGeneratorSettings& settings,
                                  bool geodesic) {
  // Areas are cut on the fields the simulation walks by, so that their edges are its iso-lines.
  RouteGeneratorOptions options;
  const std::vector<double> speed =
      geodesic ? std::vector<double>{} : static_field_speed(grid, wall_segments(scenario.geometry), scenario.grid);
  options.speed = speed;
  std::set<std::pair<std::string, std::vector<std::string>>> pairs;
  for (const DemandGroup& g : scenario.demand) pairs.insert({g.origin, g.destinations});
  options.pairs.assign(pairs.begin(), pairs.end());  // none: every origin × destination
  return generate_routes(scenario.geometry, grid, settings, options);
}

void apply_routes(Scenario& scenario, const RouteSet& routes) {
  auto& areas = scenario.geometry.areas;
  for (const IntermediateArea& ia : routes.areas) {
    if (ia.polygons.empty()) continue;
    Area area{ia.name, AreaKind::Intermediate, ia.polygons.front()};
    auto it = std::find_if(areas.begin(), areas.end(), [&](const Area& a) { return a.name == ia.name; });
    if (it == areas.end()) areas.push_back(std::move(area));
    else if (it->kind == AreaKind::Intermediate) *it = std::move(area);
    else throw std::invalid_argument("apply_routes: area name '" + ia.name + "' is taken by a non-intermediate area");
  }
  for (DemandGroup& group : scenario.demand) {
    std::vector<RouteChoice> choices;
    for (const Route& r : routes.routes)
      if (r.origin == group.origin && r.destinations == group.destinations) choices.push_back({r.areas, 0.0, r.name});
    if (choices.empty()) continue;
    for (RouteChoice& c : choices) c.share = 1.0 / static_cast<double>(choices.size());
    group.routes = std::move(choices);
  }
}

GeneratedRoutes with_generated_routes(const Scenario& scenario, RouteGeneratorSettings settings, bool geodesic) {
  settings.slice_m = std::min(settings.slice_m, settings.band_width_m);
  GeneratedRoutes out{settings, rasterise(scenario.geometry, scenario.grid.cell_size), {}, scenario};
  out.routes = generate_scenario_routes(scenario, out.grid, settings, geodesic);
  apply_routes(out.scenario, out.routes);
  out.scenario.routes = settings;
  return out;
}

}  // namespace pedroute
