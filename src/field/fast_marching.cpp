// One-shot Fast Marching: a thin wrapper around MarchingWorkspace (marching_workspace.cpp holds the
// one solver and its stencil), so that one-off fields and the re-solved dynamic potential share it.
#include <algorithm>

#include "field/distance_field.hpp"
#include "field/marching_workspace.hpp"

namespace pedroute {

std::vector<double> fast_marching(const Grid& grid, std::span<const int> sources,
                                  const FastMarchingOptions& options) {
  return MarchingWorkspace(grid).solve(sources, options);
}

FieldSources polygon_sources(const Grid& grid, const Polygon& polygon, std::span<const double> speed) {
  return polygon_sources(grid, std::span<const Polygon>(&polygon, 1), speed);
}

FieldSources polygon_sources(const Grid& grid, std::span<const Polygon> polygons, std::span<const double> speed) {
  const GridSpec& s = grid.spec;
  FieldSources out;
  std::vector<std::uint8_t> in(s.size(), 0);
  std::vector<Segment> edges;
  auto add_ring = [&](const Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) edges.push_back({r[k], r[(k + 1) % r.size()]});
  };
  for (const Polygon& polygon : polygons) {
    for (int c : cells_in(grid, polygon)) in[c] = 1;
    add_ring(polygon.outer);
    for (const Ring& h : polygon.holes) add_ring(h);
  }
  for (int idx = 0; idx < s.size(); ++idx) {
    if (!grid.walkable[idx]) continue;
    if (in[idx]) {
      out.cells.push_back(idx);
      out.values.push_back(0.0);
      continue;
    }
    const int i = idx % s.nx, j = idx / s.nx;
    bool touches = false;
    for (int dj = -1; dj <= 1 && !touches; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (s.inside(i + di, j + dj) && in[s.index(i + di, j + dj)]) touches = true;
    if (!touches) continue;
    const Vec2 c = s.centre(idx);
    double d = kInfinity;
    for (const Segment& e : edges) d = std::min(d, norm(closest_point(e, c) - c));
    out.cells.push_back(idx);
    out.values.push_back(speed.empty() ? d : d / speed[idx]);
  }
  return out;
}


DistanceField distance_to(const Grid& grid, const Polygon& target, const FastMarchingOptions& options) {
  return distance_to(grid, std::span<const Polygon>(&target, 1), options);
}

DistanceField distance_to(const Grid& grid, std::span<const Polygon> targets, const FastMarchingOptions& options) {
  const FieldSources sources = polygon_sources(grid, targets, options.speed);
  FastMarchingOptions seeded = options;
  seeded.source_values = sources.values;
  return DistanceField(grid.spec, fast_marching(grid, sources.cells, seeded));
}

}  // namespace pedroute
