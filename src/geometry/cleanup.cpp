#include "geometry/cleanup.hpp"

#include <cmath>

namespace pedroute {
namespace {

double signed_area(const Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) a += cross(r[i], r[(i + 1) % n]);
  return 0.5 * a;
}

double perimeter(const Ring& r) {
  double p = 0.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) p += norm(r[(i + 1) % n] - r[i]);
  return p;
}

double distance(const Segment& s, Vec2 p) { return norm(closest_point(s, p) - p); }

void for_each_ring(const Polygon& p, auto&& fn) {
  fn(p.outer);
  for (const Ring& h : p.holes) fn(h);
}

}  // namespace

Ring without_redundant_points(const Ring& ring, double tol) {
  Ring out;
  for (Vec2 p : ring)
    if (out.empty() || norm(p - out.back()) >= tol) out.push_back(p);
  while (out.size() > 1 && norm(out.front() - out.back()) < tol) out.pop_back();
  // Drop vertices on (or within tol of) the segment between their neighbours until none is left;
  // each removal can make the next neighbour collinear, so sweep until a pass removes nothing.
  for (bool removed = true; removed && out.size() >= 3;) {
    removed = false;
    for (std::size_t i = 0; i < out.size() && out.size() >= 3;) {
      const std::size_t n = out.size();
      const Vec2 prev = out[(i + n - 1) % n], next = out[(i + 1) % n];
      if (distance({prev, next}, out[i]) < tol) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        removed = true;
      } else {
        ++i;
      }
    }
  }
  return out;
}

double mean_width(const Ring& ring) {
  const double p = perimeter(ring);
  return p > 0.0 ? 2.0 * std::abs(signed_area(ring)) / p : 0.0;
}

double mean_width(const Polygon& polygon) {
  double area = std::abs(signed_area(polygon.outer)), length = perimeter(polygon.outer);
  for (const Ring& h : polygon.holes) area -= std::abs(signed_area(h)), length += perimeter(h);
  return length > 0.0 ? 2.0 * std::max(area, 0.0) / length : 0.0;
}

std::vector<Polygon> snapped(std::vector<Polygon> polygons, double tol) {
  auto rings_of = [](Polygon& p) {
    std::vector<Ring*> rings{&p.outer};
    for (Ring& h : p.holes) rings.push_back(&h);
    return rings;
  };
  // Bounding boxes of the polygons already snapped, grown by tol: a vertex outside one can meet
  // neither a vertex nor an edge of that polygon, so skipping it keeps the first match of the full
  // scan (a plan with thousands of pillars would otherwise compare every vertex with every vertex).
  // Points inserted later lie on the polygon's edges and leave its box as it is.
  std::vector<Box> boxes;
  boxes.reserve(polygons.size());
  if (!polygons.empty()) boxes.push_back(padded(bounding_box(polygons[0]), tol));
  for (std::size_t k = 1; k < polygons.size(); ++k) {
    auto snap = [&](Vec2& v) {
      for (std::size_t e = 0; e < k; ++e) {  // a vertex first: corners stay corners
        if (!contains(boxes[e], v)) continue;
        for (const Ring* r : rings_of(polygons[e]))
          for (Vec2 q : *r)
            if (norm(q - v) < tol) return void(v = q);
      }
      for (std::size_t e = 0; e < k; ++e) {
        if (!contains(boxes[e], v)) continue;
        for (Ring* r : rings_of(polygons[e])) {
          for (std::size_t i = 0, n = r->size(); i < n; ++i) {
            const Segment s{(*r)[i], (*r)[(i + 1) % n]};
            if (distance(s, v) >= tol) continue;
            // Exactly on the edge's line already (always so for axis-parallel drawings): leave every
            // bit as it is; a projection would only add rounding.
            if (cross(s.b - s.a, v - s.a) != 0.0) v = closest_point(s, v);
            // A vertex on another polygon's edge (a T-junction, e.g. a passage along a hall's wall)
            // is on it only up to rounding, and Boost's union of two polygons that share a stretch
            // of boundary up to rounding can come out broken (pieces left apart). Put the point into
            // that edge too, so the shared stretch has the same end points in both.
            if (norm(v - s.a) > 0.0 && norm(v - s.b) > 0.0)
              r->insert(r->begin() + static_cast<std::ptrdiff_t>(i) + 1, v);
            return;
          }
        }
      }
    };
    for (Ring* r : rings_of(polygons[k]))
      for (Vec2& v : *r) snap(v);
    boxes.push_back(padded(bounding_box(polygons[k]), tol));
  }
  return polygons;
}

}  // namespace pedroute
