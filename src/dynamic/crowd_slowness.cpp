// The crowd's added slowness on the dynamic potential's grid (spec §7; docs/dynamic-potential.md).
#include "dynamic/crowd_slowness.hpp"

#include <algorithm>
#include <cmath>

namespace pedroute {
namespace {

constexpr double kFixed = 1099511627776.0;  // 2^40: fixed-point unit of the sums

struct CellRange {
  int i0, i1, j0, j1;
};

// Lattice cells (not clamped to the grid) whose centre lies within r of p.
CellRange cells_within(const GridSpec& s, Vec2 p, double r) {
  return {static_cast<int>(std::ceil((p.x - r - s.x0) / s.h - 0.5)), static_cast<int>(std::floor((p.x + r - s.x0) / s.h - 0.5)),
          static_cast<int>(std::ceil((p.y - r - s.y0) / s.h - 0.5)), static_cast<int>(std::floor((p.y + r - s.y0) / s.h - 0.5))};
}

}  // namespace

std::vector<double> kernel_coverage(const Grid& grid, const DynamicPotentialSettings& settings) {
  const GridSpec& spec = grid.spec;
  std::vector<double> coverage(spec.size(), 1.0);
  if (settings.occupancy != Occupancy::Density) return coverage;
  // Boundary correction (renormalisation): near a wall part of a body's kernel falls on cells
  // nobody can stand on, so a crowd that fills the walkable space up to the wall would look
  // thinner there. Dividing by the walkable share of the kernel restores its density.
  const double r = settings.kernel_radius, r2 = r * r;
  const int reach = static_cast<int>(std::floor(r / spec.h));
  struct Offset { int di, dj; double w; };
  std::vector<Offset> offsets;
  double total = 0.0;
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const double w = biweight((di * di + dj * dj) * spec.h * spec.h, r2);
      if (w > 0.0) offsets.push_back({di, dj, w}), total += w;
    }
  if (total <= 0.0) return coverage;  // kernel smaller than a cell: a body falls on one cell, no correction
  for (int j = 0; j < spec.ny; ++j)
    for (int i = 0; i < spec.nx; ++i) {
      const int idx = spec.index(i, j);
      if (!grid.walkable[idx]) continue;
      double inside = 0.0;
      for (const Offset& o : offsets)
        if (grid.is_walkable(i + o.di, j + o.dj)) inside += o.w;
      coverage[idx] = inside / total;
    }
  return coverage;
}

CrowdSlowness::CrowdSlowness(const Grid& grid, const DynamicPotentialSettings& settings, std::span<const double> coverage)
    : spec_(grid.spec), walkable_(grid.walkable), settings_(settings), coverage_(coverage) {
  mass_.assign(spec_.size(), 0);
  weighted_.assign(spec_.size(), 0);
}

void CrowdSlowness::stamp_density(const BodyDelay& body) {
  const double r = settings_.kernel_radius, r2 = r * r;
  const Vec2 p = body.position;
  const CellRange c = cells_within(spec_, p, r);
  double total = 0.0;  // over every lattice cell, walkable or not (the boundary correction's reference)
  for (int j = c.j0; j <= c.j1; ++j)
    for (int i = c.i0; i <= c.i1; ++i) {
      const Vec2 q = spec_.centre(i, j);
      total += biweight((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y), r2);
    }
  auto add = [&](int i, int j, double share) {
    if (!spec_.inside(i, j)) return;
    const int idx = spec_.index(i, j);
    if (!walkable_[idx]) return;
    mass_[idx] += std::llround(share * kFixed);
    weighted_[idx] += std::llround(share * body.extra * kFixed);
  };
  if (total <= 0.0) {  // the kernel holds no cell centre: the body's cell takes it all
    add(static_cast<int>(std::floor((p.x - spec_.x0) / spec_.h)), static_cast<int>(std::floor((p.y - spec_.y0) / spec_.h)), 1.0);
    return;
  }
  for (int j = c.j0; j <= c.j1; ++j)
    for (int i = c.i0; i <= c.i1; ++i) {
      const Vec2 q = spec_.centre(i, j);
      const double w = biweight((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y), r2);
      if (w > 0.0) add(i, j, w / total);
    }
}

void CrowdSlowness::stamp_disc(const BodyDelay& body, std::span<const double> base, std::vector<double>& slowness) const {
  const Vec2 p = body.position;
  const double r = body.radius;
  auto occupy = [&](int i, int j) {
    if (!spec_.inside(i, j)) return;
    const int idx = spec_.index(i, j);
    if (!walkable_[idx]) return;
    slowness[idx] = std::max(slowness[idx], base[idx] + body.extra);  // shared cell: the largest delay
  };
  const int ic = static_cast<int>(std::floor((p.x - spec_.x0) / spec_.h));
  const int jc = static_cast<int>(std::floor((p.y - spec_.y0) / spec_.h));
  occupy(ic, jc);  // always the cell holding the centre, so that a body smaller than a cell counts
  const double half = 0.5 * spec_.h;
  // Body centre: cells whose centre lies in the disc. Body overlap: cells whose square meets it.
  const double reach = settings_.occupancy == Occupancy::BodyOverlap ? r + half : r;
  const CellRange c = cells_within(spec_, p, reach);
  for (int j = c.j0; j <= c.j1; ++j)
    for (int i = c.i0; i <= c.i1; ++i) {
      const Vec2 q = spec_.centre(i, j);
      double dx = std::abs(q.x - p.x), dy = std::abs(q.y - p.y);
      if (settings_.occupancy == Occupancy::BodyOverlap) dx = std::max(0.0, dx - half), dy = std::max(0.0, dy - half);
      if (dx * dx + dy * dy <= r * r) occupy(i, j);
    }
}

void CrowdSlowness::apply(std::span<const BodyDelay> bodies, std::span<const double> base, std::vector<double>& slowness) {
  slowness.assign(base.begin(), base.end());
  if (settings_.occupancy != Occupancy::Density) {
    for (const BodyDelay& b : bodies) stamp_disc(b, base, slowness);
    return;
  }
  std::fill(mass_.begin(), mass_.end(), 0);
  std::fill(weighted_.begin(), weighted_.end(), 0);
  for (const BodyDelay& b : bodies) stamp_density(b);
  // ρ = bodies per m² (boundary-corrected); the cell's added slowness is min(1, ρ/ρ_sat) times the
  // mean of its pedestrians' g·(1 + h·cos) terms, weighted as their bodies are.
  const double cell_area = spec_.h * spec_.h;
  const int n = spec_.size();
  for (int idx = 0; idx < n; ++idx) {
    if (mass_[idx] <= 0 || !std::isfinite(base[idx])) continue;
    const double m = static_cast<double>(mass_[idx]);
    const double rho = m / kFixed / cell_area / coverage_[idx];
    const double fill = std::min(1.0, rho / settings_.saturation_density);
    slowness[idx] = base[idx] + fill * (static_cast<double>(weighted_[idx]) / m);
  }
}

double CrowdSlowness::people(int idx) const {
  return mass_.empty() ? 0.0 : static_cast<double>(mass_[idx]) / kFixed;
}

double CrowdSlowness::density(int idx) const {
  const double covered = coverage_.empty() ? 0.0 : coverage_[idx];
  return covered > 0.0 ? people(idx) / (spec_.h * spec_.h * covered) : 0.0;
}

}  // namespace pedroute
