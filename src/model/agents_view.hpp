// model: read-only view of the pedestrians present at one instant, handed to observers (trajectory
// writer, density maps, counting lines) and to the dynamic potential. Flat arrays, one entry per
// present pedestrian; `id` is the stable pedestrian id (index into RunResult::pedestrians).
#pragma once

#include <span>

#include "geometry/geometry.hpp"

namespace pedroute {

struct AgentsView {
  double time_s = 0.0;
  long frame = 0;                       // simulation step number
  std::span<const int> id;
  std::span<const Vec2> position;
  std::span<const Vec2> velocity;
  std::span<const double> v0;           // desired speed
  std::span<const double> radius;
  std::span<const int> destination;     // area index of the final destination
  std::size_t size() const { return id.size(); }
};

}  // namespace pedroute
