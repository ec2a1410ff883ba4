#include "verify/figures.hpp"

#include <algorithm>

#include "verify/corridor_band.hpp"

namespace pedroute::verify {

namespace {

Colour group_colour(int group) {
  static constexpr Colour kPalette[] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                                        {0.58, 0.40, 0.74}, {1.00, 0.50, 0.05}, {0.55, 0.34, 0.29}};
  Colour c = kPalette[static_cast<std::size_t>(std::max(group, 0)) % std::size(kPalette)];
  c.a = 0.55;
  return c;
}

}  // namespace

std::vector<int> groups_of(const RunResult& run) {
  std::vector<int> g(run.pedestrians.size(), 0);
  for (const PedestrianRecord& p : run.pedestrians) g[static_cast<std::size_t>(p.id)] = p.group;
  return g;
}

void render_paths(const std::filesystem::path& path, const Geometry& geometry,
                  const std::vector<std::vector<Vec2>>& paths, const std::vector<int>& group, const std::string& title,
                  std::size_t max_paths) {
  Box box = bounding_box(geometry);
  const double w = box.max.x - box.min.x, h = box.max.y - box.min.y;
  const double ppm = std::clamp(std::min(1000.0 / std::max(w, 1e-3), 650.0 / std::max(h, 1e-3)), 2.0, 150.0);
  box.min = box.min - Vec2{0.5, 0.5};
  box.max = box.max + Vec2{0.5, 0.5};
  Canvas canvas(box, ppm, title);
  draw_geometry(canvas, geometry);
  const std::size_t stride = std::max<std::size_t>(1, (paths.size() + max_paths - 1) / std::max<std::size_t>(1, max_paths));
  for (std::size_t id = 0; id < paths.size(); id += stride) {
    if (paths[id].size() < 2) continue;
    const int g = id < group.size() ? group[id] : 0;
    canvas.polyline(paths[id], group_colour(g), 1.0);
    canvas.circle(paths[id].front(), 0.12, group_colour(g));
  }
  canvas.scale_bar();
  canvas.save(path);
}

std::vector<Series> band(const std::string& label, double x0, double x1, double lo, double hi, int colour_index) {
  std::vector<Series> s;
  s.push_back({label + " (lower)", {x0, x1}, {lo, lo}, true, colour_index});
  s.push_back({label + " (upper)", {x0, x1}, {hi, hi}, true, colour_index});
  return s;
}

std::vector<Series> corridor_experiment_series(int colour_index) {
  Series v50{"UO experiment, median", {}, {}, false, colour_index};
  Series v10{"UO experiment, 10 / 90 %", {}, {}, true, colour_index};
  Series v90{"", {}, {}, true, colour_index};
  for (const CorridorBin& b : corridor_experiment_band()) {
    v50.x.push_back(b.rho), v50.y.push_back(b.v50);
    v10.x.push_back(b.rho), v10.y.push_back(b.v10);
    v90.x.push_back(b.rho), v90.y.push_back(b.v90);
  }
  return {v50, v10, v90};
}

}  // namespace pedroute::verify
