// verify: the figures of the verification report, built on render/ — a plan view of a test's
// layout with the pedestrians' paths, and a measured curve against its criterion band.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/figures.hpp"
#include "sim/simulation.hpp"

namespace pedroute::verify {

// Plan of `geometry` (walkable, obstacles, areas) with every recorded path, coloured by demand
// group (group[id]); at most `max_paths` paths are drawn (evenly chosen) so large crowds stay legible.
void render_paths(const std::filesystem::path& path, const Geometry& geometry,
                  const std::vector<std::vector<Vec2>>& paths, const std::vector<int>& group, const std::string& title,
                  std::size_t max_paths = 400);

// Group of every pedestrian of a run, by id.
std::vector<int> groups_of(const RunResult& run);

// A horizontal band [lo, hi] over [x0, x1] as two dashed series, for plots against a criterion.
std::vector<Series> band(const std::string& label, double x0, double x1, double lo, double hi, int colour_index);

// The UO corridor experiment's speed band against density (corridor_band.hpp): median, then the
// 10 % and 90 % lines dashed (one legend entry for both).
std::vector<Series> corridor_experiment_series(int colour_index);

}  // namespace pedroute::verify
