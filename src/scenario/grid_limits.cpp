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
}

}  // namespace pedroute
