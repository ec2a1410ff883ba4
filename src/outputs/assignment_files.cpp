#include "outputs/assignment_files.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/csv.hpp"
#include "common/files.hpp"
#include "outputs/json_numbers.hpp"
#include "render/figures.hpp"

namespace pedroute {

namespace {

int route_count(const AssignmentResult& result) {
  return result.iterations.empty() ? static_cast<int>(result.final_shares.size())
                                   : static_cast<int>(result.iterations.front().shares.size());
}

// One curve per route over iterations, skipping iterations where the value is unknown.
Series per_route(const AssignmentResult& result, int route, bool time, const std::string& label, bool dashed) {
  Series s;
  s.label = label;
  s.dashed = dashed;
  s.colour_index = route;
  for (const IterationRecord& it : result.iterations) {
    const double y = time ? it.mean_travel_time_s[route] : it.shares[route];
    if (!std::isfinite(y)) continue;
    s.x.push_back(it.iteration);
    s.y.push_back(y);
  }
  return s;
}

}  // namespace

std::vector<std::string> default_route_names(int n_routes) {
  std::vector<std::string> names;
  for (int r = 0; r < n_routes; ++r) names.push_back("route " + std::to_string(r + 1));
  return names;
}

std::string iterations_csv(const AssignmentResult& result) {
  const int n = route_count(result);
  std::string out =
      "iteration,runs,overall_mean_s,spread_s,relative_gap,significant_gap,noise_floor,mean_global_s,last_arrival_s";
  for (int r = 1; r <= n; ++r) out += fmt::format(",share_{0},count_{0},time_{0}", r);
  out += '\n';
  for (const IterationRecord& it : result.iterations) {
    out += fmt::format("{},{},{},{},{},{},{},{},{}", it.iteration, it.runs, csv_number(it.overall_mean_s),
                       csv_number(it.spread_s), csv_number(it.relative_gap), csv_number(it.significant_gap),
                       csv_number(it.noise_floor), csv_number(it.mean_global_s), csv_number(it.last_arrival_s));
    for (int r = 0; r < n; ++r)
      out += fmt::format(",{},{},{}", csv_number(it.shares[r]), it.counts[r], csv_number(it.mean_travel_time_s[r]));
    out += '\n';
  }
  return out;
}

void write_iterations_csv(const std::filesystem::path& path, const AssignmentResult& result) {
  write_file_atomically(path, iterations_csv(result));
}

std::string assignment_json(const AssignmentResult& result, const std::vector<std::string>& route_names) {
  nlohmann::json j;
  j["method"] = method_name(result.method);
  j["init"] = result.init;
  j["total_pedestrians"] = result.total_pedestrians;
  j["replications"] = result.replications;
  j["routes"] = route_names;
  j["converged"] = result.converged;
  j["stop_reason"] = result.stop_reason;
  j["iterations_run"] = result.iterations.size();
  j["runs"] = result.iterations.empty() ? 0 : result.iterations.back().runs;
  j["final_shares"] = numbers(result.final_shares);
  j["final_counts"] = result.final_counts;
  nlohmann::json its = nlohmann::json::array();
  for (const IterationRecord& it : result.iterations) {
    its.push_back({{"iteration", it.iteration},
                   {"runs", it.runs},
                   {"shares", numbers(it.shares)},
                   {"counts", it.counts},
                   {"mean_travel_time_s", numbers(it.mean_travel_time_s)},
                   {"arrived", it.arrived},
                   {"overall_mean_s", number_or_null(it.overall_mean_s)},
                   {"spread_s", number_or_null(it.spread_s)},
                   {"relative_gap", number_or_null(it.relative_gap)},
                   {"significant_gap", number_or_null(it.significant_gap)},
                   {"noise_floor", number_or_null(it.noise_floor)},
                   {"standard_error_s", numbers(it.standard_error_s)},
                   {"mean_global_s", number_or_null(it.mean_global_s)},
                   {"last_arrival_s", number_or_null(it.last_arrival_s)}});
  }
  j["iterations"] = std::move(its);
  return j.dump(2) + "\n";
}

void write_assignment_json(const std::filesystem::path& path, const AssignmentResult& result,
                           const std::vector<std::string>& route_names) {
  write_file_atomically(path, assignment_json(result, route_names));
}

std::vector<std::vector<Series>> figure7_panels(const std::vector<AssignmentCurve>& starts,
                                                const std::vector<std::string>& route_names) {
  std::vector<Series> overall;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    Series s;
    s.label = "all routes (" + starts[k].label + ")";
    s.dashed = k > 0;
    s.colour_index = 0;
    for (const IterationRecord& it : starts[k].result->iterations) {
      if (!std::isfinite(it.overall_mean_s)) continue;
      s.x.push_back(it.iteration);
      s.y.push_back(it.overall_mean_s);
    }
    overall.push_back(std::move(s));
  }
  std::vector<Series> routes;
  for (int r = 0; r < static_cast<int>(route_names.size()); ++r)
    for (std::size_t k = 0; k < starts.size(); ++k)
      routes.push_back(per_route(*starts[k].result, r, true, route_names[r] + " (" + starts[k].label + ")", k > 0));
  return {std::move(overall), std::move(routes)};
}

std::vector<std::vector<Series>> figure7_panels(const AssignmentResult& equal, const AssignmentResult& shortest,
                                                const std::vector<std::string>& route_names) {
  return figure7_panels({{&equal, "eq"}, {&shortest, "s"}}, route_names);
}

std::vector<PlotOptions> figure7_options() {
  PlotOptions left, right;
  left.title = "Overall mean travel time";
  right.title = "Mean travel time per route";
  for (PlotOptions* o : {&left, &right}) {
    o->x_label = "iteration";
    o->y_label = "mean travel time [s]";
    o->width_px = 700;
  }
  return {left, right};
}

std::vector<Series> figure8_series(const std::vector<AssignmentCurve>& starts, const std::vector<std::string>& route_names) {
  std::vector<Series> series;
  for (int r = 0; r < static_cast<int>(route_names.size()); ++r)
    for (std::size_t k = 0; k < starts.size(); ++k)
      series.push_back(per_route(*starts[k].result, r, false, route_names[r] + " (" + starts[k].label + ")", k > 0));
  return series;
}

std::vector<Series> figure8_series(const AssignmentResult& equal, const AssignmentResult& shortest,
                                   const std::vector<std::string>& route_names) {
  return figure8_series({{&equal, "eq"}, {&shortest, "s"}}, route_names);
}

PlotOptions figure8_options() {
  PlotOptions o;
  o.title = "Route choice ratios";
  o.x_label = "iteration";
  o.y_label = "share of pedestrians";
  o.y_from_zero = true;
  return o;
}

}  // namespace pedroute
