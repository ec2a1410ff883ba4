#include "model/model_settings.hpp"

namespace pedroute {

std::vector<PedestrianType> ModelSettings::resolved_types() const {
  return types.empty() ? builtin_pedestrian_types(params) : types;
}

const PedestrianType* ModelSettings::find_type(const std::string& name) const {
  for (const PedestrianType& t : types)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace pedroute
