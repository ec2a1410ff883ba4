// Dynamic potential (spec §7; Kretz 2009, arXiv:0901.0170; Kretz et al. 2011, arXiv:1107.2004):
// a travel-time field T with F|∇T| = 1 on a coarse grid, where the slowness 1/F is raised by the
// crowd (crowd_slowness.hpp): by g·(1 + h·cos θ) in a dense group, θ the angle between a
// pedestrian's velocity and ∇S.
#include "dynamic/dynamic_potential.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedroute {
namespace {

// On a coarse grid a wall thinner than a cell may contain no cell centre, and Fast Marching would
// then leak through it. For every 4-neighbour link between walkable cells that crosses a wall edge,
// close the end nearer to that edge (the first on a tie), so the wall becomes one cell thick as it
// would be if its cells had been hit; doors stay open for every cell whose centre is in the opening.
void close_leaks(Grid& grid, const std::vector<Segment>& walls) {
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

}  // namespace

double occupied_slowness(Vec2 velocity, double v0, Vec2 static_gradient, const DynamicPotentialSettings& settings) {
  const double grad_len = norm(static_gradient);
  // cos-like term v·∇S/(v0|∇S|): −1 walking to the goal at v0, 0 standing, +1 walking away.
  const double along = (v0 > 0.0 && grad_len > 1e-12) ? dot(velocity, static_gradient) / (v0 * grad_len) : 0.0;
  return 1.0 + std::max(0.0, settings.g * (1.0 + settings.h * along));
}

DynamicPotential::DynamicPotential(const Geometry& geometry, const Polygon& destination,
                                   const DistanceField& static_field, const DynamicPotentialSettings& settings,
                                   const GridSettings& grid)
    : DynamicPotential(geometry, std::span<const Polygon>(&destination, 1), static_field, settings, grid) {}

DynamicPotential::DynamicPotential(const Geometry& geometry, std::span<const Polygon> destinations,
                                   const DistanceField& static_field, const DynamicPotentialSettings& settings,
                                   const GridSettings& grid)
    : grid_(rasterise(geometry, settings.cell_size > 0.0 ? settings.cell_size
                                                          : throw std::invalid_argument("dynamic potential: cell_size must be > 0"))),
      static_field_(&static_field),
      settings_(settings) {
  if (!(settings_.saturation_density > 0.0) || !(settings_.kernel_radius > 0.0))
    throw std::invalid_argument("dynamic potential: saturation_density and kernel_radius must be > 0");
  const std::vector<Segment> walls = wall_segments(geometry);
  close_leaks(grid_, walls);
  for (const Polygon& destination : destinations) {
    const std::vector<int> cells = cells_in(grid_, destination);
    sources_.insert(sources_.end(), cells.begin(), cells.end());
  }
  std::sort(sources_.begin(), sources_.end());  // cells_in is sorted: unchanged for one polygon
  sources_.erase(std::unique(sources_.begin(), sources_.end()), sources_.end());
  const int n = grid_.spec.size();
  base_slowness_.assign(n, kInfinity);
  const std::vector<double> f = static_field_speed(grid_, walls, grid);  // empty: F = 1
  for (int idx = 0; idx < n; ++idx) {
    const double speed = f.empty() ? 1.0 : f[idx];
    if (grid_.walkable[idx] && speed > 0.0) base_slowness_[idx] = 1.0 / speed;
  }
  slowness_ = base_slowness_;
  crowd_ = CrowdSlowness(grid_, settings_);
  // Where the delay's gradient is read. A body-disc footprint is lopsided about the body's centre
  // (whole cells), and read at the pedestrian it bent a lone pedestrian's path by 0.07 m; read beyond
  // the body (≤ 0.25 m) plus the bilinear stencil it cannot deflect the pedestrian itself. The density
  // kernel is centred on the body and smooth, so its own gradient vanishes at the pedestrian: read
  // there, which keeps the crowd right around it in view (docs/dynamic-potential.md, variants).
  look_ahead_ = settings_.look_ahead_m >= 0.0                    ? settings_.look_ahead_m
                : settings_.occupancy == Occupancy::Density ? 0.0
                                                             : 0.25 + 1.5 * grid_.spec.h;
  speed_.resize(n);
  for (int idx = 0; idx < n; ++idx) speed_[idx] = std::isfinite(slowness_[idx]) ? 1.0 / slowness_[idx] : 0.0;
  marcher_ = MarchingWorkspace(grid_);
  FastMarchingOptions options;  // second order, as the static field
  options.speed = speed_;
  std::vector<double> t;
  marcher_.solve(sources_, options, t);
  empty_time_ = t;
  travel_time_ = DistanceField(grid_.spec, std::move(t));
  delay_values_.assign(n, 0.0);
  for (int idx = 0; idx < n; ++idx)
    if (!std::isfinite(empty_time_[idx])) delay_values_[idx] = kInfinity;
  delay_ = DistanceField(grid_.spec, delay_values_);
}

void DynamicPotential::update(const AgentsView& agents, int destination_area) {
  const GridSpec& s = grid_.spec;
  bodies_.clear();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    if (!settings_.count_all && agents.destination[k] != destination_area) continue;
    const Vec2 p = agents.position[k];
    const double extra =
        occupied_slowness(agents.velocity[k], agents.v0[k], static_field_->gradient(p), settings_) - 1.0;
    bodies_.push_back({p, agents.radius[k], extra});
  }
  crowd_.apply(bodies_, base_slowness_, slowness_);
  const int n = s.size();
  for (int idx = 0; idx < n; ++idx) speed_[idx] = std::isfinite(slowness_[idx]) ? 1.0 / slowness_[idx] : 0.0;
  FastMarchingOptions options;  // second order, as the static field
  options.speed = speed_;
  marcher_.solve(sources_, options, solution_);
  travel_time_.assign(solution_);  // buffers reused: an update allocates nothing
  for (int idx = 0; idx < n; ++idx)
    delay_values_[idx] = std::isfinite(solution_[idx]) && std::isfinite(empty_time_[idx])
                             ? solution_[idx] - empty_time_[idx]
                             : kInfinity;
  delay_.assign(delay_values_);
  ready_ = true;
}

Vec2 DynamicPotential::direction(Vec2 p) const {
  const double w = std::clamp(settings_.impact_percent / 100.0, 0.0, 1.0);
  if (!ready_ || w <= 0.0) return static_field_->direction(p);
  // T ≈ S_fine + (T_coarse − S_coarse): the crowd's delay comes from the coarse grid, the shape of the
  // empty field from the fine static one. With nobody present the delay is exactly 0 and the walking
  // direction is exactly the static one (the coarse grid's own discretisation error cancels).
  // The delay is read look_ahead_ ahead along the static direction (0 for the density occupancy, see
  // the constructor). DynamicDirection::TravelTime: plain −∇T at the pedestrian instead.
  const Vec2 e_static = static_field_->direction(p);
  const Vec2 g = settings_.direction == DynamicDirection::TravelTime
                     ? travel_time_.gradient(p)
                     : static_field_->gradient(p) + delay_.gradient(p + look_ahead_ * e_static);
  const double g_len = norm(g);
  if (g_len < 1e-12) return static_field_->direction(p);
  const Vec2 e_dyn = (-1.0 / g_len) * g;
  if (w >= 1.0) return e_dyn;
  const Vec2 blend = w * e_dyn + (1.0 - w) * e_static;
  const double len = norm(blend);
  return len > 1e-9 ? (1.0 / len) * blend : e_dyn;  // opposite directions: follow the quicker one
}

}  // namespace pedroute
