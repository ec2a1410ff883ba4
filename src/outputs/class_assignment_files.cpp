#include "outputs/class_assignment_files.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/csv.hpp"
#include "common/files.hpp"
#include "outputs/json_numbers.hpp"
#include "outputs/assignment_files.hpp"
#include "render/figures.hpp"

namespace pedroute {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Curve of log₁₀ gap over iterations; `gap_of` picks the value of one iteration.
template <class GapOf>
Series gap_curve(const ClassAssignmentResult& result, const std::string& label, bool dashed, int colour, GapOf gap_of) {
  Series s;
  s.label = label;
  s.dashed = dashed;
  s.colour_index = colour;
  for (const ClassIterationRecord& it : result.iterations) {
    const double g = gap_of(it);
    if (!(std::isfinite(g) && g > 0.0)) continue;
    s.x.push_back(it.iteration);
    s.y.push_back(std::log10(g));
  }
  return s;
}

}  // namespace

std::string class_window(const ClassLabel& l) {
  return std::isfinite(l.start_s) ? fmt::format("{} [{:g}, {:g}) s", l.group, l.start_s, l.end_s) : l.group;
}

std::vector<ClassLabel> class_labels(const AssignmentClasses& classes, const std::vector<DemandGroup>& demand) {
  std::vector<ClassLabel> labels;
  for (std::size_t c = 0; c < classes.list.size(); ++c) {
    const AssignmentClass& k = classes.list[c];
    const DemandGroup& d = demand.at(static_cast<std::size_t>(k.group));
    ClassLabel l;
    l.key = "c" + std::to_string(c + 1);
    l.group = d.name;
    const bool sliced = classes.slice_s > 0.0;
    l.start_s = sliced ? k.first_slice * classes.slice_s : kNaN;
    l.end_s = sliced ? (k.last_slice + 1) * classes.slice_s : kNaN;
    for (std::size_t r = 0; r < d.routes.size(); ++r)
      l.route_names.push_back(d.routes[r].name.empty() ? "route " + std::to_string(r + 1) : d.routes[r].name);
    labels.push_back(std::move(l));
  }
  return labels;
}

std::string class_gaps_csv(const ClassAssignmentResult& result, const std::vector<ClassLabel>& labels) {
  std::string out = "iteration,runs,relative_gap,significant_gap,noise_floor,overall_mean_s,mean_global_s,last_arrival_s";
  for (std::size_t g = 0; g < result.groups.size(); ++g) out += fmt::format(",gap_g{}", g + 1);
  for (const ClassLabel& l : labels) out += fmt::format(",gap_{}", l.key);
  for (const ClassLabel& l : labels) out += fmt::format(",significant_gap_{0},noise_floor_{0}", l.key);
  out += '\n';
  for (const ClassIterationRecord& it : result.iterations) {
    out += fmt::format("{},{},{},{},{},{},{},{}", it.iteration, it.runs, csv_number(it.relative_gap),
                       csv_number(it.significant_gap), csv_number(it.noise_floor), csv_number(it.overall_mean_s),
                       csv_number(it.mean_global_s), csv_number(it.last_arrival_s));
    for (double g : it.group_gap) out += fmt::format(",{}", csv_number(g));
    for (const IterationRecord& c : it.classes) out += fmt::format(",{}", csv_number(c.relative_gap));
    for (const IterationRecord& c : it.classes)
      out += fmt::format(",{},{}", csv_number(c.significant_gap), csv_number(c.noise_floor));
    out += '\n';
  }
  return out;
}

