// One simulation run: place the demand, step the Social Force Model until everyone has arrived
// (or max_time_s), record per-pedestrian times, counting-line crossings and density maps.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/frame_sink.hpp"
#include "sim/density.hpp"
#include "sim/placement_error.hpp"
#include "sim/world.hpp"

namespace pedroute {

struct PedestrianRecord {
  int id = 0;
  int group = 0;          // index into scenario.demand
  int type = 0;           // index into scenario.model.types
  int route = -1;         // index into the group's routes, -1 = straight to destination
  double v0 = 0.0;
  double radius = 0.0;
  double scheduled_s = 0.0;  // when its demand made it due (timetable, flow; 0 for count groups)
  double created_s = 0.0;    // when it was placed: later than scheduled_s while the origin was full
  double premovement_s = 0.0;        // stands until created_s + premovement_s, then walks
  double measurement_entry_s = NAN;  // first step on any measurement area (NaN: never)
  double arrival_s = NAN;            // arrival at the destination (NaN: not arrived)
  int exit = -1;                     // the destination area it entered (index into geometry.areas)
};

struct LineCrossing {
  double time_s = 0.0;
  int pedestrian = 0;
  int direction = +1;  // +1: from the left of the line (a→b) to its right; −1 the other way
};

struct LineCounts {
  std::string name;
  int forward = 0;   // crossings with direction +1
  int backward = 0;  // crossings with direction −1
  std::vector<LineCrossing> crossings;
};

// Counting-line crossings are kept as two bits per line in one 64-bit word per pedestrian and step.
inline constexpr std::size_t kMaxCountingLines = 32;

struct RunOptions {
  std::uint64_t seed = 1;
  int threads = 1;                     // result is bit-identical for any value
  // Per demand group, pedestrians per route (must sum to the group's count). Empty: from the
  // scenario's route shares, realised deterministically (largest remainder) from shares and seed.
  std::vector<std::vector<int>> route_counts;
  // Per demand group, the route of each of its pedestrians in creation order (the order of
  // scheduled_departures); overrides route_counts for a group whose entry is not empty, e.g. for
  // shares per departure-time slice.
  std::vector<std::vector<int>> route_of;
  bool dynamic_potential = false;      // also on if scenario.dynamic_potential.enabled
  std::vector<double> density_times_s; // density maps averaged over [t − avg, t] for each t
  FrameSink* trajectories = nullptr;   // optional, e.g. a TrajectoryWriter
};

struct RunResult {
  std::vector<PedestrianRecord> pedestrians;  // every pedestrian created, by id
  double end_time_s = 0.0;
  int present_at_end = 0;       // still walking when the run stopped
  bool timed_out = false;       // stopped at max_time_s with pedestrians present
  std::vector<LineCounts> lines;
  std::vector<DensityMap> density_maps;

  // Global travel time (creation → arrival) statistics over arrived pedestrians.
  double mean_travel_time_s() const;
  double last_arrival_s() const;
  // Measured travel time (measurement entry → arrival); route = −2 for all routes.
  double mean_measured_travel_time_s(int group = 0, int route = -2) const;
};

// Throws PlacementError if a group does not fit into its origin, std::invalid_argument if the
// world's input or the options break a precondition validate() checks for scenarios.
RunResult simulate(const World& world, const RunOptions& options);


}  // namespace pedroute
