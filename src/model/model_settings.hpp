// model: what a scenario says about the pedestrian model (scenario "model" object): the time step,
// when a run stops, the parameters every type starts from and the type table.
#pragma once

#include <string>
#include <vector>

#include "model/parameters.hpp"
#include "model/pedestrian_type.hpp"

namespace pedroute {

struct ModelSettings {
  double time_step_s = 0.05;
  double max_time_s = 1800.0;  // a run stops here even if pedestrians remain
  SocialForceParams params;    // defaults for every type (preset + overrides)
  std::vector<PedestrianType> types;  // built-ins plus the scenario's own / overridden; empty: the built-ins

  // The type table a run uses: `types`, or the built-ins with `params` if it is empty.
  std::vector<PedestrianType> resolved_types() const;
  const PedestrianType* find_type(const std::string& name) const;  // in `types`; nullptr if absent
};

}  // namespace pedroute
