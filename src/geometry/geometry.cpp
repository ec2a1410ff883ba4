#include "geometry/geometry.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>
#include <stdexcept>

#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <fmt/format.h>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include "geometry/cleanup.hpp"

namespace pedroute {
namespace bg = boost::geometry;
namespace {

using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise outer, closed
using BMulti = bg::model::multi_polygon<BPolygon>;

BPolygon to_boost(const Polygon& polygon) {
  BPolygon out;
  for (Vec2 p : polygon.outer) out.outer().push_back({p.x, p.y});
  for (const Ring& hole : polygon.holes) {
    out.inners().emplace_back();
    for (Vec2 p : hole) out.inners().back().push_back({p.x, p.y});
  }
  bg::correct(out);  // closes rings and fixes orientation
  return out;
}

Ring from_boost_ring(const auto& ring) {
  Ring out;
  for (const auto& p : ring) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front().x == out.back().x && out.front().y == out.back().y) out.pop_back();
  return out;
}

Polygon from_boost(const BPolygon& polygon) {
  Polygon out;
  out.outer = from_boost_ring(polygon.outer());
  for (const auto& inner : polygon.inners()) out.holes.push_back(from_boost_ring(inner));
  return out;
}

// Walkable polygons minus obstacles, exact up to kGeometryTolerance_m: vertices that meet another
// polygon up to rounding are snapped onto it first (edges shared in a CAD drawing stay shared), and
// what the algebra leaves thinner than the tolerance — slivers along edges that almost coincide,
// vertices a rounding apart — is dropped from the result. The obstacles are united pairwise, as a
// balanced tree, and cut out in one difference: taking them out one by one passed over the whole
// region with every hole so far each time, quadratic in their number (docs/performance.md).
BMulti walkable_region(const Geometry& geometry) {
  std::vector<Polygon> all = geometry.walkable;
  all.insert(all.end(), geometry.obstacles.begin(), geometry.obstacles.end());
  all = snapped(std::move(all));
  BMulti region;
  for (std::size_t k = 0; k < geometry.walkable.size(); ++k) {
    BMulti next;
    bg::union_(region, to_boost(all[k]), next);
    region = std::move(next);
  }
  std::vector<BMulti> parts;
  for (std::size_t k = geometry.walkable.size(); k < all.size(); ++k) parts.push_back(BMulti{to_boost(all[k])});
  while (parts.size() > 1) {
    std::vector<BMulti> merged;
    for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
      BMulti u;
      bg::union_(parts[i], parts[i + 1], u);
      merged.push_back(std::move(u));
    }
    if (parts.size() % 2 == 1) merged.push_back(std::move(parts.back()));
    parts = std::move(merged);
  }
  if (!parts.empty()) {
    BMulti next;
    bg::difference(region, parts[0], next);
    region = std::move(next);
  }
  BMulti clean;
  for (const BPolygon& piece : region) {
    Polygon p = from_boost(piece);
    p.outer = without_redundant_points(p.outer);
    if (p.outer.size() < 3 || mean_width(p.outer) < kGeometryTolerance_m) continue;
    std::vector<Ring> holes;
    for (const Ring& h : p.holes) {
      Ring c = without_redundant_points(h);
      if (c.size() >= 3 && mean_width(c) >= kGeometryTolerance_m) holes.push_back(std::move(c));
    }
    p.holes = std::move(holes);
    clean.push_back(to_boost(p));
  }
  return clean;
}

bool ring_contains(const Ring& ring, Vec2 p) {
  // Crossing number; points on an edge count as inside.
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    const Vec2 c = closest_point({a, b}, p);
    if (norm(c - p) < 1e-12) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

void add_ring_edges(const Ring& ring, std::vector<Segment>& out) {
  for (std::size_t i = 0; i < ring.size(); ++i) out.push_back({ring[i], ring[(i + 1) % ring.size()]});
}

}  // namespace

