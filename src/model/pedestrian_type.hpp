// model: pedestrian types — free-speed distribution, body radius and Social Force parameters — and
// the built-in types every scenario has.
#pragma once

#include <string>
#include <vector>

#include "model/random.hpp"
#include "model/parameters.hpp"

namespace pedroute {

// Free-speed distribution of a pedestrian type.
struct SpeedDistribution {
  enum class Kind { Uniform, Normal } kind = Kind::Uniform;
  double a = 0.97;  // uniform: min; normal: mean
  double b = 1.62;  // uniform: max; normal: standard deviation
  double clip_min = 0.3;  // normal draws are clipped to [clip_min, clip_max]
  double clip_max = 2.5;
};

struct PedestrianType {
  std::string name;
  SpeedDistribution speed;
  // Body radius uniform in [min, max] (our assumption, calibrated with the stepping space:
  // docs/simulation.md, "Stepping space").
  double radius_min = 0.185;
  double radius_max = 0.235;
  SocialForceParams params;
};

// Built-in types, always defined: IMO MSC.1/Circ.1238 groups "F<30", "F30-50", "F>50", "M<30",
// "M30-50", "M>50" (uniform speed ranges, spec §4) and "weidmann" (normal 1.34 ± 0.26 m/s).
std::vector<PedestrianType> builtin_pedestrian_types(const SocialForceParams& params);

// The fastest desired speed a distribution can give (uniform: its max; normal: its upper clip).
double max_desired_speed(const SpeedDistribution& s);
// One desired speed drawn from the distribution (normal: Box–Muller, clipped).
double draw_speed(const SpeedDistribution& s, SplitMix64& rng);

}  // namespace pedroute
