// Which walkable cells are connected to a set of source cells through walkable 4-neighbours: the
// cells where Fast Marching from those sources would be finite (it spreads along the same four
// neighbours), found by a flood fill at a few instructions per cell instead of a heap-ordered march.
// Scenario validation uses it for reachability, where only finiteness matters.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "field/grid.hpp"

namespace pedroute {

// 1 for every walkable cell reachable from `sources` (sources off the grid or on blocked cells are
// ignored), 0 elsewhere; size grid.spec.size().
std::vector<std::uint8_t> reachable_cells(const Grid& grid, std::span<const int> sources);

}  // namespace pedroute
