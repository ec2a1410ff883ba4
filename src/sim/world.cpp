#include "sim/world.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace pedroute {

int World::area_index(const std::string& name) const {
  const auto& areas = input.geometry.areas;
  for (std::size_t a = 0; a < areas.size(); ++a)
    if (areas[a].name == name) return static_cast<int>(a);
  return -1;
}

World build_world(SimulationInput input) {
  World world;
  world.input = std::move(input);
  const SimulationInput& sc = world.input;
  world.grid = rasterise(sc.geometry, sc.grid.cell_size);
  world.walls = wall_segments(sc.geometry);

  // Targets: destinations and intermediate areas, plus any area a route or group names.
  const std::size_t n = sc.geometry.areas.size();
  std::vector<char> is_target(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    const AreaKind k = sc.geometry.areas[a].kind;
    is_target[a] = (k == AreaKind::Destination || k == AreaKind::Intermediate);
  }
  for (const DemandGroup& g : sc.demand) {
    if (const int d = world.area_index(g.destination); d >= 0) is_target[d] = 1;
    for (const RouteChoice& r : g.routes)
      for (const std::string& name : r.areas)
        if (const int d = world.area_index(name); d >= 0) is_target[d] = 1;
  }

  const std::vector<double> speed = static_field_speed(world.grid, world.walls, sc.grid);
  FastMarchingOptions options;
  options.speed = speed;
  world.fields.resize(n);
  // One independent Fast Marching per target: deterministic whatever the scheduling.
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t a) {
    if (is_target[a]) world.fields[a] = distance_to(world.grid, sc.geometry.areas[a].polygon, options);
  });
  return world;
}

}  // namespace pedroute
