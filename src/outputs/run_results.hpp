// Result files of one run (documented in docs/outputs.md): pedestrians.csv (one row per pedestrian),
// summary.json (counts and travel-time statistics, global, per route and per counting line),
// lines.csv (cumulative counting-line crossings in 1 s bins), exits.csv (arrivals per destination area
// in 1 s bins) and density_<t>s.csv per density map.
// Statistics are computed here from the per-pedestrian records. Every file is written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "sim/travel_times.hpp"

namespace pedroute {

// Name used for a route in the outputs: the scenario's name, "route <k+1>" if it has none,
// "direct" for route −1 (straight to the destination).
std::string route_name(const SimulationInput& input, int group, int route);
// Name of a demand group in the outputs: the scenario's name, "group <k+1>" if it has none.
std::string group_name(const SimulationInput& input, int group);

// File name of a density map for time t: "density_60s.csv", "density_62.5s.csv".
std::string density_file_name(double time_s);

void write_pedestrians_csv(const std::filesystem::path& file, const World& world, const RunResult& result);
void write_summary_json(const std::filesystem::path& file, const World& world, const RunResult& result,
                        std::uint64_t seed);
// Per line and bin end t = 0, bin_s, 2·bin_s, ...: crossings with time ≤ t in each direction.
void write_lines_csv(const std::filesystem::path& file, const RunResult& result, double bin_s = 1.0);
// The destination areas of every group, in the order the groups name them (each once).
std::vector<int> destination_areas(const World& world);
// Per destination area and bin end t = 0, bin_s, ...: arrivals there in (t − bin_s, t] and up to t
// (the discharge curve of each exit).
void write_exits_csv(const std::filesystem::path& file, const World& world, const RunResult& result, double bin_s = 1.0);
void write_density_csv(const std::filesystem::path& file, const DensityMap& map);

// All of the above into `dir` (created if needed).
void write_run_outputs(const std::filesystem::path& dir, const World& world, const RunResult& result,
                       std::uint64_t seed);

}  // namespace pedroute
