// The demand group an assignment works on (`pedroute assign`, the Python `assign`): the named one, or
// the first that lists routes, checked for what assignment needs. Errors name `file` and the group's
// JSON pointer.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace pedroute {

struct AssignmentGroup {
  int index = -1;                        // into scenario.demand
  int total = 0;                         // its pedestrians (count demand)
  std::vector<std::string> route_names;  // "route k" where a route has no name
};

AssignmentGroup assignment_group(const Scenario& scenario, const std::string& name, const std::string& file);

}  // namespace pedroute
