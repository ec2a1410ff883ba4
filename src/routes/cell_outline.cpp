// Marching squares on a cell mask (threshold ½ between cell centres). The outline passes between
// every cell of the set and every cell outside it, so rasterising the polygon by cell centres
// (cells_in) gives the set back. Diagonal-only contacts stay separate (4-connectivity, as the
// components of the slice graph), which keeps every ring simple.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "routes/route_generator.hpp"

namespace pedroute {
namespace {

double signed_area(const Ring& r) {
  double a = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) a += cross(r[k], r[(k + 1) % r.size()]);
  return 0.5 * a;
}

// Drops vertices where the ring goes straight on.
Ring drop_collinear(Ring ring, double tolerance) {
  bool changed = true;
  while (changed && ring.size() > 3) {
    changed = false;
    Ring out;
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 prev = out.empty() ? ring[(k + n - 1) % n] : out.back();
      const Vec2 p = ring[k], next = ring[(k + 1) % n];
      const Vec2 u = p - prev, v = next - p;
      if (std::abs(cross(u, v)) <= tolerance * norm(u) * norm(v) + 1e-15 && dot(u, v) > 0.0) {
        changed = true;
        continue;
      }
      out.push_back(p);
    }
    if (out.size() < 3) break;
    ring = std::move(out);
  }
  return ring;
}

struct Lattice {
  int nx, ny;  // cells; the lattice of corners is padded by one on every side
  int key(int kind, int i, int j) const { return ((j + 1) * (nx + 2) + (i + 1)) * 2 + kind; }  // 0 = H, 1 = V
};

