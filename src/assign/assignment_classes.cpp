#include "assign/assignment_classes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pedroute {

int departure_slice(double scheduled_s, double slice_s) {
  if (!(slice_s > 0.0)) return 0;
  return static_cast<int>(std::floor(std::max(0.0, scheduled_s) / slice_s));
}

int AssignmentClasses::class_of(int group, double scheduled_s) const {
  const int slice = departure_slice(scheduled_s, slice_s);
  for (int c = 0; c < static_cast<int>(list.size()); ++c) {
    const AssignmentClass& k = list[c];
    if (k.group == group && slice >= k.first_slice && slice <= k.last_slice) return c;
  }
  return -1;
}

bool AssignmentClasses::single_class(int group) const {
  return std::count_if(list.begin(), list.end(), [&](const AssignmentClass& k) { return k.group == group; }) == 1;
}

std::vector<std::pair<int, int>> merge_slices(const std::vector<int>& per_slice, int min_pedestrians) {
  std::vector<std::pair<int, int>> ranges;
  const int n = static_cast<int>(per_slice.size());
  if (n == 0) return ranges;
  int first = 0, in_class = 0;
  for (int s = 0; s < n; ++s) {
    in_class += per_slice[s];
    if (in_class >= min_pedestrians && in_class > 0) {
      ranges.emplace_back(first, s);
      first = s + 1;
      in_class = 0;
    }
  }
  if (first < n) {  // a remainder: short (or empty) slices at the end
    if (ranges.empty()) ranges.emplace_back(first, n - 1);
    else ranges.back().second = n - 1;
  }
  return ranges;
}

AssignmentClasses assignment_classes(const std::vector<DemandGroup>& demand, const std::vector<int>& groups,
                                     double slice_s, int min_pedestrians) {
  AssignmentClasses out;
  out.slice_s = slice_s > 0.0 ? slice_s : 0.0;
  for (int g : groups) {
    if (g < 0 || g >= static_cast<int>(demand.size()))
      throw std::invalid_argument("assignment: no demand group " + std::to_string(g));
    const DemandGroup& d = demand[g];
    if (d.routes.empty()) throw std::invalid_argument("assignment: demand group '" + d.name + "' lists no routes");
    const std::vector<double> times = scheduled_departures(d);
    if (times.empty()) throw std::invalid_argument("assignment: demand group '" + d.name + "' has no pedestrians");
    std::vector<int> per_slice(departure_slice(times.back(), out.slice_s) + 1, 0);
    for (double t : times) ++per_slice[departure_slice(t, out.slice_s)];
    for (const auto& [first, last] : merge_slices(per_slice, min_pedestrians)) {
      AssignmentClass k;
      k.group = g;
      k.first_slice = first;
      k.last_slice = last;
      for (int s = first; s <= last; ++s) k.pedestrians += per_slice[s];
      k.n_routes = static_cast<int>(d.routes.size());
      out.list.push_back(k);
    }
  }
  return out;
}

}  // namespace pedroute
