#include "sim/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pedroute {

namespace {

constexpr int kSpacingBisections = 24;   // spacing to ~1e-7 of its bracket
constexpr int kMaxRelaxationSweeps = 2000;
constexpr int kPlacementAttempts = 4;
constexpr double kContactGap_m = 1e-3;   // pushes aim 1 mm beyond contact, so sweeps end

// Discs bucketed on a uniform grid (counting sort, flat arrays) for "who is near p".
class DiscGrid {
 public:
  DiscGrid(Box box, double cell, std::span<const Vec2> centres, std::span<const double> radii)
      : x0_(box.min.x), y0_(box.min.y), h_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x) / h_)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y) / h_)) + 1);
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    std::vector<int> key(centres.size());
    for (std::size_t k = 0; k < centres.size(); ++k) ++start_[(key[k] = cell_of(centres[k])) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(centres.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < centres.size(); ++k) items_[fill[key[k]]++] = {{centres[k], radii[k]}, static_cast<int>(k)};
  }
  // Calls fn(disc, index) for every disc whose cell meets the square of half-width reach round p.
  template <class Fn>
  void for_near(Vec2 p, double reach, Fn&& fn) const {
    const int i0 = ix(p.x - reach), i1 = ix(p.x + reach), j0 = iy(p.y - reach), j1 = iy(p.y + reach);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (int k = start_[j * nx_ + i]; k < start_[j * nx_ + i + 1]; ++k) fn(items_[k].disc, items_[k].index);
  }

 private:
  struct Item {
    Disc disc;
    int index;
  };
  int ix(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / h_)), 0, nx_ - 1); }
  int iy(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / h_)), 0, ny_ - 1); }
  int cell_of(Vec2 p) const { return iy(p.y) * nx_ + ix(p.x); }
  double x0_, y0_, h_;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;
  std::vector<Item> items_;
};

DiscGrid grid_of(Box box, std::span<const Disc> discs, double cell) {
  std::vector<Vec2> c;
  std::vector<double> r;
  for (const Disc& d : discs) c.push_back(d.centre), r.push_back(d.radius);
  return DiscGrid(box, cell, c, r);
}

double max_radius(std::span<const Disc> discs, double at_least) {
  for (const Disc& d : discs) at_least = std::max(at_least, d.radius);
  return at_least;
}

std::vector<Vec2> sites_clear_of(Box box, double spacing, double clearance, const PlacementRule& rule,
                                 std::span<const Disc> fixed, const DiscGrid& fixed_grid, double fixed_r_max) {
  std::vector<Vec2> sites;
  const double row = spacing * std::sqrt(3.0) / 2.0;
  for (int j = 0;; ++j) {
    const double y = box.min.y + clearance + j * row;
    if (y > box.max.y) break;
    for (int i = 0;; ++i) {
      const Vec2 p{box.min.x + clearance + (j % 2 ? 0.5 * spacing : 0.0) + i * spacing, y};
      if (p.x > box.max.x) break;
      if (!rule(p, clearance)) continue;
      bool free = true;
      if (!fixed.empty())
        fixed_grid.for_near(p, clearance + fixed_r_max, [&](const Disc& d, int) {
          const double m = d.radius + clearance;
          if (dot(p - d.centre, p - d.centre) < m * m) free = false;
        });
      if (free) sites.push_back(p);
    }
  }
  return sites;
}

// Gauss-Seidel sweeps: each body in turn is pushed out of every body it overlaps, along the line of
// centres, by half the overlap (all of it against a fixed disc); a move that would break the rule
// is halved once, else dropped. Returns true after a sweep that found no overlap (and so moved
// nothing): the configuration it checked is the one returned.
bool relax(std::vector<Vec2>& x, std::span<const double> r, std::span<const Disc> fixed, Box box,
           const PlacementRule& rule) {
  const int n = static_cast<int>(x.size());
  const double r_max = *std::max_element(r.begin(), r.end());
  const double fixed_r_max = max_radius(fixed, 0.0);
  const DiscGrid fixed_grid = grid_of(box, fixed, 2.0 * std::max(r_max, fixed_r_max));
  for (int sweep = 0; sweep < kMaxRelaxationSweeps; ++sweep) {
    // Binned at the sweep's start; a body moves at most r/4 per sweep, so the reach covers that too.
    const DiscGrid grid(box, 2.0 * r_max, x, r);
    bool overlap = false;
    for (int a = 0; a < n; ++a) {
      Vec2 sum{0.0, 0.0};
      auto away = [&](Vec2 other, double need, double share, int tie) {
        const Vec2 d = x[a] - other;
        const double dist = norm(d);
        if (dist >= need) return;
        overlap = true;
        const Vec2 u = dist > 0.0 ? (1.0 / dist) * d : Vec2{tie < a ? 1.0 : -1.0, 0.0};
        sum = sum + share * (need + kContactGap_m - dist) * u;
      };
      grid.for_near(x[a], 2.5 * r_max, [&](const Disc&, int b) {
        if (b != a) away(x[b], r[a] + r[b], 0.5, b);
      });
      if (!fixed.empty())
        fixed_grid.for_near(x[a], r[a] + fixed_r_max, [&](const Disc& d, int) { away(d.centre, r[a] + d.radius, 1.0, -1); });
      if (sum.x == 0.0 && sum.y == 0.0) continue;
      // A body squeezed from many sides moves at most a quarter radius per sweep.
      const double len = norm(sum), cap = 0.25 * r[a];
      const Vec2 push = len > cap ? (cap / len) * sum : sum;
      if (rule(x[a] + push, r[a])) x[a] = x[a] + push;
      else if (rule(x[a] + 0.5 * push, r[a])) x[a] = x[a] + 0.5 * push;
    }
    if (!overlap) return true;
  }
  return false;
}

}  // namespace

