// Files of the route generator: routes.json (routes, intermediate areas and their polygons) and the
// routes picture — bands coloured simple / split / merging as the seed's Fig. 5, intermediate areas
// and route lines as its Fig. 6. Used by `pedroute routes` and `pedroute study`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "routes/route_generator.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {

std::string routes_json(const RouteSet& routes, double cell_size, bool wall_penalty);

// The whole route set; with `destination`, only the search for the ways to that destination area: its
// bands, the routes ending there and their intermediate areas (one picture per exit of a set).
void render_routes(const std::filesystem::path& path, const Scenario& scenario, const Grid& grid,
                   const RouteSet& routes, const std::string& title, const std::string& destination = {});

// One picture per destination area that ends routes of a destination set (routes-<area>.png, the name
// made file-safe), beside the whole set's picture. Returns the files written.
std::vector<std::filesystem::path> render_routes_per_exit(const std::filesystem::path& directory,
                                                          const Scenario& scenario, const Grid& grid,
                                                          const RouteSet& routes, const std::string& title);

}  // namespace pedroute
