// dynamic: the dynamic potential ("one-shot assignment"; Kretz 2009, arXiv:0901.0170; Kretz et al.
// 2011, arXiv:1107.2004; spec §7). A travel-time field to one destination whose slowness rises
// where pedestrians are, recomputed every calculation interval, so pedestrians head for their
// estimated earliest arrival instead of the spatially shortest path.
// Choices (docs/dynamic-potential.md): the crowd's slowness comes from its density smoothed over a
// kernel and saturates at a dense group's 1 + g (crowd_slowness.hpp); the wall penalty of the static
// field (GridSettings) is part of the base slowness, so with nobody present T reproduces the static
// distance; the walking direction follows the static field plus the crowd's delay (read at the
// pedestrian for the density occupancy, ahead of it for the body-disc rules).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "dynamic/crowd_slowness.hpp"
#include "dynamic/dynamic_potential_setup.hpp"
#include "dynamic/dynamic_settings.hpp"
#include "dynamic/queue_discharge.hpp"
#include "field/distance_field.hpp"
#include "field/grid.hpp"
#include "field/marching_workspace.hpp"
#include "model/agents_view.hpp"

namespace pedroute {

// Slowness 1/F of a cell occupied by a pedestrian (spec §7; Kretz et al. 2011):
// 1 + max(0, g·(1 + h·(v·∇S)/(v0·|∇S|))), ∇S the static distance gradient at the pedestrian.
// Walking to the goal at v0 gives 1 + g(1 − h), standing 1 + g, walking against 1 + g(1 + h).
// Where ∇S or v0 vanishes the direction term is dropped (cost of a standing pedestrian).
double occupied_slowness(Vec2 velocity, double v0, Vec2 static_gradient, const DynamicPotentialSettings& settings);

class DynamicPotential {
 public:
  // setup: the static part for this destination (dynamic_potential_setup()); static_field: the static
  // distance field S to the same destination (for the v·∇S term and the blend). Both must outlive
  // this object; a setup may serve any number of DynamicPotentials at once (it is only read).
  DynamicPotential(const DynamicPotentialSetup& setup, const DistanceField& static_field);

  // Recompute T from the pedestrians heading to this destination (only those entries of `agents`
  // whose destination == destination_area are used, or all with settings.count_all).
  void update(const AgentsView& agents, int destination_area);

  // Desired direction at p: blend of the dynamic and static direction by impact (spec §7),
  // normalised. Before the first update() it is the static direction. The dynamic direction is
  // −∇(S + D) with the delay D read ahead (default) or −∇T (settings.direction).
  Vec2 direction(Vec2 p) const;

  const DistanceField& travel_time() const { return travel_time_; }
  const Grid& grid() const { return setup_->grid; }
  // 1/F per coarse cell of the last update (base slowness before the first); +∞ where not walkable.
  std::span<const double> slowness() const { return slowness_; }

 private:
  const DynamicPotentialSetup* setup_;
  const DistanceField* static_field_;
  DistanceField travel_time_;
  DistanceField delay_;                // T − empty time: the crowd's delay, ≥ 0
  std::vector<double> delay_values_;   // reused buffer
  std::vector<double> slowness_;       // reused buffer: 1/F with pedestrians
  std::vector<double> speed_;          // reused buffer: F handed to the solver
  std::vector<double> solution_;       // reused buffer: T from the solver
  CrowdSlowness crowd_;                // the crowd's added slowness (occupancy rule)
  std::vector<BodyDelay> bodies_;      // reused buffer: the pedestrians counted in this update
  MarchingWorkspace marcher_;          // Fast Marching with buffers kept between updates
  std::optional<QueueDischarge> queue_;  // the capacity estimate (settings.queue == Capacity)
  bool updated_ = false;
};

}  // namespace pedroute
