// Files of the route generator: routes.json (routes, intermediate areas and their polygons) and the
// routes picture — bands coloured simple / split / merging as the seed's Fig. 5, intermediate areas
// and route lines as its Fig. 6. Used by `pedroute routes` and `pedroute study`.
#pragma once

#include <filesystem>
#include <string>

#include "routes/route_generator.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {

std::string routes_json(const RouteSet& routes, double cell_size, bool wall_penalty);

void render_routes(const std::filesystem::path& path, const Scenario& scenario, const Grid& grid,
                   const RouteSet& routes, const std::string& title);

}  // namespace pedroute
