// scenario: a model section (load_model_section, scenario.hpp) applied to a scenario built elsewhere, so
// that `pedroute verify --model` and `pedroute calibrate --model` run their own scenarios with a user's
// model (docs/verification.md).
#pragma once

#include "scenario/scenario.hpp"

namespace pedroute {

// The model's time step and global parameters; each type the model names (a built-in or one of its own)
// takes that type's parameters and radii; any other type (e.g. a test's fixed-speed walkers) the global
// parameters and the radii of the model's "weidmann" type. The scenario's speeds and run length stay.
void apply_model(const ModelSettings& model, Scenario& scenario);

// The type whose body and parameters walkers get that a scenario defines itself: the model's "weidmann".
const PedestrianType& reference_type(const ModelSettings& model);

}  // namespace pedroute
