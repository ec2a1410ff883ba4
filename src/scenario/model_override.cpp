#include "scenario/model_override.hpp"

#include <stdexcept>

namespace pedroute {

const PedestrianType& reference_type(const ModelSettings& model) {
  const PedestrianType* t = model.find_type("weidmann");
  if (t == nullptr) throw std::logic_error("the model has no 'weidmann' type");  // a built-in: always there
  return *t;
}

void apply_model(const ModelSettings& model, Scenario& scenario) {
  scenario.model.time_step_s = model.time_step_s;
  scenario.model.params = model.params;
  const PedestrianType& reference = reference_type(model);
  for (PedestrianType& t : scenario.model.types) {
    const PedestrianType* named = model.find_type(t.name);
    const PedestrianType& body = named != nullptr ? *named : reference;
    t.params = named != nullptr ? named->params : model.params;
    t.radius_min = body.radius_min, t.radius_max = body.radius_max;
  }
}

}  // namespace pedroute
