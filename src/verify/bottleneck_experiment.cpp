#include "verify/bottleneck_experiment.hpp"

namespace pedroute::verify {

const BottleneckExperiment& wide_bottleneck_experiment() {
  // docs/data/ao-300-bottleneck.csv, whose header names the source.
  static constexpr BottleneckExperiment kRun{348, 3.00, 1.06, 7.162, 2.387, 3.393, 0.719, 2.971};
  return kRun;
}

}  // namespace pedroute::verify
