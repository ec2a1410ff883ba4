#include "view/walkable_region.hpp"

#include <stdexcept>

#include <boost/geometry.hpp>

namespace pedroute {

std::vector<Polygon> polygons_from_wkt(const std::string& wkt) {
  namespace bg = boost::geometry;
  using Point = bg::model::d2::point_xy<double>;
  using BgPolygon = bg::model::polygon<Point>;
  bg::model::multi_polygon<BgPolygon> multi;
  try {
    if (wkt.find("MULTIPOLYGON") != std::string::npos) {
      bg::read_wkt(wkt, multi);
    } else {
      BgPolygon one;
      bg::read_wkt(wkt, one);
      multi.push_back(one);
    }
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not a WKT (MULTI)POLYGON: ") + e.what());
  }
  // Rings in WKT repeat their first point at the end; ours do not (geometry.hpp).
  auto ring = [](const auto& r) {
    Ring out;
    for (const Point& p : r) out.push_back({p.x(), p.y()});
    if (out.size() > 1 && out.front().x == out.back().x && out.front().y == out.back().y) out.pop_back();
    return out;
  };
  std::vector<Polygon> polygons;
  for (const BgPolygon& p : multi) {
    Polygon poly{.outer = ring(p.outer()), .holes = {}};
    for (const auto& h : p.inners()) poly.holes.push_back(ring(h));
    polygons.push_back(std::move(poly));
  }
  if (polygons.empty()) throw std::invalid_argument("empty walkable region");
  return polygons;
}

Geometry playback_geometry(const std::string& walkable_wkt, const Geometry* scenario_geometry) {
  Geometry g;
  g.walkable = polygons_from_wkt(walkable_wkt);
  if (scenario_geometry != nullptr) {
    g.areas = scenario_geometry->areas;
    g.lines = scenario_geometry->lines;
  }
  return g;
}

}  // namespace pedroute
