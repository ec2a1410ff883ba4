// Density maps as in the seed's Figs. 9–11 (spec §8): a regular lattice (0.2 m); at each lattice
// point the number of pedestrians within a circle (2.2 m diameter) divided by the circle's area,
// averaged over the steps of a time window (1 s).
#pragma once

#include <vector>

#include "field/grid.hpp"
#include "model/agents_view.hpp"

namespace pedroute {

struct DensityMap {
  GridSpec lattice;             // lattice points are the cell centres
  double time_s = 0.0;          // end of the averaging window
  double window_s = 1.0;
  std::vector<double> density;  // P/m², NaN outside the walkable area
};

// Accumulates one map: add() each step inside the window, then result().
class DensityAccumulator {
 public:
  DensityAccumulator(const Grid& walkable_grid, double lattice_m, double diameter_m, double time_s,
                     double window_s);
  bool wants(double t) const { return t > time_s_ - window_s_ - 1e-9 && t <= time_s_ + 1e-9; }
  void add(const AgentsView& agents);
  DensityMap result() const;

 private:
  DensityMap map_;
  std::vector<double> sum_;
  int samples_ = 0;
  double radius_;
  double time_s_, window_s_;
};

}  // namespace pedroute
