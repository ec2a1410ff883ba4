// Wall segments bucketed on a uniform grid: each bucket lists every segment within `pad` of the
// bucket's box (in segment order), so a point in the bucket finds all segments within `pad` of
// itself there. Used for the wall force (range wall_range), the hard no-crossing constraint (range =
// step length) and the static field's wall distance and passage clearance (field/grid.hpp). Points
// outside `box` see the nearest boundary bucket's list only.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "geometry/geometry.hpp"

namespace pedroute {

class WallIndex {
 public:
  WallIndex() = default;
  WallIndex(std::vector<Segment> walls, Box box, double cell_m, double pad_m);

  // Segment indices that may lie within pad of p.
  std::span<const int> near(Vec2 p) const {
    const int c = bucket(p);
    return {bucket_items_.data() + bucket_start_[c], bucket_items_.data() + bucket_start_[c + 1]};
  }
  const Segment& segment(int s) const { return walls_[s]; }
  // The segment that continues at segment s's end point b (same ring), −1 if none.
  int next(int s) const { return next_[s]; }
  int prev(int s) const { return prev_[s]; }
  double pad() const { return pad_; }
  std::size_t size() const { return walls_.size(); }

  // Distance from p to the nearest wall segment within pad (pad if none is nearer).
  double clearance(Vec2 p) const;
  // The same within `reach` (reach if none is nearer), for any reach: beyond pad every segment is
  // looked at, so that a body wider than the index's pad is still placed against the real walls.
  double clearance(Vec2 p, double reach) const;

 private:
  // Truncation instead of floor is the same after clamping to ≥ 0, and needs no libm call.
  int bucket(Vec2 p) const {
    const int i = std::clamp(static_cast<int>((p.x - x0_) * inv_h_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y - y0_) * inv_h_), 0, ny_ - 1);
    return j * nx_ + i;
  }
  std::vector<Segment> walls_;
  std::vector<int> next_, prev_;
  double x0_ = 0, y0_ = 0, h_ = 1, inv_h_ = 1, pad_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> bucket_start_{0, 0};
  std::vector<int> bucket_items_;
};

// Parameter t ∈ [0, 1] of the closest point of s to p (a + t·(b − a)).
inline double closest_param(const Segment& s, Vec2 p) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double len2 = ex * ex + ey * ey;
  if (len2 <= 0.0) return 0.0;
  double t = ((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / len2;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

}  // namespace pedroute
