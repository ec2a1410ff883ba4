#include "model/pedestrian_type.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pedroute {

std::vector<PedestrianType> builtin_pedestrian_types(const SocialForceParams& params) {
  // IMO MSC.1/Circ.1238, walking speeds on flat terrain, uniform distributions (spec §4).
  struct Range { const char* name; double lo, hi; };
  const Range imo[] = {{"F<30", 0.93, 1.55}, {"F30-50", 0.71, 1.19}, {"F>50", 0.56, 0.94},
                       {"M<30", 1.11, 1.85}, {"M30-50", 0.97, 1.62}, {"M>50", 0.84, 1.40}};
  std::vector<PedestrianType> types;
  for (const Range& r : imo) {
    PedestrianType t;
    t.name = r.name;
    t.speed = {SpeedDistribution::Kind::Uniform, r.lo, r.hi};
    t.params = params;
    types.push_back(t);
  }
  PedestrianType weidmann;  // Weidmann (1993): free speed 1.34 ± 0.26 m/s
  weidmann.name = "weidmann";
  weidmann.speed = {SpeedDistribution::Kind::Normal, 1.34, 0.26};
  weidmann.params = params;
  types.push_back(weidmann);
  return types;
}

double max_desired_speed(const SpeedDistribution& s) {
  return s.kind == SpeedDistribution::Kind::Uniform ? std::max(s.a, s.b) : s.clip_max;
}

double draw_speed(const SpeedDistribution& s, SplitMix64& rng) {
  if (s.kind == SpeedDistribution::Kind::Uniform) return rng.uniform(s.a, s.b);
  // Box–Muller, clipped to [clip_min, clip_max].
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return std::clamp(s.a + s.b * z, s.clip_min, s.clip_max);
}

}  // namespace pedroute
