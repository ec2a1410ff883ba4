// dynamic: the capacity estimate of the dynamic potential (docs/dynamic-potential.md, "Queues and
// capacity"). As defined (Kretz et al. 2011) a standing queue costs 1 + g(1 + h·cos) per metre
// whatever the door it waits for, so a queue at a 1 m exit looks as quick as one at a 2 m exit.
// Here nobody passes an exit before the people ahead of them have: via exit e the travel time at a
// cell is max(T_e, the time the pedestrians heading to e and nearer to it take to pass e at its
// capacity), T_e the crowd-aware travel time to e alone, capacity = specific flow × the exit's width;
// the estimate is the smallest over the exits. Who heads to which exit is the last update's choice
// at their cell (at first the nearest exit). Used only with settings.queue == Capacity.
#pragma once

#include <span>
#include <vector>

#include "dynamic/crowd_slowness.hpp"
#include "dynamic/dynamic_potential_setup.hpp"
#include "field/marching_workspace.hpp"

namespace pedroute {

class QueueDischarge {
 public:
  explicit QueueDischarge(const DynamicPotentialSetup& setup);

  // The travel time (out, per cell) with the crowd as the last CrowdSlowness::apply() put it on the
  // cells and `options.speed` its speed; v_ref, the counted pedestrians' mean free speed, turns the
  // discharge's seconds into the field's unit (metres walked freely).
  void solve(const CrowdSlowness& crowd, const FastMarchingOptions& options, double v_ref, MarchingWorkspace& marcher,
             std::vector<double>& out);

 private:
  const DynamicPotentialSetup* setup_;
  std::vector<double> capacity_;  // P/s per exit
  std::vector<int> choice_;       // per cell: the exit of the smallest estimate at the last update
  std::vector<int> next_choice_;
  std::vector<double> to_exit_;   // reused buffer: T_e
};

}  // namespace pedroute
