// Files of an assignment: iterations.csv (one row per iteration), assignment.json (settings, result
// and every iteration), and the data of the seed's Figs. 7 and 8 (two initial conditions, "(eq)"
// and "(s)", in one picture). All files are written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assign/assignment.hpp"

namespace pedroute {

struct Series;
struct PlotOptions;

// "route 1".."route n" (route index 0 = route 1 = the shortest).
std::vector<std::string> default_route_names(int n_routes);

// Columns: iteration, runs, overall_mean_s, spread_s, relative_gap, mean_global_s, last_arrival_s,
// then share_<k>, count_<k>, time_<k> for k = 1..n (route number); NaN is an empty field.
std::string iterations_csv(const AssignmentResult& result);
void write_iterations_csv(const std::filesystem::path& path, const AssignmentResult& result);

// NaN is written as null.
std::string assignment_json(const AssignmentResult& result, const std::vector<std::string>& route_names);
void write_assignment_json(const std::filesystem::path& path, const AssignmentResult& result,
                           const std::vector<std::string>& route_names);

// Fig. 7: panel 0 the overall mean travel time per iteration, panel 1 the mean per route; each
// curve once for `equal` ("(eq)", solid) and once for `shortest` ("(s)", dashed), one colour per
// route. Iterations where a route is unloaded have no point. Fig. 8: the route choice ratios.
// One assignment start's iterations and its short label in the legends ("eq", "s").
struct AssignmentCurve {
  const AssignmentResult* result = nullptr;
  std::string label;
};
// Any number of starts: the first solid, the others dashed.
std::vector<std::vector<Series>> figure7_panels(const std::vector<AssignmentCurve>& starts,
                                                const std::vector<std::string>& route_names);
std::vector<std::vector<Series>> figure7_panels(const AssignmentResult& equal, const AssignmentResult& shortest,
                                                const std::vector<std::string>& route_names);
std::vector<PlotOptions> figure7_options();
std::vector<Series> figure8_series(const std::vector<AssignmentCurve>& starts, const std::vector<std::string>& route_names);
std::vector<Series> figure8_series(const AssignmentResult& equal, const AssignmentResult& shortest,
                                   const std::vector<std::string>& route_names);
PlotOptions figure8_options();

// Renders both figures with the render module (PNG/SVG/PDF by extension).
void render_assignment_figures(const std::filesystem::path& figure7_path, const std::filesystem::path& figure8_path,
                               const AssignmentResult& equal, const AssignmentResult& shortest,
                               const std::vector<std::string>& route_names);
void render_assignment_figures(const std::filesystem::path& figure7_path, const std::filesystem::path& figure8_path,
                               const std::vector<AssignmentCurve>& starts, const std::vector<std::string>& route_names);

}  // namespace pedroute
