#include "field/reachable_cells.hpp"

namespace pedroute {

std::vector<std::uint8_t> reachable_cells(const Grid& grid, std::span<const int> sources) {
  const GridSpec& s = grid.spec;
  const int n = s.size();
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(n), 0);
  // Breadth first by layers: memory is two fronts, not a queue of every cell.
  std::vector<int> front, next;
  for (int c : sources)
    if (c >= 0 && c < n && grid.walkable[c] && !reached[c]) reached[c] = 1, front.push_back(c);
  auto visit = [&](int c) {
    if (grid.walkable[c] && !reached[c]) reached[c] = 1, next.push_back(c);
  };
  while (!front.empty()) {
    for (int c : front) {
      const int i = c % s.nx;
      if (i > 0) visit(c - 1);
      if (i + 1 < s.nx) visit(c + 1);
      if (c >= s.nx) visit(c - s.nx);
      if (c + s.nx < n) visit(c + s.nx);
    }
    front.swap(next);
    next.clear();
  }
  return reached;
}

}  // namespace pedroute