std::string classes_json(const ClassAssignmentResult& result, const AssignmentClasses& classes,
                         const std::vector<ClassLabel>& labels, const std::vector<DemandGroup>& demand) {
  nlohmann::json j;
  j["method"] = method_name(result.method);
  j["init"] = result.init;
  j["replications"] = result.replications;
  j["slice_s"] = classes.slice_s;
  j["converged"] = result.converged;
  j["stop_reason"] = result.stop_reason;
  j["iterations_run"] = result.iterations.size();
  j["runs"] = result.iterations.empty() ? 0 : result.iterations.back().runs;
  nlohmann::json groups = nlohmann::json::array();
  for (int g : result.groups) {
    nlohmann::json keys = nlohmann::json::array();
    for (std::size_t c = 0; c < classes.list.size(); ++c)
      if (classes.list[c].group == g) keys.push_back(labels[c].key);
    groups.push_back({{"name", demand.at(static_cast<std::size_t>(g)).name}, {"index", g}, {"classes", keys}});
  }
  j["groups"] = std::move(groups);
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t c = 0; c < classes.list.size(); ++c) {
    const AssignmentClass& k = classes.list[c];
    list.push_back({{"key", labels[c].key},
                    {"group", labels[c].group},
                    {"group_index", k.group},
                    {"slices", {k.first_slice, k.last_slice}},
                    {"start_s", number_or_null(labels[c].start_s)},
                    {"end_s", number_or_null(labels[c].end_s)},
                    {"pedestrians", k.pedestrians},
                    {"routes", labels[c].route_names},
                    {"final_shares", numbers(result.final_shares[c])},
                    {"final_counts", result.final_counts[c]}});
  }
  j["classes"] = std::move(list);
  nlohmann::json its = nlohmann::json::array();
  for (const ClassIterationRecord& it : result.iterations) {
    std::vector<double> class_gap, class_significant, class_noise;
    for (const IterationRecord& c : it.classes) {
      class_gap.push_back(c.relative_gap);
      class_significant.push_back(c.significant_gap);
      class_noise.push_back(c.noise_floor);
    }
    its.push_back({{"iteration", it.iteration},
                   {"runs", it.runs},
                   {"relative_gap", number_or_null(it.relative_gap)},
                   {"significant_gap", number_or_null(it.significant_gap)},
                   {"noise_floor", number_or_null(it.noise_floor)},
                   {"group_gap", numbers(it.group_gap)},
                   {"class_gap", numbers(class_gap)},
                   {"class_significant_gap", numbers(class_significant)},
                   {"class_noise_floor", numbers(class_noise)},
                   {"overall_mean_s", number_or_null(it.overall_mean_s)},
                   {"mean_global_s", number_or_null(it.mean_global_s)},
                   {"last_arrival_s", number_or_null(it.last_arrival_s)}});
  }
  j["iterations"] = std::move(its);
  return j.dump(2) + "\n";
}

std::vector<Series> convergence_series(const ClassAssignmentResult& result, const std::vector<ClassLabel>& labels,
                                       const std::vector<DemandGroup>& demand) {
  std::vector<Series> series;
  const int n_classes = static_cast<int>(labels.size());
  if (n_classes > 1)
    for (int c = 0; c < n_classes; ++c)
      series.push_back(gap_curve(result, class_window(labels[c]), true, c + 1,
                                 [c](const ClassIterationRecord& it) { return it.classes[c].relative_gap; }));
  if (result.groups.size() > 1)
    for (std::size_t g = 0; g < result.groups.size(); ++g)
      series.push_back(gap_curve(result, "group " + demand.at(static_cast<std::size_t>(result.groups[g])).name, false,
                                 n_classes + 1 + static_cast<int>(g),
                                 [g](const ClassIterationRecord& it) { return it.group_gap[g]; }));
  series.push_back(gap_curve(result, "overall", false, 0, [](const ClassIterationRecord& it) { return it.relative_gap; }));
  // With R ≥ 2: the gap noise alone could produce; a raw gap below it is not told from equilibrium.
  Series noise = gap_curve(result, "overall noise floor", true, 0,
                           [](const ClassIterationRecord& it) { return it.noise_floor; });
  if (!noise.x.empty()) series.push_back(std::move(noise));
  return series;
}

PlotOptions convergence_options(const std::string& title) {
  PlotOptions o;
  o.title = title;
  o.x_label = "iteration";
  o.y_label = "log10 relative gap";
  return o;
}

void write_class_assignment_files(const std::filesystem::path& dir, const std::string& tag,
                                  const WorldAssignment& assignment, const std::vector<DemandGroup>& demand) {
  const std::vector<ClassLabel> labels = class_labels(assignment.classes, demand);
  const bool one = labels.size() == 1;
  for (std::size_t c = 0; c < labels.size(); ++c) {
    const std::string stem = one ? tag : tag + "_" + labels[c].key;
    const AssignmentResult r = assignment.result.class_result(static_cast<int>(c));
    write_iterations_csv(dir / ("iterations_" + stem + ".csv"), r);
    write_assignment_json(dir / ("assignment_" + stem + ".json"), r, labels[c].route_names);
  }
  write_file_atomically(dir / ("gaps_" + tag + ".csv"), class_gaps_csv(assignment.result, labels));
  write_file_atomically(dir / ("classes_" + tag + ".json"),
                        classes_json(assignment.result, assignment.classes, labels, demand));
}

void render_convergence_figure(const std::filesystem::path& path, const std::vector<ConvergencePanel>& panels,
                               const std::vector<DemandGroup>& demand) {
  std::vector<std::vector<Series>> series;
  std::vector<PlotOptions> options;
  for (const ConvergencePanel& p : panels) {
    series.push_back(convergence_series(p.assignment->result, class_labels(p.assignment->classes, demand), demand));
    options.push_back(convergence_options(p.title));
  }
  render_plots(path, series, options);
}

}  // namespace pedroute
