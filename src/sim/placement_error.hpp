// sim: a demand group that cannot be placed (more pedestrians than its origin holds). The only
// error a valid scenario can still meet in a run: it names the group, not a file position; the CLI
// reports it as the group's "count" (scenario/validate.hpp checks everything else before a run).
#pragma once

#include <stdexcept>
#include <string>

namespace pedroute {

class PlacementError : public std::runtime_error {
 public:
  PlacementError(int group, const std::string& reason) : std::runtime_error(reason), group_(group) {}
  int group() const { return group_; }  // index into the demand

 private:
  int group_;
};

}  // namespace pedroute
