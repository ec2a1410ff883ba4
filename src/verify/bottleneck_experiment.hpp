// verify: two measured bottlenecks (docs/data/bottleneck-experiments.csv, written by
// scripts/bottleneck_experiment from trajectories PedPy ships; a unit test checks the two agree): a wide
// one, the Jülich run 2009_AO_300 (a 3 m gap), and an entrance gate 0.5 m wide (Adrian et al. 2020).
// The bottleneck test sets the model beside them in their own walls (reported, not judged).
#pragma once

#include <span>
#include <string_view>

namespace pedroute::verify {

struct BottleneckExperiment {
  std::string_view run;  // "ao-300", "gate-050"
  int persons;
  double width_m, length_m;
  double flow_p_per_s;                    // steady flow, 10th-90th percentile first crossing
  double specific_flow_p_per_ms;          // flow / width
  double density_in_bottleneck_p_per_m2;  // persons in the gap per frame over the measured stretch
  double speed_in_bottleneck_m_per_s;     // their mean speed through it
  double start_density_p_per_m2;          // persons in the waiting area at the start over its area
};

std::span<const BottleneckExperiment> bottleneck_experiments();

}  // namespace pedroute::verify
