// The demand groups an assignment works on (`pedroute assign`, the Python `assign`, the study): the
// named ones, or every group that lists two or more routes, checked for what assignment needs (two
// routes, at least one pedestrian by count, flow or timetable). Errors name `file` and the group's
// JSON pointer.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace pedroute {

struct AssignmentGroup {
  int index = -1;                        // into scenario.demand
  int total = 0;                         // its pedestrians (count, or those its flow or timetable creates)
  std::vector<std::string> route_names;  // "route k" where a route has no name
};

// `names` empty: every group with two or more routes (in scenario order).
std::vector<AssignmentGroup> assignment_groups(const Scenario& scenario, const std::vector<std::string>& names,
                                               const std::string& file);

// One group: the named one, or the first that lists routes.
AssignmentGroup assignment_group(const Scenario& scenario, const std::string& name, const std::string& file);

}  // namespace pedroute
