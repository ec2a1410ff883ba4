// The static part of the dynamic potential (spec §7; docs/dynamic-potential.md): coarse grid, base
// slowness and the travel time with nobody present.
#include "dynamic/dynamic_potential_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynamic/crowd_slowness.hpp"
#include "field/marching_workspace.hpp"

namespace pedroute {
namespace {

// On a coarse grid a wall thinner than a cell may contain no cell centre, and Fast Marching would
// then leak through it. For every 4-neighbour link between walkable cells that crosses a wall edge,
// close the end nearer to that edge (the first on a tie), so the wall becomes one cell thick as it
// would be if its cells had been hit; doors stay open for every cell whose centre is in the opening.
void close_leaks(Grid& grid, std::span<const Segment> walls) {
  const GridSpec& s = grid.spec;
  std::vector<int> to_close;
  for (const Segment& w : walls) {
    const int i0 = std::max(0, static_cast<int>(std::floor((std::min(w.a.x, w.b.x) - s.x0) / s.h)) - 1);
    const int i1 = std::min(s.nx - 1, static_cast<int>(std::floor((std::max(w.a.x, w.b.x) - s.x0) / s.h)) + 1);
    const int j0 = std::max(0, static_cast<int>(std::floor((std::min(w.a.y, w.b.y) - s.y0) / s.h)) - 1);
    const int j1 = std::min(s.ny - 1, static_cast<int>(std::floor((std::max(w.a.y, w.b.y) - s.y0) / s.h)) + 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (!grid.is_walkable(i, j)) continue;
        const int di[2] = {1, 0}, dj[2] = {0, 1};
        for (int k = 0; k < 2; ++k) {
          if (!grid.is_walkable(i + di[k], j + dj[k])) continue;
          const Vec2 a = s.centre(i, j), b = s.centre(i + di[k], j + dj[k]);
          if (!segments_intersect(a, b, w)) continue;
          const bool a_nearer = norm(closest_point(w, a) - a) <= norm(closest_point(w, b) - b);
          to_close.push_back(a_nearer ? s.index(i, j) : s.index(i + di[k], j + dj[k]));
        }
      }
    }
  }
  for (int idx : to_close) grid.walkable[idx] = 0;
}

// An exit's width as the crowd meets it: the narrowest cross-section of its own catchment within
// the first kWidthReach_m of its distance map (rings one cell thick: cells × h² / h). A passage gives
// its width, an area on open floor the length of its boundary the crowd can step over.
constexpr double kWidthReach_m = 3.0;
double exit_width(const DynamicPotentialSetup& s, int e) {
  const double h = s.grid.spec.h;
  const int rings = static_cast<int>(std::ceil(kWidthReach_m / h));
  std::vector<int> count(rings, 0);
  const std::vector<double>& d = s.exits[e].distance;
  for (int idx = 0; idx < s.grid.spec.size(); ++idx) {
    if (s.nearest_exit[idx] != e || !(d[idx] > 0.0)) continue;
    // Rings centred on whole cell steps: a passage's cells lie at whole steps from its exit, and
    // flooring would split a ring at the rounding of d = k·h.
    const int ring = static_cast<int>(std::lround(d[idx] / h));
    if (ring >= 1 && ring < rings) ++count[ring];
  }
  int narrowest = 0;
  for (int r = 0; r < rings; ++r)
    if (count[r] > 0 && (narrowest == 0 || count[r] < narrowest)) narrowest = count[r];
  return narrowest * h;
}

// Each exit's geodesic distance map, the cells in order of it and its width, and each cell's
// nearest exit: what the capacity estimate needs to count the people ahead at an exit.
void label_exits(DynamicPotentialSetup& s, std::span<const Polygon> destinations, MarchingWorkspace& marcher) {
  const int n = s.grid.spec.size();
  s.nearest_exit.assign(n, -1);
  std::vector<double> speed(n);
  for (int idx = 0; idx < n; ++idx) speed[idx] = std::isfinite(s.base_slowness[idx]) ? 1.0 : 0.0;
  FastMarchingOptions options;
  options.speed = speed;
  std::vector<double> nearest(n, kInfinity);
  for (const Polygon& polygon : destinations) {
    DynamicPotentialSetup::Exit& exit = s.exits.emplace_back();
    exit.cells = cells_in(s.grid, polygon);
    marcher.solve(exit.cells, options, exit.distance);
    for (int idx = 0; idx < n; ++idx) {
      if (std::isfinite(exit.distance[idx])) exit.order.push_back(idx);
      if (exit.distance[idx] < nearest[idx])
        nearest[idx] = exit.distance[idx], s.nearest_exit[idx] = static_cast<int>(s.exits.size()) - 1;
    }
    std::sort(exit.order.begin(), exit.order.end(), [&](int a, int b) {
      return exit.distance[a] != exit.distance[b] ? exit.distance[a] < exit.distance[b] : a < b;
    });
  }
  for (std::size_t e = 0; e < s.exits.size(); ++e) s.exits[e].width_m = exit_width(s, static_cast<int>(e));
}

}  // namespace

