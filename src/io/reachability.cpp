#include "io/reachability.hpp"

#include <map>

#include <fmt/format.h>

#include "field/grid.hpp"
#include "field/reachable_cells.hpp"

namespace pedroute {

void validate_reachability(const Scenario& scenario, const std::string& file_label) {
  const Geometry& g = scenario.geometry;
  if (scenario.demand.empty()) return;
  const Grid grid = rasterise(g, scenario.grid.cell_size);
  bool any_walkable = false;
  for (std::uint8_t w : grid.walkable) any_walkable = any_walkable || w != 0;
  if (!any_walkable)
    throw ScenarioError(file_label, "/grid/cell_size",
                        fmt::format("no grid cell of {} m has its centre in the walkable area", grid.spec.h));

  // One reachability mask per target area, shared by all legs that end there. Only finiteness of the
  // distance matters, so a flood fill stands in for Fast Marching (same cells, reachable_cells.hpp).
  std::map<std::string, std::vector<std::uint8_t>> maps;
  auto reachable_from = [&](const std::string& name) -> const std::vector<std::uint8_t>& {
    auto it = maps.find(name);
    if (it != maps.end()) return it->second;
    return maps.emplace(name, reachable_cells(grid, cells_in(grid, g.find_area(name)->polygon))).first->second;
  };

  for (std::size_t i = 0; i < scenario.demand.size(); ++i) {
    const DemandGroup& d = scenario.demand[i];
    // Each route is a chain of legs origin → areas[0] → ... → destination; without routes the
    // chain is origin → destination. pointers[k] is where stop k was named in the file.
    std::vector<std::vector<std::string>> chains, chain_ptrs;
    if (d.routes.empty()) {
      chains.push_back({d.origin, d.destination});
      chain_ptrs.push_back({"", fmt::format("/demand/{}/destination", i)});
    }
    for (std::size_t r = 0; r < d.routes.size(); ++r) {
      chains.push_back({d.origin});
      chain_ptrs.push_back({""});
      for (std::size_t k = 0; k < d.routes[r].areas.size(); ++k) {
        chains.back().push_back(d.routes[r].areas[k]);
        chain_ptrs.back().push_back(fmt::format("/demand/{}/routes/{}/areas/{}", i, r, k));
      }
    }
    for (std::size_t c = 0; c < chains.size(); ++c) {
      for (std::size_t k = 1; k < chains[c].size(); ++k) {
        const std::string& from = chains[c][k - 1];
        const std::string& to = chains[c][k];
        const std::vector<std::uint8_t>& reached = reachable_from(to);
        for (int cell : cells_in(grid, g.find_area(from)->polygon)) {
          if (reached[cell]) continue;
          const Vec2 p = grid.spec.centre(cell);
          throw ScenarioError(file_label, chain_ptrs[c][k],
                              fmt::format("area '{}' cannot be reached from area '{}' (e.g. from ({:.2f}, {:.2f})) "
                                          "on the {} m grid",
                                          to, from, p.x, p.y, grid.spec.h));
        }
      }
    }
  }
}

}  // namespace pedroute
