// assign: the classes of a multi-class assignment. A class is the pedestrians of one demand group
// scheduled (PedestrianRecord::scheduled_s) within one departure-time window; each class has its own
// route shares. Without slicing every group is one class. The seed (§3) suggests "the assignment
// separate for different time slices" and warns that small populations make it oscillate ("each
// pedestrian makes up for about 3 % of the route choice ratio" with 32 pedestrians), so slices with
// fewer than a minimum of pedestrians are merged into a neighbour (merge_slices).
#pragma once

#include <utility>
#include <vector>

#include "sim/demand.hpp"

namespace pedroute {

// Below this many pedestrians per replication a slice is merged (docs/assignment.md): one pedestrian
// is then at most 2.5 % of a class's route choice ratio, finer than the seed's 3 % that oscillated.
inline constexpr int kDefaultMinClassPedestrians = 40;

struct AssignmentClass {
  int group = 0;        // index into the demand groups
  int first_slice = 0;  // departure slices [first_slice, last_slice] (both 0 without slicing)
  int last_slice = 0;
  int pedestrians = 0;  // per replication
  int n_routes = 0;     // the group's routes
};

struct AssignmentClasses {
  double slice_s = 0.0;  // 0: no slicing
  std::vector<AssignmentClass> list;

  // The class of a pedestrian of `group` scheduled at `scheduled_s`; −1 if none (group not assigned).
  int class_of(int group, double scheduled_s) const;
  // True if the group's pedestrians are all in one class (its routes can be given as counts).
  bool single_class(int group) const;
};

// The departure slice of a scheduled time: ⌊t / slice_s⌋, 0 without slicing (slice_s ≤ 0).
int departure_slice(double scheduled_s, double slice_s);

// Groups consecutive slices (pedestrians per slice, in time order) into classes of at least
// `min_pedestrians`: slices are taken in order until the class has that many, then a new class
// starts; a short remainder at the end joins the class before it. Empty slices join whichever class
// covers them. Returns the inclusive slice range of each class; one class if the total is short.
std::vector<std::pair<int, int>> merge_slices(const std::vector<int>& per_slice, int min_pedestrians);

// The classes of `groups` (indices into `demand`, each with at least one route and one pedestrian),
// group by group in the given order, each group's classes in time order.
AssignmentClasses assignment_classes(const std::vector<DemandGroup>& demand, const std::vector<int>& groups,
                                     double slice_s, int min_pedestrians = kDefaultMinClassPedestrians);

}  // namespace pedroute
