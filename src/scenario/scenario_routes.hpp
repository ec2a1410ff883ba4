// scenario: the route generator applied to a scenario — routes for its demand's origin/destination
// pairs, cut on the fields its pedestrians walk by, and written back into its demand groups.
#pragma once

#include "field/grid.hpp"
#include "routes/route_generator.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {

// Routes for every origin/destination pair of the scenario's demand, cut on the wall-penalty field
// the simulation walks by (unless geodesic or the scenario has no wall penalty).
RouteSet generate_scenario_routes(const Scenario& scenario, const Grid& grid, const RouteGeneratorSettings& settings,
                                  bool geodesic = false);

// Adds the intermediate areas (AreaKind::Intermediate, the largest polygon of each) to the scenario's
// geometry, replacing same-named intermediate areas, and gives every demand group whose origin and
// destination have routes those routes with equal shares. Groups without a generated route keep theirs.
void apply_routes(Scenario& scenario, const RouteSet& routes);

// Generate, then apply: the routes of `settings` (slice_m clamped to band_width_m) on the scenario's
// grid, and a copy of the scenario that lists them (its `routes` settings set to those used).
struct GeneratedRoutes {
  RouteGeneratorSettings settings;
  Grid grid;
  RouteSet routes;
  Scenario scenario;
};
GeneratedRoutes with_generated_routes(const Scenario& scenario, RouteGeneratorSettings settings, bool geodesic = false);

}  // namespace pedroute
