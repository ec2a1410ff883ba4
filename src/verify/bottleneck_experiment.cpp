#include "verify/bottleneck_experiment.hpp"

namespace pedroute::verify {

std::span<const BottleneckExperiment> bottleneck_experiments() {
  // docs/data/bottleneck-experiments.csv, whose header names the sources.
  static constexpr BottleneckExperiment kRuns[] = {
      {"ao-300", 348, 3.00, 1.06, 7.162, 2.387, 3.393, 0.719, 2.971},
      {"gate-050", 75, 0.50, 0.95, 1.154, 2.307, 3.266, 0.713, 1.999},
  };
  return kRuns;
}

}  // namespace pedroute::verify
