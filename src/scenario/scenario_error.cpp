#include "scenario/scenario_error.hpp"

#include <fmt/format.h>

namespace pedroute {

ScenarioError::ScenarioError(std::string file, std::string pointer, std::string reason)
    : std::runtime_error(fmt::format("{}: {}: {}", file.empty() ? "<scenario>" : file,
                                     pointer.empty() ? "/" : pointer, reason)),
      file_(std::move(file)), pointer_(std::move(pointer)), reason_(std::move(reason)) {}

}  // namespace pedroute
