// Helpers shared by the dynamic-potential unit tests: the static field as the simulation builds it,
// and flat storage behind an AgentsView.
#pragma once

#include <vector>

#include "dynamic/dynamic_potential.hpp"

namespace pedroute::test {

// Static distance field as the simulation builds it (spec §2): fine grid, optional wall penalty.
inline DistanceField static_field(const Geometry& g, const Polygon& target, const GridSettings& gs) {
  const Grid grid = rasterise(g, gs.cell_size);
  FastMarchingOptions opt;
  const std::vector<double> speed = static_field_speed(grid, wall_segments(g), gs);  // empty: F = 1
  opt.speed = speed;
  return distance_to(grid, target, opt);
}

// Flat storage behind an AgentsView.
struct Crowd {
  std::vector<int> id, destination;
  std::vector<Vec2> position, velocity;
  std::vector<double> v0, radius;
  void add(Vec2 p, Vec2 v, int dest, double speed = 1.3, double r = 0.25) {
    id.push_back(static_cast<int>(id.size()));
    position.push_back(p);
    velocity.push_back(v);
    v0.push_back(speed);
    radius.push_back(r);
    destination.push_back(dest);
  }
  AgentsView view() const {
    AgentsView a;
    a.id = id, a.position = position, a.velocity = velocity, a.v0 = v0, a.radius = radius, a.destination = destination;
    return a;
  }
};

}  // namespace pedroute::test