std::vector<Polygon> outline_with(const Geometry& geometry, const Grid& grid, const std::vector<std::uint8_t>& in,
                                  const OutlineLevels& levels, double wall_fraction) {
  const GridSpec& s = grid.spec;
  const Lattice lat{s.nx, s.ny};
  auto inside = [&](int i, int j) { return s.inside(i, j) && in[s.index(i, j)] != 0; };
  auto centre = [&](int i, int j) { return Vec2{s.x0 + (i + 0.5) * s.h, s.y0 + (j + 0.5) * s.h}; };
  const int nkeys = (s.nx + 2) * (s.ny + 2) * 2;
  std::vector<int> next(nkeys, -1);
  // A square with three cells of the set whose fourth is not walkable: the chamfer between the two
  // lattice-edge vertices would cut the obstacle's corner, so the outline bends through a point on
  // the diagonal toward the obstacle, short of it (corner_of[from] = that fourth cell + 1).
  std::vector<int> corner_of(nkeys, 0);
  std::vector<std::pair<int, int>> corners{{0, 0}};  // (cell of the set, non-walkable cell), padded indices
  for (int j = -1; j < s.ny; ++j)
    for (int i = -1; i < s.nx; ++i) {
      const int code = (inside(i, j) ? 1 : 0) | (inside(i + 1, j) ? 2 : 0) | (inside(i + 1, j + 1) ? 4 : 0) |
                       (inside(i, j + 1) ? 8 : 0);
      if (code == 0 || code == 15) continue;
      const int B = lat.key(0, i, j), T = lat.key(0, i, j + 1), L = lat.key(1, i, j), R = lat.key(1, i + 1, j);
      // Oriented so that the set is on the left: outer rings counter-clockwise, holes clockwise.
      auto seg = [&](int from, int to) { next[from] = to; };
      if (code == 7 || code == 11 || code == 13 || code == 14) {
        // The cell outside the set and the one diagonally opposite it in this square.
        const int oi = code == 7 || code == 14 ? i : i + 1, oj = code == 7 || code == 11 ? j + 1 : j;
        const int ai = 2 * i + 1 - oi, aj = 2 * j + 1 - oj;
        if (!grid.is_walkable(oi, oj)) {
          const int from = code == 7 ? T : code == 11 ? R : code == 13 ? B : L;
          corner_of[from] = static_cast<int>(corners.size());
          corners.push_back({(aj + 1) * (s.nx + 2) + (ai + 1), (oj + 1) * (s.nx + 2) + (oi + 1)});
        }
      }
      switch (code) {
        case 1: seg(B, L); break;
        case 2: seg(R, B); break;
        case 4: seg(T, R); break;
        case 8: seg(L, T); break;
        case 3: seg(R, L); break;
        case 6: seg(T, B); break;
        case 12: seg(L, R); break;
        case 9: seg(B, T); break;
        case 7: seg(T, L); break;
        case 11: seg(R, T); break;
        case 13: seg(B, R); break;
        case 14: seg(L, B); break;
        case 5: seg(B, L); seg(T, R); break;
        case 10: seg(R, B); seg(L, T); break;
        default: break;
      }
    }
  // Vertex on the lattice edge `key`: halfway from the inner to the outer centre, or short of the
  // wall when the outer cell is not walkable.
  auto vertex = [&](int key) {
    const int kind = key % 2, cell = key / 2;
    const int i = cell % (s.nx + 2) - 1, j = cell / (s.nx + 2) - 1;
    const int i2 = kind == 0 ? i + 1 : i, j2 = kind == 0 ? j : j + 1;
    // (ai, aj) is the cell of the set, (bi, bj) the one outside it.
    const bool first_in = inside(i, j);
    const int ai = first_in ? i : i2, aj = first_in ? j : j2, bi = first_in ? i2 : i, bj = first_in ? j2 : j;
    const Vec2 a = centre(ai, aj), b = centre(bi, bj);
    if (grid.is_walkable(bi, bj) && is_walkable(geometry, b)) {
      double f = 0.5;
      if (!levels.distance.empty()) {
        const double da = levels.distance[s.index(ai, aj)], db = levels.distance[s.index(bi, bj)];
        if (std::isfinite(da) && std::isfinite(db)) {
          if (da < levels.upper && db >= levels.upper) f = (levels.upper - da) / (db - da);
          else if (da >= levels.lower && db < levels.lower) f = (da - levels.lower) / (da - db);
        }
      }
      // Next to an obstacle cell the chamfer to the neighbouring vertex could cut the obstacle's
      // corner: stay on the set's side of the midpoint there, as at walls.
      const bool horizontal = kind == 0;
      const int ci[4] = {horizontal ? i : i - 1, horizontal ? i + 1 : i - 1, horizontal ? i : i + 1,
                         horizontal ? i + 1 : i + 1};
      const int cj[4] = {horizontal ? j - 1 : j, horizontal ? j - 1 : j + 1, horizontal ? j + 1 : j,
                         horizontal ? j + 1 : j + 1};
      bool near_obstacle = false;
      for (int q = 0; q < 4; ++q) near_obstacle = near_obstacle || !grid.is_walkable(ci[q], cj[q]);
      if (near_obstacle) f = std::min(f, wall_fraction);
      return a + std::clamp(f, 0.02, 0.95) * (b - a);
    }
    double lo = 0.0, hi = 1.0;  // a walkable, b not: bisect the boundary
    for (int it = 0; it < 20; ++it) {
      const double mid = 0.5 * (lo + hi);
      (is_walkable(geometry, a + mid * (b - a)) ? lo : hi) = mid;
    }
    return a + std::min(0.5, wall_fraction * lo) * (b - a);
  };

  // The bend point for a corner square: from the centre of the set's cell diagonally opposite the
  // non-walkable one, toward it, stopping short of the obstacle.
  auto corner_point = [&](std::pair<int, int> cells) {
    const int ai = cells.first % (s.nx + 2) - 1, aj = cells.first / (s.nx + 2) - 1;
    const int oi = cells.second % (s.nx + 2) - 1, oj = cells.second / (s.nx + 2) - 1;
    const Vec2 a = centre(ai, aj), b = centre(oi, oj);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 20; ++it) {
      const double mid = 0.5 * (lo + hi);
      (is_walkable(geometry, a + mid * (b - a)) ? lo : hi) = mid;
    }
    return a + std::min(0.5, wall_fraction * lo) * (b - a);
  };

  std::vector<Ring> outers, holes;
  std::vector<char> used(nkeys, 0);
  for (int start = 0; start < nkeys; ++start) {
    if (next[start] < 0 || used[start]) continue;
    Ring ring;
    for (int k = start; !used[k]; k = next[k]) {
      used[k] = 1;
      ring.push_back(vertex(k));
      if (corner_of[k] > 0) ring.push_back(corner_point(corners[corner_of[k]]));
      if (next[k] < 0) break;  // cannot happen for a closed outline
    }
    ring = drop_collinear(std::move(ring), 1e-9);
    if (ring.size() < 3) continue;
    (signed_area(ring) > 0.0 ? outers : holes).push_back(std::move(ring));
  }
  std::vector<Polygon> polys;
  for (Ring& r : outers) polys.push_back({std::move(r), {}});
  for (Ring& h : holes) {
    // The smallest outer ring around the hole owns it.
    int best = -1;
    double best_area = kInfinity;
    for (std::size_t p = 0; p < polys.size(); ++p) {
      const Polygon outer_only{polys[p].outer, {}};
      const double a = signed_area(polys[p].outer);
      if (a < best_area && contains(outer_only, h.front())) best = static_cast<int>(p), best_area = a;
    }
    if (best >= 0) polys[best].holes.push_back(std::move(h));
  }
  std::stable_sort(polys.begin(), polys.end(),
                   [](const Polygon& a, const Polygon& b) { return area_of(a) > area_of(b); });
  return polys;
}

}  // namespace

std::vector<Polygon> cells_outline(const Geometry& geometry, const Grid& grid, std::span<const int> cells,
                                   const OutlineLevels& levels) {
  std::vector<std::uint8_t> in(grid.spec.size(), 0);
  for (int c : cells) in[c] = 1;
  // Pull vertices next to walls in further until every piece is a valid polygon inside the walkable
  // region (an obstacle corner may poke between two vertices).
  std::vector<Polygon> polys;
  const WalkableRegion region(geometry);
  for (double fraction : {0.5, 0.25, 0.1, 0.02}) {
    polys = outline_with(geometry, grid, in, levels, fraction);
    const bool ok = std::all_of(polys.begin(), polys.end(), [&](const Polygon& p) {
      return polygon_problem(p).empty() && region.contains(p);
    });
    if (ok) break;
  }
  return polys;
}

}  // namespace pedroute
