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
  std::vector<std::string> areas;  // intermediate areas then the destination (origin not repeated)
  double share = 1.0;
  std::string name;                // optional, e.g. "route 1"
};

struct DemandGroup {
  std::string name;
  std::string origin;
  std::string destination;
  int count = 0;               // all placed at t = 0 (seed §3) ...
  double flow_per_hour = 0.0;  // ... or a Poisson-free regular flow over [flow_start_s, flow_end_s)
  double flow_start_s = 0.0;
  double flow_end_s = 0.0;
  // Seed §3: men and women 30–50 (ASSUMPTION 50/50).
  std::vector<TypeShare> mix = {{"M30-50", 0.5}, {"F30-50", 0.5}};
  std::vector<RouteChoice> routes;  // empty: straight to the destination
  // Pre-movement (response) time, uniform in [min, max] s per pedestrian: it stands where it was
  // created until created + pre-movement, then walks (RiMEA test 5, IMO MSC.1/Circ.1533 test 5).
  double premovement_min_s = 0.0;
  double premovement_max_s = 0.0;
};

}  // namespace pedroute
