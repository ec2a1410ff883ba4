// One simulation run: place the demand, step the Social Force Model until everyone has arrived
// (or max_time_s), record per-pedestrian times, counting-line crossings and density maps.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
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
// The same as Simulation(world, options), step() until it returns false, finish().
RunResult simulate(const World& world, const RunOptions& options);

// A pedestrian added to a running simulation from outside (a control loop): created at the current
// time, walking at once (no pre-movement), with its group's destination, routes and type mix.
struct AddedAgent {
  Vec2 position;
  int group = 0;             // index into scenario.demand
  std::optional<int> route;  // index into the group's routes; none: the first (without routes: -1, straight)
  double v0 = 0.0;           // desired speed [m/s]; 0: drawn from the group's mix
  double radius = 0.0;       // [m]; 0: drawn from the group's mix
};

// A run stepped from outside, one time step at a time: between steps the present pedestrians can be
// read, added and sent along another route (control loops; the Python module's Simulation).
class Simulation {
 public:
  // Places the count groups at t = 0 (throws as simulate()). `world` must outlive the simulation.
  Simulation(const World& world, RunOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // One time step. True while the run goes on: someone walking or still to come, time left.
  bool step();
  bool running() const;
  double time_s() const;
  AgentsView agents() const;             // the present pedestrians; valid until the next call changing them
  std::span<const int> targets() const;  // per present pedestrian (agents() order): its target (World)
  const std::vector<PedestrianRecord>& pedestrians() const;  // everyone created so far, by id
  // Adds a pedestrian, returns its id. std::invalid_argument with the reason if the group, route, v0
  // or radius do not exist or exceed the scenario's, or the spot is not walkable, too close to a wall
  // or overlaps a present pedestrian.
  int add_agent(const AddedAgent& agent);
  // Sends present pedestrian `id` along route `route` of its group, from that route's first area;
  // std::invalid_argument if it is not walking or the route does not exist.
  void set_route(int id, int route);
  // The run's result, as simulate() returns it; the simulation is spent afterwards.
  RunResult finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


}  // namespace pedroute
