// verify: a measured wide bottleneck, the Jülich run 2009_AO_300 (docs/data/ao-300-bottleneck.csv, written
// by scripts/bottleneck_experiment from the trajectories PedPy ships; a unit test checks the two agree).
// The bottleneck test sets the model beside it (reported, not judged).
#pragma once

namespace pedroute::verify {

struct BottleneckExperiment {
  int persons;
  double width_m, length_m;
  double flow_p_per_s;                    // steady flow, 10th-90th percentile crossing of y = 0
  double specific_flow_p_per_ms;          // flow / width
  double density_in_bottleneck_p_per_m2;  // persons in the gap per frame over its area, 5-40 s
  double speed_in_bottleneck_m_per_s;     // their mean speed through it (+y), 5-40 s
  double start_density_p_per_m2;          // persons in the camera's view at the start over its area
};

const BottleneckExperiment& wide_bottleneck_experiment();

}  // namespace pedroute::verify
