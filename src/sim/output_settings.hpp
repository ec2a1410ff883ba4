// sim: what a run records besides the per-pedestrian times (scenario "output" object): trajectory
// frames and density maps (seed Figs. 9–11, spec §8).
#pragma once

#include <vector>

namespace pedroute {

struct DensitySettings {
  double lattice_m = 0.2;
  double diameter_m = 2.2;
  double average_s = 1.0;
};

struct OutputSettings {
  double fps = 10.0;
  std::vector<double> density_times_s;  // density pictures at these times
  DensitySettings density;
  bool trajectories = true;
};

}  // namespace pedroute