DynamicPotentialSetup dynamic_potential_setup(const Geometry& geometry, std::span<const Segment> walls,
                                              std::span<const Polygon> destinations,
                                              const DynamicPotentialSettings& settings, const GridSettings& grid) {
  if (!(settings.cell_size > 0.0)) throw std::invalid_argument("dynamic potential: cell_size must be > 0");
  if (!(settings.saturation_density > 0.0) || !(settings.kernel_radius > 0.0))
    throw std::invalid_argument("dynamic potential: saturation_density and kernel_radius must be > 0");
  if (settings.queue == QueueEstimate::Capacity && !(settings.specific_flow > 0.0))
    throw std::invalid_argument("dynamic potential: specific_flow must be > 0");
  DynamicPotentialSetup s;
  s.settings = settings;
  s.grid = rasterise(geometry, settings.cell_size);
  close_leaks(s.grid, walls);
  s.sources = cells_in(s.grid, destinations);
  const int n = s.grid.spec.size();
  s.base_slowness.assign(n, kInfinity);
  const std::vector<double> f = static_field_speed(s.grid, walls, grid);  // empty: F = 1
  for (int idx = 0; idx < n; ++idx) {
    const double speed = f.empty() ? 1.0 : f[idx];
    if (s.grid.walkable[idx] && speed > 0.0) s.base_slowness[idx] = 1.0 / speed;
  }
  s.kernel_coverage = kernel_coverage(s.grid, settings);
  // Where the delay's gradient is read. A body-disc footprint is lopsided about the body's centre
  // (whole cells), and read at the pedestrian it bent a lone pedestrian's path by 0.07 m; read beyond
  // the body (≤ 0.25 m) plus the bilinear stencil it cannot deflect the pedestrian itself. The density
  // kernel is centred on the body and smooth, so its own gradient vanishes at the pedestrian: read
  // there, which keeps the crowd right around it in view (docs/dynamic-potential.md, variants).
  s.look_ahead_m = settings.look_ahead_m >= 0.0                    ? settings.look_ahead_m
                   : settings.occupancy == Occupancy::Density ? 0.0
                                                                : 0.25 + 1.5 * s.grid.spec.h;
  std::vector<double> speed(n);
  for (int idx = 0; idx < n; ++idx)
    speed[idx] = std::isfinite(s.base_slowness[idx]) ? 1.0 / s.base_slowness[idx] : 0.0;
  FastMarchingOptions options;  // second order, as the static field
  options.speed = speed;
  MarchingWorkspace marcher(s.grid);
  std::vector<double> t;
  marcher.solve(s.sources, options, t);
  std::vector<double> delay(n, 0.0);
  for (int idx = 0; idx < n; ++idx)
    if (!std::isfinite(t[idx])) delay[idx] = kInfinity;
  s.empty_time = DistanceField(s.grid.spec, std::move(t));
  s.stairs = StairMap(geometry.stairs);
  if (!s.stairs.empty()) {
    // A stair is slower by its factor for the way the crowd walks it: the direction of the empty
    // field (−∇T without stairs) decides up or down at each cell. The delay is then measured from the
    // stair-free T, so that the stairs' extra time bends the walking direction (dynamic_potential.cpp)
    // even when nobody is present.
    for (int idx = 0; idx < n; ++idx) {
      if (!std::isfinite(s.base_slowness[idx])) continue;
      const Vec2 c = s.grid.spec.centre(idx);
      if (s.stairs.stair_at(c) < 0) continue;
      s.base_slowness[idx] /= s.stairs.speed_factor(c, -1.0 * s.empty_time.gradient(c));
      speed[idx] = 1.0 / s.base_slowness[idx];
    }
    options.speed = speed;
    std::vector<double> with_stairs;
    marcher.solve(s.sources, options, with_stairs);
    const std::span<const double> reference = s.empty_time.values();
    for (int idx = 0; idx < n; ++idx)
      delay[idx] = std::isfinite(with_stairs[idx]) && std::isfinite(reference[idx]) ? with_stairs[idx] - reference[idx] : kInfinity;
  }
  s.zero_delay = DistanceField(s.grid.spec, std::move(delay));
  if (settings.queue == QueueEstimate::Capacity) label_exits(s, destinations, marcher);
  return s;
}

}  // namespace pedroute
