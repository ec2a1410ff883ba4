// Numbers in the output JSON files: NaN (an unknown value) as null. Private to outputs (nlohmann_json
// is a private dependency of the module).
#pragma once

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

namespace pedroute {

inline nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

inline nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(number_or_null(x));
  return a;
}

}  // namespace pedroute
