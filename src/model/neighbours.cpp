#include "model/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedroute {

NeighbourGrid::NeighbourGrid(Box box, double cell_m) : h_(cell_m), inv_h_(1.0 / cell_m) {
  x0_ = box.min.x, y0_ = box.min.y;
  nx_ = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x) * inv_h_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y) * inv_h_)));
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

int NeighbourGrid::cell_of(Vec2 p, int& ci, int& cj) const {
  ci = std::clamp(static_cast<int>((p.x - x0_) * inv_h_), 0, nx_ - 1);
  cj = std::clamp(static_cast<int>((p.y - y0_) * inv_h_), 0, ny_ - 1);
  return cj * nx_ + ci;
}

void NeighbourGrid::build(std::span<const Vec2> position) {
  pos_in_ = position;
  const int n = static_cast<int>(position.size());
  agent_cell_.resize(n);
  order_.resize(n);
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (int a = 0; a < n; ++a) {
    int ci, cj;
    agent_cell_[a] = cell_of(position[a], ci, cj);
    ++cell_start_[agent_cell_[a] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  // Stable counting sort: within a cell agents stay in index order (deterministic).
  std::vector<int>& fill = agent_cell_;  // reuse: becomes the write cursor per agent
  for (int a = 0; a < n; ++a) {
    const int slot = cell_start_[fill[a]]++;
    order_[slot] = a;
    sorted_x_[slot] = position[a].x;
    sorted_y_[slot] = position[a].y;
  }
  // cell_start_ now holds ends; shift back to starts.
  for (std::size_t c = cell_start_.size() - 1; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}


namespace {

// The k best candidates so far, sorted by (squared distance, index). `worst` is the cut-off a
// candidate must beat: the search radius² until the list is full, then the k-th distance².
struct KBest {
  KBest(Neighbour* out_, int k_, double cut2) : out(out_), k(k_), count(0), worst(cut2) {}
  Neighbour* out;
  int k;
  int count;
  double worst;
  // Candidates that passed the cut-off test, not yet offered (the buffer is deliberately left
  // uninitialised: it is written before it is read).
  static constexpr int kChunk = 32;
  int nh = 0;
  int hit[2 * kChunk];
  double hit_d2[2 * kChunk];

  // Offers agents [s, e) of the cell order (a run of adjacent cells of one row). Two passes: the
  // distances with a branch-free compaction of those within the cut-off into a buffer, and (in
  // flush(), once the buffer is half full and at the end) insertion of the survivors. Same result
  // as testing each in turn (the cut-off only shrinks and offer() tests again), but the
  // unpredictable accept/reject branch is gone from the inner loop.
  void scan(const double* xs, const double* ys, const int* order, int s, int e, Vec2 p, int self) {
    while (s < e) {
      if (nh > kChunk) flush(order, self);
      const int m = std::min(e - s, kChunk);
      for (int t = 0; t < m; ++t) {
        const double dx = xs[s + t] - p.x, dy = ys[s + t] - p.y;
        const double d2 = dx * dx + dy * dy;
        hit[nh] = s + t, hit_d2[nh] = d2;
        nh += d2 <= worst;
      }
      s += m;
    }
  }
  void flush(const int* order, int self) {
    if (count == 0) {
      select_by_rank(order, self);
    } else {
      for (int h = 0; h < nh; ++h) offer(order[hit[h]], hit_d2[h], self);
    }
    nh = 0;
  }
  // Into an empty list (the usual case: one flush per query): each candidate's place is its rank,
  // the number of candidates before it in (distance², index) order, and it is stored there if that
  // is < k. All compares and no data-dependent branch, where insertion one by one mispredicted
  // its loop exit about once per candidate. Keys are distinct (indices are), so the ranks are a
  // permutation and the result is the same list offer() builds. Self gets distance² = ∞: it ranks
  // last and, if that is < k, lands beyond `count`.
  void select_by_rank(const int* order, int self) {
    int id[2 * kChunk];
    int present_self = 0;
    for (int h = 0; h < nh; ++h) {
      id[h] = order[hit[h]];
      present_self += id[h] == self;
      hit_d2[h] = id[h] == self ? std::numeric_limits<double>::infinity() : hit_d2[h];
    }
    Neighbour sink;
    for (int h = 0; h < nh; ++h) {
      const double d = hit_d2[h];
      const int a = id[h];
      int rank = 0;
      for (int g = 0; g < nh; ++g) rank += (hit_d2[g] < d) | ((hit_d2[g] == d) & (id[g] < a));
      Neighbour* dst = rank < k ? out + rank : &sink;
      *dst = {a, d};
    }
    count = std::min(nh - present_self, k);
    if (count == k) worst = out[k - 1].dist2;
  }
  void offer(int a, double d2, int self) {
    if (d2 > worst || a == self) return;
    // Insertion into the sorted list, ties by index (deterministic).
    if (count == k) {
      if (d2 == worst && a > out[k - 1].index) return;
    } else {
      ++count;
    }
    int pos = count - 1;
    while (pos > 0 && (out[pos - 1].dist2 > d2 || (out[pos - 1].dist2 == d2 && out[pos - 1].index > a))) {
      out[pos] = out[pos - 1];
      --pos;
    }
    out[pos] = {a, d2};
    if (count == k) worst = out[k - 1].dist2;
  }
};

}  // namespace

int NeighbourGrid::nearest_within(int self, int k, double cut, Neighbour* out) const {
  if (k <= 0) return 0;
  const Vec2 p = pos_in_[self];
  // Every agent within `cut` lies in this block of cells (one contiguous run of the cell order
  // per row); anything outside it is farther than cut in x or in y. The block is widened by 1 nm
  // so that rounding in the cell arithmetic cannot drop an agent at exactly the cut.
  const double reach = cut + 1e-9;
  // Clamped before the conversion, so that any cut (up to 1e300) stays a defined int.
  auto cell = [](double c, int n) { return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1))); };
  const int ilo = cell((p.x - reach - x0_) * inv_h_, nx_), ihi = cell((p.x + reach - x0_) * inv_h_, nx_);
  const int jlo = cell((p.y - reach - y0_) * inv_h_, ny_), jhi = cell((p.y + reach - y0_) * inv_h_, ny_);
  KBest best(out, k, cut * cut);
  const double* xs = sorted_x_.data();
  const double* ys = sorted_y_.data();
  const int* order = order_.data();
  const int* start = cell_start_.data();
  for (int j = jlo; j <= jhi; ++j) {
    const int row = j * nx_;
    best.scan(xs, ys, order, start[row + ilo], start[row + ihi + 1], p, self);
  }
  best.flush(order, self);
  return best.count;
}

