#include "field/grid_size.hpp"

#include <algorithm>
#include <cmath>

namespace pedroute {
namespace {

std::int64_t cells_along(double extent, double h) {
  const double n = std::ceil(extent / h - 1e-9);  // rasterise()'s formula
  if (!(n >= 1.0)) return 1;                       // also NaN
  if (n >= static_cast<double>(kMaxGridSide)) return kMaxGridSide;
  return static_cast<std::int64_t>(n);
}

constexpr std::uint64_t kStaticBytesPerCell = 1 + 8;  // walkable mask, wall-penalty speed
constexpr std::uint64_t kFieldBytesPerCell = 17;     // values (8), gradient (2 x 4), full-block mask (1)
constexpr std::uint64_t kWorkspaceBytesPerCell = 23; // t (8), 1/F^2 (8), state (1), source (1), heap pos (4), mask (1)

}  // namespace

GridSize grid_size(const Box& box, double h) {
  return {cells_along(box.max.x - box.min.x, h), cells_along(box.max.y - box.min.y, h)};
}

bool grid_is_addressable(const GridSize& size) {
  if (size.nx >= kMaxGridSide || size.ny >= kMaxGridSide) return false;
  return (size.nx + 4) * (size.ny + 4) < kMaxGridSide;
}

std::uint64_t grid_memory_bytes(const GridSize& size, int target_fields) {
  const std::uint64_t fields = static_cast<std::uint64_t>(std::max(1, target_fields));
  const std::uint64_t per_cell = kStaticBytesPerCell + fields * (kFieldBytesPerCell + kWorkspaceBytesPerCell);
  const std::uint64_t cells = static_cast<std::uint64_t>(size.cells());
  // Saturate instead of wrapping: only the comparison with a limit matters beyond 2^64.
  if (cells > UINT64_MAX / per_cell) return UINT64_MAX;
  return cells * per_cell;
}

double cell_size_that_fits(const Box& box, int target_fields, std::uint64_t limit_bytes) {
  // Memory grows as 1/h²: start from that estimate, then step up by millimetres until it fits.
  const double w = box.max.x - box.min.x, hgt = box.max.y - box.min.y;
  const std::uint64_t per_cell = grid_memory_bytes({1, 1}, target_fields);
  const double cells_allowed = std::max(1.0, static_cast<double>(limit_bytes) / static_cast<double>(per_cell));
  double h = std::max(0.001, std::ceil(std::sqrt(std::max(w, 0.0) * std::max(hgt, 0.0) / cells_allowed) * 1000.0) / 1000.0);
  for (int k = 0; k < 100000; ++k, h += 0.001) {
    const GridSize s = grid_size(box, h);
    if (grid_is_addressable(s) && grid_memory_bytes(s, target_fields) <= limit_bytes) break;
  }
  return h;
}

}  // namespace pedroute
