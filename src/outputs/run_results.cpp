#include "outputs/run_results.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/csv.hpp"
#include "common/files.hpp"
#include "common/statistics.hpp"

namespace pedroute {
namespace {

using Json = nlohmann::ordered_json;  // keep keys in the documented order

Json json_number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

std::string type_name(const SimulationInput& scenario, int type) {
  if (type >= 0 && type < static_cast<int>(scenario.model.types.size())) return scenario.model.types[type].name;
  return fmt::format("type {}", type);
}

// Key of a route in summary.json: its name, prefixed by the group's when there are several groups
// (route names repeat across groups, e.g. "route 1").
std::string route_key(const SimulationInput& scenario, int group, int route) {
  const std::string name = route_name(scenario, group, route);
  return scenario.demand.size() > 1 ? group_name(scenario, group) + ": " + name : name;
}

Json stats_json(const RunResult& result, int group, int route) {
  const TimeStats global = travel_time_stats(result, false, group, route);
  const TimeStats measured = travel_time_stats(result, true, group, route);
  int created = 0;
  double last_arrival = NAN;
  for (const PedestrianRecord& p : result.pedestrians) {
    if (!selected(p, group, route)) continue;
    ++created;
    if (!std::isnan(p.arrival_s)) last_arrival = std::isnan(last_arrival) ? p.arrival_s : std::max(last_arrival, p.arrival_s);
  }
  Json j;
  j["created"] = created;
  j["arrived"] = global.count;
  j["mean_travel_time_s"] = json_number(global.mean);
  j["sd_travel_time_s"] = json_number(global.sd);
  j["max_travel_time_s"] = json_number(global.max);
  j["last_arrival_s"] = json_number(last_arrival);
  j["measured"] = measured.count;
  j["mean_measured_travel_time_s"] = json_number(measured.mean);
  j["sd_measured_travel_time_s"] = json_number(measured.sd);
  j["max_measured_travel_time_s"] = json_number(measured.max);
  return j;
}

}  // namespace

std::string group_name(const SimulationInput& scenario, int group) {
  if (group >= 0 && group < static_cast<int>(scenario.demand.size()) && !scenario.demand[group].name.empty())
    return scenario.demand[group].name;
  return fmt::format("group {}", group + 1);
}

std::string route_name(const SimulationInput& scenario, int group, int route) {
  if (route < 0) return "direct";
  if (group >= 0 && group < static_cast<int>(scenario.demand.size())) {
    const auto& routes = scenario.demand[group].routes;
    if (route < static_cast<int>(routes.size()) && !routes[route].name.empty()) return routes[route].name;
  }
  return fmt::format("route {}", route + 1);
}

std::string density_file_name(double time_s) { return fmt::format("density_{}s.csv", time_s); }

void write_pedestrians_csv(const std::filesystem::path& file, const World& world, const RunResult& result) {
  const SimulationInput& scenario = world.input;
  std::string out =
      "id,group,group_name,type,v0,radius,route,route_index,created_s,measurement_entry_s,arrival_s,"
      "travel_time_s,measured_travel_time_s,premovement_s,scheduled_s,entry_delay_s,exit\n";
  auto it = std::back_inserter(out);
  for (const PedestrianRecord& p : result.pedestrians) {
    fmt::format_to(it, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", p.id, p.group,
                   csv_field(group_name(scenario, p.group)), csv_field(type_name(scenario, p.type)),
                   csv_number(p.v0), csv_number(p.radius), csv_field(route_name(scenario, p.group, p.route)),
                   p.route, csv_number(p.created_s), csv_number(p.measurement_entry_s), csv_number(p.arrival_s),
                   csv_number(p.arrival_s - p.created_s), csv_number(p.arrival_s - p.measurement_entry_s),
                   csv_number(p.premovement_s), csv_number(p.scheduled_s), csv_number(p.created_s - p.scheduled_s),
                   p.exit >= 0 ? csv_field(scenario.geometry.areas[p.exit].name) : std::string());
  }
  write_file_atomically(file, out);
}

void write_summary_json(const std::filesystem::path& file, const World& world, const RunResult& result,
                        std::uint64_t seed) {
  const SimulationInput& scenario = world.input;
  Json j;
  j["scenario"] = scenario.name;
  j["seed"] = seed;
  j["created"] = static_cast<int>(result.pedestrians.size());
  const int arrived = travel_time_stats(result, false).count;
  j["arrived"] = arrived;
  j["present_at_end"] = result.present_at_end;
  j["timed_out"] = result.timed_out;
  j["end_time_s"] = result.end_time_s;
  const Json overall = stats_json(result, -1, -2);
  for (const auto& [key, value] : overall.items())
    if (key != "created" && key != "arrived") j[key] = value;

  // Every declared route of every group, plus "direct" where pedestrians walked without one.
  Json routes = Json::object();
  for (int g = 0; g < static_cast<int>(scenario.demand.size()); ++g) {
    const int declared = static_cast<int>(scenario.demand[g].routes.size());
    bool has_direct = declared == 0;
    for (const PedestrianRecord& p : result.pedestrians) has_direct |= (p.group == g && p.route == -1);
    for (int r = has_direct ? -1 : 0; r < declared; ++r) {
      Json entry;
      entry["group"] = g;
      entry["group_name"] = group_name(scenario, g);
      entry["route_index"] = r;
      entry["name"] = route_name(scenario, g, r);
      const Json stats = stats_json(result, g, r);
      for (const auto& [key, value] : stats.items()) entry[key] = value;
      routes[route_key(scenario, g, r)] = entry;
    }
  }
  j["routes"] = routes;

  // Every destination area a group can leave by: who left there and when.
  Json exits = Json::object();
  for (int area : destination_areas(world)) {
    std::vector<double> times;
    double first = NAN, last = NAN;
    for (const PedestrianRecord& p : result.pedestrians)
      if (p.exit == area) {
        times.push_back(p.arrival_s - p.created_s);
        first = std::isnan(first) ? p.arrival_s : std::min(first, p.arrival_s);
        last = std::isnan(last) ? p.arrival_s : std::max(last, p.arrival_s);
      }
    const SampleStats m = sample_stats(times);
    exits[scenario.geometry.areas[area].name] =
        Json{{"arrived", static_cast<int>(times.size())},
             {"share", json_number(static_cast<double>(times.size()) / std::max(1, arrived))},
             {"mean_travel_time_s", json_number(m.mean)}, {"first_arrival_s", json_number(first)},
             {"last_arrival_s", json_number(last)}};
  }
  j["exits"] = exits;

  // Pedestrians that entered later than their demand made them due (the origin was full).
  std::vector<double> delays;
  for (const PedestrianRecord& p : result.pedestrians) delays.push_back(p.created_s - p.scheduled_s);
  const auto delayed = std::count_if(delays.begin(), delays.end(), [](double d) { return d > 1e-9; });
  const SampleStats d = sample_stats(delays);
  j["entry_delay"] = Json{{"delayed", static_cast<int>(delayed)}, {"mean_s", json_number(d.mean)}, {"max_s", json_number(d.max)}};

  Json lines = Json::object();
  for (const LineCounts& line : result.lines)
    lines[line.name] = Json{{"forward", line.forward}, {"backward", line.backward},
                            {"total", line.forward + line.backward}};
  j["lines"] = lines;

  Json maps = Json::array();
  for (const DensityMap& map : result.density_maps)
    maps.push_back(Json{{"time_s", map.time_s}, {"window_s", map.window_s}, {"file", density_file_name(map.time_s)}});
  j["density_maps"] = maps;

  write_file_atomically(file, j.dump(2) + "\n");
}

void write_lines_csv(const std::filesystem::path& file, const RunResult& result, double bin_s) {
  if (!(bin_s > 0.0)) throw std::invalid_argument("lines.csv: bin width must be > 0");
  double last = result.end_time_s;
  for (const LineCounts& line : result.lines)
    for (const LineCrossing& c : line.crossings) last = std::max(last, c.time_s);
  const long bins = std::max(0L, static_cast<long>(std::ceil(last / bin_s - 1e-9)));

  std::string out = "line,time_s,forward,backward,total\n";
  auto it = std::back_inserter(out);
  for (const LineCounts& line : result.lines) {
    std::vector<double> forward, backward;
    for (const LineCrossing& c : line.crossings) (c.direction > 0 ? forward : backward).push_back(c.time_s);
    std::sort(forward.begin(), forward.end());
    std::sort(backward.begin(), backward.end());
    const std::string name = csv_field(line.name);
    std::size_t f = 0, b = 0;
    for (long k = 0; k <= bins; ++k) {
      const double t = static_cast<double>(k) * bin_s;
      while (f < forward.size() && forward[f] <= t + 1e-9) ++f;
      while (b < backward.size() && backward[b] <= t + 1e-9) ++b;
      fmt::format_to(it, "{},{},{},{},{}\n", name, t, f, b, f + b);
    }
  }
  write_file_atomically(file, out);
}

std::vector<int> destination_areas(const World& world) {
  std::vector<int> areas;
  for (const DemandGroup& d : world.input.demand)
    for (const std::string& name : d.destinations)
      if (const int a = world.area_index(name); a >= 0 && std::find(areas.begin(), areas.end(), a) == areas.end())
        areas.push_back(a);
  return areas;
}

void write_exits_csv(const std::filesystem::path& file, const World& world, const RunResult& result, double bin_s) {
  if (!(bin_s > 0.0)) throw std::invalid_argument("exits.csv: bin width must be > 0");
  const long bins = std::max(0L, static_cast<long>(std::ceil(result.end_time_s / bin_s - 1e-9)));
  std::string out = "exit,time_s,arrived,cumulative\n";
  auto it = std::back_inserter(out);
  for (int area : destination_areas(world)) {
    std::vector<double> times;
    for (const PedestrianRecord& p : result.pedestrians)
      if (p.exit == area) times.push_back(p.arrival_s);
    std::sort(times.begin(), times.end());
    const std::string name = csv_field(world.input.geometry.areas[area].name);
    std::size_t n = 0;
    for (long k = 0; k <= bins; ++k) {
      const double t = static_cast<double>(k) * bin_s;
      const std::size_t before = n;
      while (n < times.size() && times[n] <= t + 1e-9) ++n;
      fmt::format_to(it, "{},{},{},{}\n", name, t, n - before, n);
    }
  }
  write_file_atomically(file, out);
}

void write_density_csv(const std::filesystem::path& file, const DensityMap& map) {
  const GridSpec& g = map.lattice;
  if (map.density.size() != static_cast<std::size_t>(g.size()))
    throw std::invalid_argument(fmt::format("density map at {} s: {} values for a {}x{} lattice", map.time_s,
                                            map.density.size(), g.nx, g.ny));
  std::string out = "x,y,density\n";
  auto it = std::back_inserter(out);
  for (int idx = 0; idx < g.size(); ++idx) {
    if (std::isnan(map.density[idx])) continue;  // outside the walkable area
    const Vec2 c = g.centre(idx);
    fmt::format_to(it, "{},{},{}\n", c.x, c.y, map.density[idx]);
  }
  write_file_atomically(file, out);
}

void write_run_outputs(const std::filesystem::path& dir, const World& world, const RunResult& result,
                       std::uint64_t seed) {
  create_output_directory(dir);
  write_pedestrians_csv(dir / "pedestrians.csv", world, result);
  write_lines_csv(dir / "lines.csv", result);
  write_exits_csv(dir / "exits.csv", world, result);
  for (const DensityMap& map : result.density_maps) write_density_csv(dir / density_file_name(map.time_s), map);
  write_summary_json(dir / "summary.json", world, result, seed);  // last: its presence marks a complete set
}

}  // namespace pedroute
