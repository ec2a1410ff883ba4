// How big a grid over a geometry will be, computed in 64 bits before anything is allocated: the
// cell counts, whether flat int indices can address it, and what it costs in memory. Validation
// refuses scenarios whose grids do not fit (docs/scenario-format.md, "Limits").
#pragma once

#include <cstdint>

#include "geometry/geometry.hpp"

namespace pedroute {

struct GridSize {
  std::int64_t nx = 0;
  std::int64_t ny = 0;
  std::int64_t cells() const { return nx * ny; }
};

// The cells rasterise(geometry, h) would create over `box` (the same formula, without overflow:
// counts beyond kMaxGridSide are clamped to it, so cells() never overflows).
GridSize grid_size(const Box& box, double h);

// Cell indices are int (flat j*nx + i, and the Fast Marching padding adds 2 cells on every side):
// a grid is addressable while its padded cell count stays below 2^31.
inline constexpr std::int64_t kMaxGridSide = std::int64_t{1} << 31;
bool grid_is_addressable(const GridSize& size);

// Peak bytes of the static fields on a grid of `size` with `target_fields` distance fields (one per
// destination or intermediate area, at least one): the walkable mask (1 B/cell), the wall-penalty
// speed (8 B/cell), per field its values, gradient and stencil mask (17 B/cell) and, as an upper
// bound, one Fast Marching workspace per field solved in parallel (t, 1/F², state, source flag,
// heap position, padded mask: 23 B/cell). Measured against real runs in docs/performance.md.
std::uint64_t grid_memory_bytes(const GridSize& size, int target_fields);

// The smallest cell size, rounded up to a whole millimetre, at which the grid over `box` stays
// within `limit_bytes` (and addressable).
double cell_size_that_fits(const Box& box, int target_fields, std::uint64_t limit_bytes);

}  // namespace pedroute