double densest_lattice_spacing(double rms_radius) {
  return 2.0 * rms_radius * std::sqrt(kHexPackingFraction / kJammingPackingFraction);
}

std::vector<Vec2> hex_lattice_sites(Box box, double spacing, double clearance, const PlacementRule& rule,
                                    std::span<const Disc> fixed) {
  const double fixed_r_max = max_radius(fixed, clearance);
  return sites_clear_of(box, spacing, clearance, rule, fixed, grid_of(box, fixed, 2.0 * fixed_r_max), fixed_r_max);
}

std::optional<std::vector<Vec2>> place_dense(const DensePlacementInput& in, const PlacementRule& rule, SplitMix64& rng) {
  const int n = static_cast<int>(in.radii.size());
  if (n == 0) return std::vector<Vec2>{};
  const double fixed_r_max = max_radius(in.fixed, in.clearance);
  const DiscGrid fixed_grid = grid_of(in.box, in.fixed, 2.0 * fixed_r_max);
  auto sites_at = [&](double s) { return sites_clear_of(in.box, s, in.clearance, rule, in.fixed, fixed_grid, fixed_r_max); };
  // The largest spacing that still has a site for everyone: bisection, lo always feasible.
  double lo = in.min_spacing;
  std::vector<Vec2> sites = sites_at(lo);
  if (static_cast<int>(sites.size()) < n) return std::nullopt;
  const double box_area = (in.box.max.x - in.box.min.x) * (in.box.max.y - in.box.min.y);
  double hi = std::max(lo, std::sqrt(2.0 * box_area / (std::sqrt(3.0) * n)));  // n sites on the unclipped box
  if (std::vector<Vec2> at_hi = sites_at(hi); static_cast<int>(at_hi.size()) >= n) {
    lo = hi, sites = std::move(at_hi);
  } else {
    for (int it = 0; it < kSpacingBisections; ++it) {
      const double mid = 0.5 * (lo + hi);
      std::vector<Vec2> at_mid = sites_at(mid);
      if (static_cast<int>(at_mid.size()) >= n) lo = mid, sites = std::move(at_mid);
      else hi = mid;
    }
  }
  // A random subset of the sites, in random order (pedestrian k takes site k), jittered by the slack
  // the mean body leaves between lattice neighbours where the rule allows, then relaxed. Near the
  // limit an unlucky draw can jam: then another subset and jitter, a few times.
  double mean_r = 0.0;
  for (double r : in.radii) mean_r += r / n;
  const double jitter = 0.5 * std::max(0.0, lo - 2.0 * mean_r);
  Box grid_box = in.box;
  grid_box.min = grid_box.min - Vec2{1.0, 1.0}, grid_box.max = grid_box.max + Vec2{1.0, 1.0};
  const int m = static_cast<int>(sites.size());
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    for (int k = 0; k < n; ++k) std::swap(sites[k], sites[k + rng.below(m - k)]);
    std::vector<Vec2> centres(sites.begin(), sites.begin() + n);
    for (int k = 0; k < n; ++k) {
      const Vec2 q = centres[k] + Vec2{rng.uniform(-jitter, jitter), rng.uniform(-jitter, jitter)};
      if (rule(q, in.radii[k])) centres[k] = q;
    }
    if (relax(centres, in.radii, in.fixed, grid_box, rule)) return centres;
  }
  return std::nullopt;
}

}  // namespace pedroute
