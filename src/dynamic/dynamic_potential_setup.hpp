// dynamic: the part of a dynamic potential (spec §7) that depends on the scenario only — its coarse
// grid, the destination's cells, the slowness and the travel time with nobody present. Built once per
// scenario and destination (sim's World) and shared read-only by every run and thread; a run's
// DynamicPotential (dynamic_potential.hpp) keeps only what the crowd changes.
#pragma once

#include <span>
#include <vector>

#include "dynamic/dynamic_settings.hpp"
#include "field/distance_field.hpp"
#include "field/grid.hpp"
#include "geometry/stair_map.hpp"

namespace pedroute {

struct DynamicPotentialSetup {
  DynamicPotentialSettings settings;
  Grid grid;                          // coarse grid (settings.cell_size), thin walls closed (no leaks)
  std::vector<int> sources;           // the destination's cells (of every polygon of a set), sorted
  std::vector<double> base_slowness;  // 1/F with nobody present (wall penalty or 1, over the stair factor on a
                                      // stair); +∞ where not walkable
  DistanceField empty_time;           // T with nobody present and no stairs (S on the coarse grid): the
                                      // reference the delay is measured from
  DistanceField zero_delay;           // the delay T − empty_time with nobody present: 0 without stairs, the
                                      // stairs' extra time with them; +∞ where unreached
  StairMap stairs;                    // the geometry's stairs (their factors for the crowd's free speeds)
  std::vector<double> kernel_coverage;  // walkable share of the density kernel per cell (crowd_slowness.hpp)
  double look_ahead_m = 0.0;          // where the delay's gradient is read, ahead of the pedestrian
  // The capacity estimate only (settings.queue == Capacity; empty otherwise), per destination polygon
  // (exit): its cells, the geodesic distance to it (walls closed as above, no wall penalty: metres;
  // +∞ where unreached), the reached cells nearest first, and the width the crowd meets; per cell the
  // nearest exit (-1 where none is reached).
  struct Exit {
    std::vector<int> cells;
    std::vector<double> distance;
    std::vector<int> order;
    double width_m = 0.0;
  };
  std::vector<Exit> exits;
  std::vector<int> nearest_exit;
};

// geometry: the scenario's; destinations: the target polygon, or a destination set's polygons (T is
// then the earliest arrival at any of them); grid: the static field's grid settings, of which only
// the wall penalty is used (the cell size is settings.cell_size), so that T equals the static
// distance up to grid error when nobody is present, plus the extra time of the stairs on the way.
// Throws std::invalid_argument if cell_size, saturation_density or kernel_radius is not > 0.
// walls: wall_segments(geometry), which a world has already (its polygon algebra is the costly part
// of a plan with many obstacles); the overloads without it compute them.
DynamicPotentialSetup dynamic_potential_setup(const Geometry& geometry, std::span<const Segment> walls,
                                              std::span<const Polygon> destinations,
                                              const DynamicPotentialSettings& settings, const GridSettings& grid = {});
inline DynamicPotentialSetup dynamic_potential_setup(const Geometry& geometry, std::span<const Polygon> destinations,
                                                     const DynamicPotentialSettings& settings,
                                                     const GridSettings& grid = {}) {
  return dynamic_potential_setup(geometry, wall_segments(geometry), destinations, settings, grid);
}
inline DynamicPotentialSetup dynamic_potential_setup(const Geometry& geometry, const Polygon& destination,
                                                     const DynamicPotentialSettings& settings,
                                                     const GridSettings& grid = {}) {
  return dynamic_potential_setup(geometry, std::span<const Polygon>(&destination, 1), settings, grid);
}

}  // namespace pedroute