const char* to_string(AreaKind kind) {
  switch (kind) {
    case AreaKind::Origin: return "origin";
    case AreaKind::Destination: return "destination";
    case AreaKind::Intermediate: return "intermediate";
    case AreaKind::Measurement: return "measurement";
  }
  return "?";
}

std::optional<AreaKind> area_kind_from_string(const std::string& text) {
  if (text == "origin") return AreaKind::Origin;
  if (text == "destination") return AreaKind::Destination;
  if (text == "intermediate") return AreaKind::Intermediate;
  if (text == "measurement") return AreaKind::Measurement;
  return std::nullopt;
}

const Area* Geometry::find_area(const std::string& name) const {
  for (const Area& a : areas)
    if (a.name == name) return &a;
  return nullptr;
}

bool contains(const Polygon& polygon, Vec2 p) {
  if (!ring_contains(polygon.outer, p)) return false;
  for (const Ring& hole : polygon.holes) {
    // On the hole's edge is still inside the polygon (on its boundary).
    if (ring_contains(hole, p)) {
      for (std::size_t i = 0; i < hole.size(); ++i)
        if (norm(closest_point({hole[i], hole[(i + 1) % hole.size()]}, p) - p) < 1e-12) return true;
      return false;
    }
  }
  return true;
}

bool is_walkable(const Geometry& geometry, Vec2 p) {
  bool in = std::any_of(geometry.walkable.begin(), geometry.walkable.end(),
                        [&](const Polygon& w) { return contains(w, p); });
  if (!in) return false;
  for (const Polygon& o : geometry.obstacles) {
    if (!contains(o, p)) continue;
    // On an obstacle's boundary counts as walkable only if not strictly inside.
    bool on_edge = false;
    for (std::size_t i = 0; i < o.outer.size() && !on_edge; ++i)
      on_edge = norm(closest_point({o.outer[i], o.outer[(i + 1) % o.outer.size()]}, p) - p) < 1e-12;
    if (!on_edge) return false;
  }
  return true;
}

Box bounding_box(const Polygon& polygon) {
  Box b{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()},
        {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()}};
  for (Vec2 p : polygon.outer) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  return b;
}

Box bounding_box(const Geometry& geometry) {
  Box b{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()},
        {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()}};
  for (const Polygon& w : geometry.walkable) b = united(b, bounding_box(w));
  return b;
}

double area_of(const Polygon& polygon) { return bg::area(to_boost(polygon)); }

std::vector<Segment> wall_segments(const Geometry& geometry) { return WalkableRegion(geometry).walls(); }

