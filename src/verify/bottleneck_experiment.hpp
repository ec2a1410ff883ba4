// verify: two measured bottlenecks (docs/data/bottleneck-experiments.csv, written by
// scripts/bottleneck_experiment from trajectories PedPy ships; a unit test checks the two agree): a wide
// one, the Jülich run 2009_AO_300 (a 3 m gap), and an entrance gate 0.5 m wide (Adrian et al. 2020).
// The bottleneck test sets the model beside them in their own walls (reported, not judged).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "geometry/geometry.hpp"
#include "sim/simulation.hpp"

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
  Box waiting_area;                       // where the start density and the order kept are read
  double order_rho;                       // the order kept: order_kept() of the experiment
};

std::span<const BottleneckExperiment> bottleneck_experiments();

// The order a crowd keeps through a bottleneck, read as scripts/bottleneck_experiment reads the experiments:
// over the pedestrians who start (start_by_id, by pedestrian id) inside `waiting_area` and cross counting
// line `line`, Spearman's ρ between each one's start distance from `gap_centre` and its first crossing
// (1: strictly the nearest first). `with_v0` gets ρ between v0 and the first crossing over the same
// pedestrians (−1: strictly the fastest first).
struct OrderKept {
  double rho = 0.0, with_v0 = 0.0;
};
OrderKept order_kept(const RunResult& run, std::size_t line, const std::vector<Vec2>& start_by_id, const Box& waiting_area,
                     Vec2 gap_centre);

}  // namespace pedroute::verify
