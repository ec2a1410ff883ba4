// Files of the route generator: routes.json and the routes picture (seed Figs. 5 and 6).
#include "outputs/route_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "render/canvas.hpp"
#include "render/figures.hpp"

namespace pedroute {
namespace {

// Band colours (seed Fig. 5): light/dark alternate with the band index floor(D/Δ) to the destination.
Colour band_colour(double t) {
  static const Colour palette[6] = {
      {0.75, 0.93, 0.95, 1}, {0.45, 0.80, 0.86, 1},  // simple: light / dark cyan
      {1.00, 0.82, 0.60, 1}, {0.98, 0.62, 0.30, 1},  // split: light / dark orange
      {0.93, 0.55, 0.88, 1}, {0.80, 0.30, 0.75, 1},  // merging: magenta
  };
  const int k = std::clamp(static_cast<int>(std::lround(t * 5.0)), 0, 5);
  return palette[k];
}

const Colour kRouteColours[] = {{0.95, 0.80, 0.05, 1}, {0.85, 0.15, 0.15, 1}, {0.15, 0.55, 0.15, 1},
                                {0.45, 0.20, 0.70, 1}, {0.10, 0.35, 0.85, 1}, {0.55, 0.35, 0.10, 1}};

nlohmann::json ring_json(const Ring& ring) {
  nlohmann::json out = nlohmann::json::array();
  for (Vec2 p : ring) out.push_back({std::round(p.x * 1e4) / 1e4, std::round(p.y * 1e4) / 1e4});
  return out;
}

}  // namespace

std::string routes_json(const RouteSet& routes, double cell_size, bool wall_penalty) {
  nlohmann::json j;
  j["band_width_m"] = routes.band_width_m;
  j["slice_m"] = routes.slice_m;
  j["cell_size_m"] = cell_size;
  j["wall_penalty"] = wall_penalty;
  j["routes"] = nlohmann::json::array();
  for (const Route& r : routes.routes)
    j["routes"].push_back({{"name", r.name},
                           {"origin", r.origin},
                           {"destination", r.destination},
                           {"areas", r.areas},
                           {"length_m", std::round(r.length_m * 1e3) / 1e3}});
  j["areas"] = nlohmann::json::array();
  for (const IntermediateArea& a : routes.areas) {
    nlohmann::json area{{"name", a.name},
                        {"downstream", a.downstream},
                        {"level_m", a.level_m},
                        {"depth_m", a.depth_m},
                        {"cells", a.cells.size()}};
    area["polygon"] = a.polygons.empty() ? nlohmann::json::array() : ring_json(a.polygons.front().outer);
    if (!a.polygons.empty() && !a.polygons.front().holes.empty()) {
      area["holes"] = nlohmann::json::array();
      for (const Ring& h : a.polygons.front().holes) area["holes"].push_back(ring_json(h));
    }
    if (a.polygons.size() > 1) area["pieces"] = a.polygons.size();  // only the largest is used
    j["areas"].push_back(std::move(area));
  }
  return j.dump(2) + "\n";
}

void render_routes(const std::filesystem::path& path, const Scenario& scenario, const Grid& grid,
                   const RouteSet& routes, const std::string& title, const std::string& destination) {
  const Geometry& geometry = scenario.geometry;
  const Box box = bounding_box(geometry);
  const double w = std::max(box.max.x - box.min.x, 1e-3), h = std::max(box.max.y - box.min.y, 1e-3);
  const double ppm = std::clamp(std::min(1100.0 / w, 700.0 / h), 1.0, 200.0);
  Canvas canvas({box.min - Vec2{4 / ppm, 4 / ppm}, box.max + Vec2{4 / ppm, 4 / ppm}}, ppm, title);
  draw_geometry(canvas, geometry);

  const GridSpec& s = routes.spec;
  std::vector<const DestinationField*> shown;
  for (const DestinationField& d : routes.destinations)
    if (destination.empty() || d.name == destination) shown.push_back(&d);
  const std::vector<BandKind>& bands = destination.empty() || shown.empty() ? routes.bands : shown.front()->bands;
  std::vector<double> values(s.size(), std::nan(""));
  for (int idx = 0; idx < s.size(); ++idx) {
    const BandKind kind = bands[idx];
    if (kind == BandKind::None) continue;
    // Light and dark every Δ of distance to the nearest destination shown.
    double distance = kInfinity;
    for (const DestinationField* d : shown) distance = std::min(distance, d->field.at_cell(idx));
    int parity = 0;
    if (std::isfinite(distance)) parity = static_cast<int>(std::floor(distance / routes.band_width_m)) % 2;
    values[idx] = 2.0 * (static_cast<int>(kind) - 1) + parity;
  }
  canvas.raster(s.x0, s.y0, s.h, s.nx, s.ny, values, 0.0, 5.0, band_colour);

  // Origin and destination on top of the bands, then the intermediate areas (dark blue, Fig. 6).
  for (const Area& a : geometry.areas) {
    if (a.kind == AreaKind::Origin) canvas.fill_polygon(a.polygon, {0.95, 0.55, 0.15, 0.6});
    if (a.kind == AreaKind::Destination) canvas.fill_polygon(a.polygon, {0.15, 0.65, 0.25, 0.6});
    if (a.kind == AreaKind::Measurement) canvas.stroke_polygon(a.polygon, {0.0, 0.75, 0.85, 1}, 1.5);
  }
  auto shows_route = [&](const Route& r) { return destination.empty() || r.destination == destination; };
  auto shows_area = [&](const IntermediateArea& a) {
    return std::any_of(routes.routes.begin(), routes.routes.end(), [&](const Route& r) {
      return shows_route(r) && std::find(r.areas.begin(), r.areas.end(), a.name) != r.areas.end();
    });
  };
  for (const IntermediateArea& a : routes.areas)
    if (shows_area(a))
    for (const Polygon& p : a.polygons) {
      canvas.fill_polygon(p, {0.05, 0.10, 0.45, 0.45});
      canvas.stroke_polygon(p, {0.05, 0.10, 0.45, 1}, 1.5);
    }
  std::vector<std::pair<std::string, Colour>> legend{{"simple band", band_colour(0.2)},
                                                     {"split band", band_colour(0.6)},
                                                     {"merging band", band_colour(1.0)},
                                                     {"intermediate destination", {0.05, 0.10, 0.45, 1}}};
  // Longest first, so that the shortest route's line lies on top where routes share a path; each as
  // the simulation walks it.
  const std::vector<DistanceField> walked = walked_fields(routes, grid);
  const std::size_t n = routes.routes.size();
  for (std::size_t k = n; k-- > 0;) {
    const Route& r = routes.routes[k];
    if (!shows_route(r)) continue;
    if (const Area* origin = geometry.find_area(r.origin))
      canvas.polyline(walk_route(routes, walked, r, origin_start(geometry, grid, *origin), 0.1),
                      kRouteColours[k % std::size(kRouteColours)], 2.5);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Route& r = routes.routes[k];
    if (!shows_route(r)) continue;
    legend.emplace_back(fmt::format("{} ({} → {}, {:.1f} m)", r.name, r.origin, r.destination, r.length_m),
                        kRouteColours[k % std::size(kRouteColours)]);
  }
  for (const IntermediateArea& a : routes.areas) {
    if (a.polygons.empty() || !shows_area(a)) continue;
    Vec2 c{};
    for (int idx : a.cells) c = c + s.centre(idx);
    c = (1.0 / static_cast<double>(a.cells.size())) * c;
    canvas.text(c, a.name, 12.0, {1, 1, 1, 1});
  }
  canvas.scale_bar();
  canvas.legend(legend);
  canvas.save(path);
}

std::vector<std::filesystem::path> render_routes_per_exit(const std::filesystem::path& directory,
                                                          const Scenario& scenario, const Grid& grid,
                                                          const RouteSet& routes, const std::string& title) {
  std::vector<std::filesystem::path> written;
  for (const DestinationField& d : routes.destinations) {
    const auto of_set = [&](const Route& r) { return r.destination == d.name && r.destinations.size() > 1; };
    if (std::none_of(routes.routes.begin(), routes.routes.end(), of_set)) continue;
    std::string slug;
    for (char c : d.name) slug += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    const std::filesystem::path path = directory / ("routes-" + slug + ".png");
    render_routes(path, scenario, grid, routes, fmt::format("{}: the ways to {}", title, d.name), d.name);
    written.push_back(path);
  }
  return written;
}

}  // namespace pedroute
