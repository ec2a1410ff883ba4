#include "geometry/wall_index.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace pedroute {
namespace {

double point_box_distance(Vec2 p, Vec2 lo, Vec2 hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return std::hypot(dx, dy);
}

// Distance between a segment and an axis-aligned box (0 if they meet).
double segment_box_distance(const Segment& s, Vec2 lo, Vec2 hi) {
  auto inside = [&](Vec2 p) { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; };
  if (inside(s.a) || inside(s.b)) return 0.0;
  const Vec2 c[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (int k = 0; k < 4; ++k)
    if (segments_intersect(s.a, s.b, {c[k], c[(k + 1) % 4]})) return 0.0;
  double d = std::min(point_box_distance(s.a, lo, hi), point_box_distance(s.b, lo, hi));
  for (const Vec2& corner : c) d = std::min(d, norm(closest_point(s, corner) - corner));
  return d;
}

}  // namespace

WallIndex::WallIndex(std::vector<Segment> walls, Box box, double cell_m, double pad_m)
    : walls_(std::move(walls)), h_(cell_m), inv_h_(1.0 / cell_m), pad_(pad_m) {
  x0_ = box.min.x, y0_ = box.min.y;
  nx_ = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x) * inv_h_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y) * inv_h_)));
  const int n = static_cast<int>(walls_.size());
  // Ring neighbours by exact shared end points (wall_segments emits closed rings).
  std::map<std::pair<double, double>, int> starts;
  for (int s = 0; s < n; ++s) starts.emplace(std::make_pair(walls_[s].a.x, walls_[s].a.y), s);
  next_.assign(n, -1);
  prev_.assign(n, -1);
  for (int s = 0; s < n; ++s) {
    const auto it = starts.find({walls_[s].b.x, walls_[s].b.y});
    if (it != starts.end() && it->second != s) next_[s] = it->second, prev_[it->second] = s;
  }
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(nx_) * ny_);
  for (int s = 0; s < n; ++s) {
    const Segment& w = walls_[s];
    const int i0 = std::max(0, static_cast<int>(std::floor((std::min(w.a.x, w.b.x) - pad_ - x0_) * inv_h_)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((std::max(w.a.x, w.b.x) + pad_ - x0_) * inv_h_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((std::min(w.a.y, w.b.y) - pad_ - y0_) * inv_h_)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((std::max(w.a.y, w.b.y) + pad_ - y0_) * inv_h_)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec2 lo{x0_ + i * h_, y0_ + j * h_}, hi{lo.x + h_, lo.y + h_};
        if (segment_box_distance(w, lo, hi) <= pad_) lists[j * nx_ + i].push_back(s);
      }
  }
  bucket_start_.assign(lists.size() + 1, 0);
  for (std::size_t c = 0; c < lists.size(); ++c) bucket_start_[c + 1] = bucket_start_[c] + static_cast<int>(lists[c].size());
  bucket_items_.reserve(bucket_start_.back());
  for (const auto& l : lists) bucket_items_.insert(bucket_items_.end(), l.begin(), l.end());
}

namespace {

double distance2(const Segment& w, Vec2 p) {
  const double t = closest_param(w, p);
  const double dx = p.x - (w.a.x + t * (w.b.x - w.a.x)), dy = p.y - (w.a.y + t * (w.b.y - w.a.y));
  return dx * dx + dy * dy;
}

}  // namespace

double WallIndex::clearance(Vec2 p) const {
  double best2 = pad_ * pad_;
  for (int s : near(p)) best2 = std::min(best2, distance2(walls_[s], p));
  return std::sqrt(best2);
}

double WallIndex::clearance(Vec2 p, double reach) const {
  if (reach <= pad_) return std::min(clearance(p), reach);
  double best2 = reach * reach;
  for (const Segment& w : walls_) best2 = std::min(best2, distance2(w, p));
  return std::sqrt(best2);
}

}  // namespace pedroute
