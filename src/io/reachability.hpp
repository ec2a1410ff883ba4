// Reachability check of a scenario: every origin cell must reach its destination, leg by leg along
// each declared route (origin → first area → … → destination), on the grid the potentials use.
#pragma once

#include <string>

#include "io/scenario.hpp"

namespace pedroute {

// Rasterises at scenario.grid.cell_size and floods the walkable cells from each leg's target area
// (the cells where its Fast Marching field would be finite, field/reachable_cells.hpp); throws
// ScenarioError(file_label, "/demand/<i>/destination" or "/demand/<i>/routes/<r>/areas/<k>", reason)
// naming the first unreachable leg and one stranded point.
void validate_reachability(const Scenario& scenario, const std::string& file_label);

}  // namespace pedroute
