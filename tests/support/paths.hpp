// Test support: recording a pedestrian's path from a run and comparing paths (used by the
// no-artifact and dynamic-potential checks).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/frame_sink.hpp"

namespace pedroute::test_support {

// Records the path of one pedestrian, every step.
class PathRecorder : public FrameSink {
 public:
  explicit PathRecorder(int pedestrian = 0) : pedestrian_(pedestrian) {}
  bool wants(long) const override { return true; }
  void write(const AgentsView& agents) override {
    for (std::size_t k = 0; k < agents.size(); ++k)
      if (agents.id[k] == pedestrian_) path.push_back(agents.position[k]);
  }
  std::vector<Vec2> path;

 private:
  int pedestrian_;
};

inline double distance_to_polyline(Vec2 p, const std::vector<Vec2>& line) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, norm(closest_point({line[k], line[k + 1]}, p) - p));
  return best;
}

// Largest distance from a point of `path` to the polyline `reference`.
inline double max_deviation(const std::vector<Vec2>& path, const std::vector<Vec2>& reference) {
  double worst = 0.0;
  for (Vec2 p : path) worst = std::max(worst, distance_to_polyline(p, reference));
  return worst;
}

// Turn at b of the polyline a → b → c, in degrees.
inline double heading_change_deg(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = b - a, v = c - b;
  return std::abs(std::atan2(cross(u, v), dot(u, v))) * 180.0 / M_PI;
}

}  // namespace pedroute::test_support