Vec2 closest_point(const Segment& s, Vec2 p) {
  const Vec2 d = s.b - s.a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp(dot(p - s.a, d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

bool segments_intersect(Vec2 p, Vec2 q, const Segment& s) {
  const Vec2 r = q - p, e = s.b - s.a;
  const double denom = cross(r, e);
  const Vec2 w = s.a - p;
  if (std::abs(denom) < 1e-15) {
    // Parallel: intersect only if collinear and overlapping.
    if (std::abs(cross(w, r)) > 1e-12) return false;
    const double rr = dot(r, r);
    if (rr <= 0.0) return false;
    const double t0 = dot(s.a - p, r) / rr, t1 = dot(s.b - p, r) / rr;
    return std::max(t0, t1) >= 0.0 && std::min(t0, t1) <= 1.0;
  }
  const double t = cross(w, e) / denom;
  const double u = cross(w, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

std::string polygon_problem(const Polygon& polygon) {
  if (polygon.outer.size() < 3) return "a polygon needs at least 3 points";
  for (const Ring& h : polygon.holes)
    if (h.size() < 3) return "a hole needs at least 3 points";
  // Boost rescales to integers by the outer ring's box only: a hole vertex far outside it overflows
  // the 64-bit determinants (undefined behaviour). Such a hole is invalid anyway.
  const Box outer = bounding_box(polygon);  // of the outer ring
  for (const Ring& h : polygon.holes)
    for (const Vec2 q : h)
      if (q.x < outer.min.x || q.x > outer.max.x || q.y < outer.min.y || q.y > outer.max.y)
        return fmt::format("the hole point ({}, {}) lies outside the outer ring", q.x, q.y);
  const BPolygon b = to_boost(polygon);
  std::string message;
  try {
    if (!bg::is_valid(b, message)) return message;
  } catch (const std::exception& e) {  // Boost's robustness rescaling can overflow on extreme input
    return std::string("cannot be checked: ") + e.what();
  }
  if (bg::area(b) <= 1e-12) return "polygon has zero area";
  return {};
}

namespace {

// Boost's reader, its exceptions as std::invalid_argument; rings closed and oriented.
template <class Shape>
Shape read_wkt_shape(const std::string& wkt) {
  Shape shape;
  try {
    bg::read_wkt(wkt, shape);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("invalid WKT: ") + e.what());
  }
  bg::correct(shape);
  return shape;
}

}  // namespace

Polygon polygon_from_wkt(const std::string& wkt) { return from_boost(read_wkt_shape<BPolygon>(wkt)); }

std::vector<Polygon> polygons_from_wkt(const std::string& wkt) {
  const std::size_t start = wkt.find_first_not_of(" \t\r\n");
  std::string type = wkt.substr(start == std::string::npos ? wkt.size() : start, 12);
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::toupper(c); });
  std::vector<Polygon> out;
  if (type.rfind("MULTIPOLYGON", 0) == 0) {
    for (const BPolygon& p : read_wkt_shape<BMulti>(wkt)) out.push_back(from_boost(p));
  } else if (type.rfind("POLYGON", 0) == 0) {
    out.push_back(polygon_from_wkt(wkt));
    if (out.back().outer.empty()) out.clear();
  } else {
    throw std::invalid_argument("invalid WKT: expected POLYGON or MULTIPOLYGON, got '" + wkt.substr(0, 40) + "'");
  }
  if (out.empty()) throw std::invalid_argument("invalid WKT: the geometry is empty");
  return out;
}

std::string to_wkt(const Polygon& polygon) {
  std::ostringstream out;
  out.precision(10);
  out << bg::wkt(to_boost(polygon));
  return out.str();
}

std::string walkable_wkt(const Geometry& geometry) { return WalkableRegion(geometry).wkt(); }

struct WalkableRegion::Region {
  BMulti polygons;
};

WalkableRegion::WalkableRegion(const Geometry& geometry) : region_(new Region{walkable_region(geometry)}) {}
WalkableRegion::~WalkableRegion() = default;
WalkableRegion::WalkableRegion(WalkableRegion&&) noexcept = default;
WalkableRegion& WalkableRegion::operator=(WalkableRegion&&) noexcept = default;

bool WalkableRegion::contains(const Polygon& inner) const {
  const BPolygon p = to_boost(inner);
  // Whatever of `inner` lies outside the region must be a sliver: thinner than the tolerance.
  BMulti outside;
  bg::difference(p, region_->polygons, outside);
  for (const BPolygon& piece : outside)
    if (mean_width(from_boost(piece)) >= kGeometryTolerance_m) return false;
  return true;
}

std::vector<Segment> WalkableRegion::walls() const {
  // Boundary of (union of walkable) − obstacles, so that walls shared by two walkable polygons or
  // obstacle parts outside the walkable area produce no phantom edges.
  std::vector<Segment> out;
  for (const BPolygon& p : region_->polygons) {
    const Polygon poly = from_boost(p);
    add_ring_edges(poly.outer, out);
    for (const Ring& h : poly.holes) add_ring_edges(h, out);
  }
  return out;
}

std::string WalkableRegion::wkt() const {
  std::ostringstream out;
  out.precision(10);
  out << bg::wkt(region_->polygons);
  return out.str();
}

bool polygon_within_walkable(const Geometry& geometry, const Polygon& inner) {
  return WalkableRegion(geometry).contains(inner);
}

}  // namespace pedroute
