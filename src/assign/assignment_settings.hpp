// assign: what a scenario says about the route assignment (scenario "assignment" object,
// docs/scenario-format.md) and the one table of method names every reader and writer uses.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pedroute {

enum class AssignmentMethod { Seed, Gawron, Msa, Vissim };

struct AssignmentSettings {
  AssignmentMethod method = AssignmentMethod::Seed;
  std::string init = "equal";  // "equal" | "shortest-97"
  int replications = 1;
  int max_iterations = 60;
  double spread_tolerance_s = 0.5;  // seed: all loaded routes within 0.5 s
  double gap_tolerance = 0.005;     // relative gap for the better methods
  // Departure-time slices (assignment_classes.hpp): 0 = one class per group; otherwise shares per
  // group and slice of this width, slices with fewer than min_class_pedestrians merged.
  double slice_s = 0.0;
  int min_class_pedestrians = 40;  // = kDefaultMinClassPedestrians
};

std::string method_name(AssignmentMethod method);  // "seed" | "gawron" | "msa" | "vissim"
std::optional<AssignmentMethod> method_from_name(std::string_view name);
std::vector<std::string> method_names();  // in declaration order

}  // namespace pedroute
