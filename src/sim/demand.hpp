// sim: demand — who walks from where to where, when, of which types and on which routes (scenario
// "demand" array, docs/scenario-format.md).
#pragma once

#include <string>
#include <vector>

namespace pedroute {

struct TypeShare {
  std::string type;
  double share = 1.0;
};

struct RouteChoice {
  std::vector<std::string> areas;  // intermediate areas then one of the group's destinations
  double share = 1.0;
  std::string name;                // optional, e.g. "route 1"
};

// A piecewise-constant inflow: `per_hour` pedestrians per hour, evenly spaced, over [start_s, end_s).
struct FlowPeriod {
  double start_s = 0.0;
  double end_s = 0.0;
  double per_hour = 0.0;
};

// A timetabled batch: `count` pedestrians due at `time_s` (a train of 400 at t = 120 s). Those that
// find no room in the origin wait and enter as space frees (their delay is reported).
struct Batch {
  double time_s = 0.0;
  int count = 0;
};

struct DemandGroup {
  std::string name;
  std::string origin;
  // One destination area, or several (a destination set, e.g. every exit of a hall): a pedestrian
  // has arrived when it enters any of them.
  std::vector<std::string> destinations;
  // How many, when — exactly one of the three is used:
  int count = 0;                   // all placed at t = 0 (seed §3) ...
  std::vector<FlowPeriod> flow;    // ... or regular inflows over time ...
  std::vector<Batch> timetable;    // ... or batches at given times.
  // Seed §3: men and women 30–50 (ASSUMPTION 50/50).
  std::vector<TypeShare> mix = {{"M30-50", 0.5}, {"F30-50", 0.5}};
  std::vector<RouteChoice> routes;  // empty: straight to the (nearest) destination
  // Pre-movement (response) time, uniform in [min, max] s per pedestrian: it stands where it was
  // created until created + pre-movement, then walks (RiMEA test 5, IMO MSC.1/Circ.1533 test 5).
  double premovement_min_s = 0.0;
  double premovement_max_s = 0.0;

  bool over_time() const { return !flow.empty() || !timetable.empty(); }
};

// When the group's pedestrians are due, in creation order (non-decreasing): `count` zeros; for
// each flow period start + k·3600/per_hour while < end; each batch's time `count` times.
std::vector<double> scheduled_departures(const DemandGroup& group);

}  // namespace pedroute
