// scenario: the scenario file (JSON, documented in docs/scenario-format.md). A Scenario only gathers
// the settings each module owns — the simulator's input (sim/world.hpp: geometry, grid, demand,
// model, dynamic potential, outputs), the route generator's and the assignment's — plus where it
// came from. parse_scenario() reads the file format and validate() (validate.hpp) checks the content;
// both throw ScenarioError naming file, JSON pointer and reason.
#pragma once

#include <filesystem>
#include <string>

#include "assign/assignment_settings.hpp"
#include "routes/route_settings.hpp"
#include "scenario/scenario_error.hpp"
#include "sim/world.hpp"

namespace pedroute {

struct Scenario : SimulationInput {
  std::filesystem::path source;  // the file it came from ("" if built in code)
  std::string description;
  RouteGeneratorSettings routes;
  AssignmentSettings assignment;
};

Scenario load_scenario(const std::filesystem::path& path);            // reads + parses + validates
Scenario parse_scenario(const std::string& json_text, const std::string& file_label);
std::string scenario_to_json(const Scenario& scenario);               // round-trips through parse

// Only the "model" section of a scenario file (or of a file holding just {"model": {...}}), parsed and
// checked as in a scenario; the file's other keys are not read. `pedroute verify --model` runs its
// tests with it (docs/verification.md).
ModelSettings load_model_section(const std::filesystem::path& path);
// The same from JSON text; errors name `file_label` (e.g. "<dict>" for Python's dicts).
ModelSettings parse_model_section(const std::string& json_text, const std::string& file_label);

// validate() (validate.hpp), then the world of the scenario (sim/world.hpp): declared beside the type,
// so every scenario — from a file or built in code — is checked before it runs. with_dynamic_potential:
// as for build_world(SimulationInput, bool).
World build_world(const Scenario& scenario, bool with_dynamic_potential = false);

}  // namespace pedroute
