#include "field/grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "field/grid_size.hpp"
#include "geometry/wall_index.hpp"

namespace pedroute {
namespace {

// Scanline fill by cell centres, even-odd over all rings of the polygon (holes excluded for free).
template <class Fn>
void for_cells_in_polygon(const GridSpec& spec, const Polygon& polygon, Fn&& fn) {
  std::vector<const Ring*> rings{&polygon.outer};
  for (const Ring& h : polygon.holes) rings.push_back(&h);
  const Box box = bounding_box(polygon);
  const int j0 = std::max(0, static_cast<int>(std::floor((box.min.y - spec.y0) / spec.h - 0.5)));
  const int j1 = std::min(spec.ny - 1, static_cast<int>(std::ceil((box.max.y - spec.y0) / spec.h - 0.5)));
  std::vector<double> xs;
  for (int j = j0; j <= j1; ++j) {
    const double y = spec.y0 + (j + 0.5) * spec.h;
    xs.clear();
    for (const Ring* ring : rings) {
      const std::size_t n = ring->size();
      for (std::size_t k = 0; k < n; ++k) {
        const Vec2 a = (*ring)[k], b = (*ring)[(k + 1) % n];
        if ((a.y > y) != (b.y > y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x_c = x0 + (i+0.5)h lies in [xs[k], xs[k+1]].
      const int i0 = std::max(0, static_cast<int>(std::ceil((xs[k] - spec.x0) / spec.h - 0.5)));
      const int i1 = std::min(spec.nx - 1, static_cast<int>(std::floor((xs[k + 1] - spec.x0) / spec.h - 0.5)));
      for (int i = i0; i <= i1; ++i) fn(spec.index(i, j));
    }
  }
}

}  // namespace

Grid rasterise(const Geometry& geometry, double h) {
  const Box box = bounding_box(geometry);
  Grid grid;
  grid.spec.h = h;
  grid.spec.x0 = box.min.x;
  grid.spec.y0 = box.min.y;
  // Scenario validation refuses such grids with a proper message; this guards code-built geometry.
  const GridSize size = grid_size(box, h);
  if (!grid_is_addressable(size))
    throw std::length_error("rasterise: a grid of " + std::to_string(size.nx) + " x " + std::to_string(size.ny) +
                            " cells cannot be indexed with 32-bit cell numbers");
  grid.spec.nx = static_cast<int>(size.nx);
  grid.spec.ny = static_cast<int>(size.ny);
  grid.walkable.assign(grid.spec.size(), 0);
  for (const Polygon& w : geometry.walkable)
    for_cells_in_polygon(grid.spec, w, [&](int idx) { grid.walkable[idx] = 1; });
  for (const Polygon& o : geometry.obstacles)
    for_cells_in_polygon(grid.spec, o, [&](int idx) { grid.walkable[idx] = 0; });
  return grid;
}

std::vector<int> cells_in(const Grid& grid, const Polygon& polygon) {
  std::vector<int> out;
  for_cells_in_polygon(grid.spec, polygon, [&](int idx) {
    if (grid.walkable[idx]) out.push_back(idx);
  });
  std::sort(out.begin(), out.end());
  if (!out.empty()) return out;
  // Thinner than a cell: take the walkable cell nearest to the vertex mean.
  Vec2 c{};
  for (Vec2 p : polygon.outer) c = c + p;
  c = (1.0 / static_cast<double>(std::max<std::size_t>(1, polygon.outer.size()))) * c;
  double best = kInfinity;
  int best_idx = -1;
  for (int idx = 0; idx < grid.spec.size(); ++idx) {
    if (!grid.walkable[idx]) continue;
    const double d = norm(grid.spec.centre(idx) - c);
    if (d < best) best = d, best_idx = idx;
  }
  if (best_idx >= 0) out.push_back(best_idx);
  return out;
}

std::vector<int> cells_in(const Grid& grid, std::span<const Polygon> polygons) {
  std::vector<int> out;
  for (const Polygon& polygon : polygons) {
    const std::vector<int> cells = cells_in(grid, polygon);
    out.insert(out.end(), cells.begin(), cells.end());
  }
  std::sort(out.begin(), out.end());  // cells_in is sorted: unchanged for one polygon
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<double> static_field_speed(const Grid& grid, std::span<const Segment> walls, const GridSettings& settings) {
  if (!settings.wall_penalty) return {};
  return wall_penalty_speed(grid, walls,
                            {settings.wall_penalty_range, settings.wall_penalty_min_speed,
                             settings.wall_penalty_in_narrow_passages});
}

namespace {

// Whether the wall's bounding box comes within `reach` of p: the cheap reject before an exact distance.
bool box_within(const Segment& w, Vec2 p, double reach) {
  return p.x >= std::min(w.a.x, w.b.x) - reach && p.x <= std::max(w.a.x, w.b.x) + reach &&
         p.y >= std::min(w.a.y, w.b.y) - reach && p.y <= std::max(w.a.y, w.b.y) + reach;
}

// The grid's extent: every cell centre lies inside, so a wall index over it misses nothing.
Box grid_box(const GridSpec& s) { return {{s.x0, s.y0}, {s.x0 + s.nx * s.h, s.y0 + s.ny * s.h}}; }

}  // namespace

std::vector<double> wall_distance(const Grid& grid, std::span<const Segment> walls, double cap) {
  const GridSpec& s = grid.spec;
  std::vector<double> distance(s.size(), 0.0);
  // Only the segments within cap of a cell's bucket can be nearer than cap: the cost follows the
  // cells, not cells × segments (a CAD plan has thousands). The minimum is the same as over all.
  // Not WallIndex::clearance: it squares and roots, norm() takes hypot, and the two differ in the
  // last bit, which every field and run downstream would inherit.
  const WallIndex index({walls.begin(), walls.end()}, grid_box(s), std::max(cap, s.h), cap);
  for (int idx = 0; idx < s.size(); ++idx) {
    if (!grid.walkable[idx]) continue;
    const Vec2 c = s.centre(idx);
    double d = cap;
    for (int k : index.near(c)) {
      const Segment& w = index.segment(k);
      if (box_within(w, c, d)) d = std::min(d, norm(closest_point(w, c) - c));
    }
    distance[idx] = d;
  }
  return distance;
}

namespace {

// The segments whose bounding box comes within `reach` of p, in segment order; `index` must hold
// every segment within `reach` of p (its pad ≥ reach).
std::vector<Segment> walls_near(Vec2 p, const WallIndex& index, double reach) {
  std::vector<Segment> near;
  for (int k : index.near(p))
    if (box_within(index.segment(k), p, reach)) near.push_back(index.segment(k));
  return near;
}

bool wall_within(Vec2 p, std::span<const Segment> walls, double d) {
  for (const Segment& w : walls)
    if (norm(closest_point(w, p) - p) <= d) return true;
  return false;
}

// The direction along the wall nearest to p: the passage's axis where p lies on its crest (along a
// wall's face; round a corner, perpendicular to the way to it).
Vec2 axis_at(Vec2 p, std::span<const Segment> walls) {
  double best = kInfinity;
  Vec2 axis{1.0, 0.0};
  for (const Segment& w : walls) {
    const Vec2 c = closest_point(w, p);
    const double d = norm(c - p);
    if (d >= best) continue;
    best = d;
    const Vec2 along = w.b - w.a;
    const bool at_end = norm(c - w.a) < 1e-9 || norm(c - w.b) < 1e-9;
    const Vec2 v = at_end && d > 0.0 ? Vec2{-(p - c).y, (p - c).x} : along;
    if (norm(v) > 0.0) axis = (1.0 / norm(v)) * v;
  }
  return axis;
}

}  // namespace

std::vector<double> passage_clearance(const Grid& grid, std::span<const Segment> walls, std::span<const double> distance) {
  const GridSpec& s = grid.spec;
  std::vector<double> clearance(s.size(), -1.0);  // −1: not yet known
  // Cells at the highest distance (in rooms: the distance's cap) climb nowhere and open onto
  // nothing wider, so their clearance is that distance. Settling them first keeps the open floor,
  // most of a large grid, out of the sort.
  double top = 0.0;
  for (int idx = 0; idx < s.size(); ++idx)
    if (grid.walkable[idx]) top = std::max(top, distance[idx]);
  std::vector<int> order;
  for (int idx = 0; idx < s.size(); ++idx)
    if (grid.walkable[idx]) {
      if (distance[idx] == top)
        clearance[idx] = top;
      else
        order.push_back(idx);
    }
  // Highest first, so that every cell an ascent can step to is done before the cells below it.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return distance[a] != distance[b] ? distance[a] > distance[b] : a < b;
  });
  // Crest cells look for walls up to reach + level + h = 3·level + 2h from themselves (below).
  const double crest_reach = 3.0 * top + 2.0 * s.h;
  const WallIndex index({walls.begin(), walls.end()}, grid_box(s), std::max(crest_reach, s.h), crest_reach);
  auto cell_at = [&](Vec2 q) {
    const int i = static_cast<int>(std::floor((q.x - s.x0) / s.h)), j = static_cast<int>(std::floor((q.y - s.y0) / s.h));
    return grid.is_walkable(i, j) ? s.index(i, j) : -1;
  };
  for (const int idx : order) {
    const int i = idx % s.nx, j = idx / s.nx;
    // The highest neighbour above the cell. Differences of rounding only do not count, neither for
    // "above" (else on a crest at 45° to the grid the ascent runs along it out of the passage) nor
    // between equally high neighbours (the first in scan order is taken).
    constexpr double kRounding = 1e-9;  // [m]
    int up = -1;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !grid.is_walkable(i + di, j + dj)) continue;
        const int n = s.index(i + di, j + dj);
        if (distance[n] > distance[idx] + kRounding && (up < 0 || distance[n] > distance[up] + kRounding)) up = n;
      }
    if (up >= 0) {
      clearance[idx] = clearance[up];
      continue;
    }
    // A crest cell: the ascent ends here, at the passage's half-width. Follow the crest along the
    // passage's axis (exact wall distances, so that a passage drawn at an angle to the grid reads
    // as one drawn along it) until the walls fall back (it opens) or close it. No longer than the
    // passage is wide (the thickness of a door in a wall), it is a door and the ascent goes on
    // beyond it; longer, it is a corridor, whose clearance is its half-width.
    const double level = distance[idx], step = 0.5 * s.h, reach = 2.0 * level + s.h;
    const Vec2 p = s.centre(idx);
    const std::vector<Segment> near = walls_near(p, index, reach + level + s.h);
    const Vec2 u = axis_at(p, near);
    double length = 0.0, beyond = -1.0;
    for (const double sign : {-1.0, 1.0}) {
      double t = step;
      for (; t <= reach; t += step) {
        const Vec2 q = p + (sign * t) * u;
        if (cell_at(q) < 0) break;  // closed by a wall across the crest
        if (!wall_within(q, near, level + 1e-6)) {
          // It opens: the ascent goes on from the first cell beyond that knows its clearance.
          for (double r = t; r <= t + reach; r += step) {
            const int c = cell_at(p + (sign * r) * u);
            if (c < 0) break;
            if (clearance[c] >= 0.0) {
              beyond = std::max(beyond, clearance[c]);
              break;
            }
          }
          break;
        }
      }
      length += t;
    }
    clearance[idx] = beyond >= 0.0 && length <= 2.0 * level + s.h ? beyond : level;
  }
  return clearance;
}

std::vector<double> wall_penalty_speed(const Grid& grid, std::span<const Segment> walls, const WallPenalty& penalty) {
  const double range = penalty.range;
  // Passages narrower than twice the range: the clearance is computed up to 2·range, where the
  // penalty is back at full strength.
  const std::vector<double> distance = wall_distance(grid, walls, penalty.in_narrow_passages ? range : 2.0 * range);
  const std::vector<double> clearance =
      penalty.in_narrow_passages ? std::vector<double>{} : passage_clearance(grid, walls, distance);
  std::vector<double> speed(grid.spec.size(), 0.0);
  for (int idx = 0; idx < grid.spec.size(); ++idx) {
    if (!grid.walkable[idx]) continue;
    const double full = penalty.min_speed + (1.0 - penalty.min_speed) * std::clamp(distance[idx] / range, 0.0, 1.0);
    const double strength = clearance.empty() ? 1.0 : std::clamp((clearance[idx] - range) / range, 0.0, 1.0);
    speed[idx] = strength * full + (1.0 - strength);  // = full exactly at strength 1
  }
  return speed;
}

}  // namespace pedroute
