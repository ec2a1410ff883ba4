// dynamic: what a scenario says about the dynamic potential (scenario "dynamic_potential" object,
// docs/dynamic-potential.md).
#pragma once

namespace pedroute {

// Which cells a pedestrian slows down in the dynamic potential (docs/dynamic-potential.md).
enum class Occupancy {
  Density,      // bodies smoothed over a kernel; slowness saturates at saturation_density (default)
  BodyCentre,   // cells whose centre lies in the body disc, plus the centre's cell (earlier rule)
  BodyOverlap,  // every cell the body disc overlaps
};
// Which gradient gives the dynamic walking direction.
enum class DynamicDirection {
  DelayAhead,  // −∇(S_fine + D), D = T − T_empty read ahead of the pedestrian (default)
  TravelTime,  // −∇T on the coarse grid, at the pedestrian
};
// What a queue costs in the travel time (docs/dynamic-potential.md, "Queues and capacity").
enum class QueueEstimate {
  Reference,  // as defined (Kretz et al. 2011): a dense group costs 1 + g(1 + h·cos) per metre
  Capacity,   // arrival no earlier than the people ahead have passed the exit at its capacity
              // (specific flow × the exit's width; a destination set's areas; default off)
};
struct DynamicPotentialSettings {
  bool enabled = false;
  double g = 1.5;
  double h = 0.7;
  double impact_percent = 100.0;  // blend of dynamic (100) and static (0) direction
  double interval_s = 1.0;
  double cell_size = 0.3;
  Occupancy occupancy = Occupancy::Density;
  double saturation_density = 2.15;  // P/m²: Fruin's walkway LOS E/F boundary (0.46 m²/P)
  double kernel_radius = 0.7;        // m: support of the smoothing kernel (Occupancy::Density)
  DynamicDirection direction = DynamicDirection::DelayAhead;
  bool count_all = false;            // false: only pedestrians bound for this field's destination
  double look_ahead_m = -1.0;        // where D's gradient is read ahead [m]; < 0: automatic (0 for
                                     // Density, 0.25 m + 1.5 cells for the body-disc rules)
  QueueEstimate queue = QueueEstimate::Reference;
  double specific_flow = 1.3;        // P/(m·s): an exit's capacity per metre of width (SFPE Handbook,
                                     // Nelson & Mowrer: the maximum specific flow of 1.3 P/(s·m))
};
const char* queue_estimate_name(QueueEstimate q);
const char* occupancy_name(Occupancy o);
const char* dynamic_direction_name(DynamicDirection d);

}  // namespace pedroute
