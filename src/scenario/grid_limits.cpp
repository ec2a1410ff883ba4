#include "scenario/grid_limits.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "field/grid_size.hpp"

namespace pedroute {
namespace {

std::string bytes_text(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= 1e12) return fmt::format("{:.1f} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  return fmt::format("{:.0f} MB", b / 1e6);
}

void check_grid(const Geometry& geometry, double h, int fields, double limit_mb, const std::string& file_label,
                const std::string& pointer, const char* what) {
  const Box box = bounding_box(geometry);
  const GridSize size = grid_size(box, h);
  const std::uint64_t limit = static_cast<std::uint64_t>(std::min(limit_mb * 1e6, 1.8e19));
  const std::uint64_t bytes = grid_memory_bytes(size, fields);
  const bool addressable = grid_is_addressable(size);
  if (addressable && bytes <= limit) return;
  const std::string cells = fmt::format("{} x {} = {} cells of {} m", size.nx, size.ny, size.cells(), h);
  const double fits = cell_size_that_fits(box, fields, limit);
  if (!addressable)
    throw ScenarioError(file_label, pointer,
                        fmt::format("the {} would have {}: more than 2^31 cells, which pedroute cannot index; "
                                    "a cell size of {} m or more would fit the memory limit of {} MB",
                                    what, cells, fits, limit_mb));
  throw ScenarioError(file_label, pointer,
                      fmt::format("the {} would have {} and need about {} ({} bytes, {} distance field(s)), above "
                                  "the memory limit of {} MB (grid.memory_limit_mb); a cell size of {} m would fit",
                                  what, cells, bytes_text(bytes), bytes, std::max(1, fields), limit_mb, fits));
}

// The density maps' lattice (sim/density.hpp) spans the potential grid: per map and lattice point a
// density and a running sum (16 B). Each time of output.density_times_s (at least one: the command
// line can ask for maps) holds one map for the whole run.
void check_density_lattice(const Scenario& scenario, const std::string& file_label) {
  const double h = scenario.output.density.lattice_m;
  const Box box = bounding_box(scenario.geometry);
  const GridSize size = grid_size(box, h);
  const double maps = static_cast<double>(std::max<std::size_t>(1, scenario.output.density_times_s.size()));
  const double limit_mb = scenario.grid.memory_limit_mb;
  const double bytes = 16.0 * static_cast<double>(size.cells()) * maps;
  if (grid_is_addressable(size) && bytes <= limit_mb * 1e6) return;
  const double area = std::max(box.max.x - box.min.x, 1e-3) * std::max(box.max.y - box.min.y, 1e-3);
  const double fits = std::ceil(std::sqrt(16.0 * maps * area / (limit_mb * 1e6)) * 1000.0) / 1000.0;
  throw ScenarioError(file_label, "/output/density/lattice_m",
                      fmt::format("the density maps' lattice would have {} x {} = {} points of {} m and need about {} "
                                  "for {:g} map(s), above the memory limit of {} MB (grid.memory_limit_mb); a lattice "
                                  "of {} m would fit",
                                  size.nx, size.ny, size.cells(), h, bytes_text(static_cast<std::uint64_t>(std::min(bytes, 1.8e19))),
                                  maps, limit_mb, std::max(fits, 0.001)));
}

}  // namespace

void validate_grid_size(const Scenario& scenario, const std::string& file_label) {
  // One static field per area a pedestrian can walk to (world.cpp builds exactly these).
  int targets = 0, destinations = 0;
  for (const Area& a : scenario.geometry.areas) {
    targets += a.kind == AreaKind::Destination || a.kind == AreaKind::Intermediate;
    destinations += a.kind == AreaKind::Destination;
  }
  check_grid(scenario.geometry, scenario.grid.cell_size, targets, scenario.grid.memory_limit_mb, file_label,
             "/grid/cell_size", "potential grid");
  // The dynamic potential can be switched on from the command line, so its grid is checked always.
  check_grid(scenario.geometry, scenario.dynamic_potential.cell_size, destinations, scenario.grid.memory_limit_mb,
             file_label, "/dynamic_potential/cell_size", "dynamic potential's grid");
  check_density_lattice(scenario, file_label);
}

}  // namespace pedroute
