// Size check of a scenario's grids before anything is allocated: the static potential grid
// (grid.cell_size), the dynamic potential's grid (dynamic_potential.cell_size) and the density maps'
// lattice (output.density.lattice_m) must be addressable with int cell indices and their estimated
// memory (field/grid_size.hpp) must stay within grid.memory_limit_mb.
#pragma once

#include <string>

#include "scenario/scenario.hpp"

namespace pedroute {

// Throws ScenarioError(file_label, "/grid/cell_size", "/dynamic_potential/cell_size" or
// "/output/density/lattice_m", reason) with the cell counts, the estimated bytes, the limit and the
// cell size that would fit.
void validate_grid_size(const Scenario& scenario, const std::string& file_label);

}  // namespace pedroute