int NeighbourGrid::nearest(int self, int k, double radius, Neighbour* out) const {
  if (k <= 0) return 0;
  const Vec2 p = pos_in_[self];
  int ci, cj;
  cell_of(p, ci, cj);
  const double r2 = radius * radius;
  KBest best(out, k, r2);
  const double* xs = sorted_x_.data();
  const double* ys = sorted_y_.data();
  const int* order = order_.data();
  auto scan = [&](int s, int e) { best.scan(xs, ys, order, s, e, p, self); };
  // Rings past the grid's larger side hold no cell: the bound keeps a huge radius a defined int.
  const int max_ring = static_cast<int>(std::min(std::ceil(radius * inv_h_), static_cast<double>(std::max(nx_, ny_)))) + 1;
  for (int ring = 0; ring <= max_ring; ++ring) {
    const int j0 = cj - ring, j1 = cj + ring;
    const int ilo = std::max(0, ci - ring), ihi = std::min(nx_ - 1, ci + ring);
    for (int j = std::max(0, j0); j <= std::min(ny_ - 1, j1); ++j) {
      const int row = j * nx_;
      if (j == j0 || j == j1) {
        // Edge rows of the ring: the whole run of cells is contiguous in cell order.
        scan(cell_start_[row + ilo], cell_start_[row + ihi + 1]);
      } else {
        // Interior rows: only the ring's two end cells are new.
        if (ci - ring >= 0) scan(cell_start_[row + ci - ring], cell_start_[row + ci - ring + 1]);
        if (ci + ring < nx_) scan(cell_start_[row + ci + ring], cell_start_[row + ci + ring + 1]);
      }
    }
    // Every agent not yet seen lies outside the (2·ring+1)² block, so at least `margin` away.
    const double margin = std::min(std::min(p.x - (x0_ + (ci - ring) * h_), x0_ + (ci + ring + 1) * h_ - p.x),
                                   std::min(p.y - (y0_ + (cj - ring) * h_), y0_ + (cj + ring + 1) * h_ - p.y));
    best.flush(order, self);
    if (margin >= radius) break;
    if (best.count == k && best.worst <= margin * margin) break;
  }
  return best.count;
}

}  // namespace pedroute
