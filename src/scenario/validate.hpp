// scenario: the content check of a scenario, whether it came from a file or was built in code.
// Parsing (scenario.hpp) checks the file format; validate() checks what the modules need of the
// content: every area a group names exists with the right kind, every type in a mix is known,
// shares have a positive sum, names are unique, the time step is positive, the grids fit in memory
// (grid_limits.hpp), and every origin reaches
// its destination leg by leg along each route on the grid the potentials use. It throws
// ScenarioError(scenario.source, JSON pointer, reason) on the first problem.
#pragma once

#include "scenario/scenario.hpp"

namespace pedroute {

void validate(const Scenario& scenario);

}  // namespace pedroute
