#include "model/parameters.hpp"

namespace pedroute {

std::optional<SocialForceParams> social_force_preset(const std::string& name) {
  SocialForceParams p;  // reference-tool defaults (spec §3)
  if (name == "viswalk") return p;
  // Johansson, Helbing & Shukla (2007), Table 1 fits; one interaction term each, rigid discs as fitted.
  p.stepping_space_s = 0.0;
  if (name == "johansson-circular") {
    p.use_mean = false;
    p.a_iso = 0.42, p.b_iso = 1.65, p.lambda = 0.12;
    return p;
  }
  if (name == "johansson-elliptical-1" || name == "johansson-elliptical-2") {
    p.use_iso = false;
    if (name == "johansson-elliptical-1") {
      p.a_mean = 0.11, p.b_mean = 1.19, p.lambda = 0.16, p.vd_s = 0.5;
    } else {
      p.a_mean = 0.04, p.b_mean = 3.22, p.lambda = 0.06, p.vd_s = 0.5;
    }
    return p;
  }
  return std::nullopt;
}

}  // namespace pedroute
