#include "study/study_config.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "assign/assignment_settings.hpp"
#include "scenario/json_reader.hpp"
#include "scenario/scenario_error.hpp"

namespace pedroute {
namespace {

using json_input::json;
using ordered_json = json_input::json;

constexpr const char* kRoutingNames[] = {"shortest", "equilibrium", "dynamic-potential"};

}  // namespace

StudyConfig parse_study_config(const std::string& json_text, const std::string& file_label) {
  const json_input::Reader R(file_label);
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    R.fail("", fmt::format("not valid JSON: {}", e.what()));
  }
  R.object(root, "", {"title", "columns", "assignment_starts", "reference", "expected_order", "route_note"});
  StudyConfig c;
  if (root.contains("title")) c.title = R.string(root["title"], "/title");
  if (root.contains("route_note")) c.route_note = R.string(root["route_note"], "/route_note");
  if (root.contains("assignment_starts")) {
    const json& s = root["assignment_starts"];
    if (!s.is_array() || s.empty()) R.fail("/assignment_starts", "expected a non-empty array of start names");
    c.assignment_starts.clear();
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::string name = R.string(s[k], fmt::format("/assignment_starts/{}", k));
      c.assignment_starts.push_back(R.choice(s[k], fmt::format("/assignment_starts/{}", k), assignment_start_names()));
    }
  }
  if (root.contains("columns")) {
    const json& cols = root["columns"];
    if (!cols.is_array() || cols.empty()) R.fail("/columns", "expected a non-empty array of columns");
    c.columns.clear();
    std::set<std::string> seen;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const std::string ptr = fmt::format("/columns/{}", k);
      R.object(cols[k], ptr, {"key", "title", "routing", "start", "queue"});
      StudyColumn col;
      if (!cols[k].contains("key")) R.fail(ptr, "missing required key 'key'");
      col.key = R.string(cols[k]["key"], ptr + "/key");
      // The key names the column's files (density_<key>_<t>s.csv, the stage cache) and its rows.
      const bool file_safe = !col.key.empty() && col.key.front() != '.' &&
                             std::all_of(col.key.begin(), col.key.end(), [](unsigned char ch) {
                               return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
                             });
      if (!file_safe)
        R.fail(ptr + "/key", fmt::format("column key '{}' must be letters, digits, '_', '-' or '.' (not first): it "
                                         "names the column's files; use 'title' for display", col.key));
      if (!seen.insert(col.key).second) R.fail(ptr + "/key", fmt::format("column key '{}' is used twice", col.key));
      col.title = cols[k].contains("title") ? R.string(cols[k]["title"], ptr + "/title") : col.key;
      if (!cols[k].contains("routing")) R.fail(ptr, "missing required key 'routing'");
      const std::string routing = R.string(cols[k]["routing"], ptr + "/routing");
      const auto it = std::find(std::begin(kRoutingNames), std::end(kRoutingNames), routing);
      if (it == std::end(kRoutingNames))
        R.fail(ptr + "/routing", fmt::format("unknown routing '{}'; known: 'shortest', 'equilibrium', 'dynamic-potential'", routing));
      col.routing = static_cast<ColumnRouting>(it - std::begin(kRoutingNames));
      if (col.routing == ColumnRouting::Equilibrium) {
        col.start = cols[k].contains("start") ? R.string(cols[k]["start"], ptr + "/start") : c.assignment_starts.front();
        if (std::find(c.assignment_starts.begin(), c.assignment_starts.end(), col.start) == c.assignment_starts.end())
          R.fail(ptr + "/start", fmt::format("start '{}' is not among assignment_starts", col.start));
      } else if (cols[k].contains("start")) {
        R.fail(ptr + "/start", "only an equilibrium column has a start");
      }
      if (cols[k].contains("queue")) {
        if (col.routing != ColumnRouting::DynamicPotential)
          R.fail(ptr + "/queue", "only a dynamic-potential column has a queue estimate");
        col.queue = R.string(cols[k]["queue"], ptr + "/queue");
        if (col.queue != "reference" && col.queue != "capacity")
          R.fail(ptr + "/queue", fmt::format("unknown queue estimate '{}'; known: 'reference', 'capacity'", col.queue));
      }
      c.columns.push_back(std::move(col));
    }
  }
  auto column_exists = [&](const std::string& key) {
    return std::any_of(c.columns.begin(), c.columns.end(), [&](const StudyColumn& col) { return col.key == key; });
  };
  if (root.contains("reference")) {
    const json& ref = root["reference"];
    R.object(ref, "/reference", {"label", "source", "columns"});
    c.reference_label = ref.contains("label") ? R.string(ref["label"], "/reference/label") : "reference";
    if (ref.contains("source")) c.reference_source = R.string(ref["source"], "/reference/source");
    if (ref.contains("columns")) {
      const json& cols = ref["columns"];
      if (!cols.is_object()) R.fail("/reference/columns", "expected an object keyed by column");
      for (const auto& [key, v] : cols.items()) {
        const std::string ptr = "/reference/columns/" + key;
        if (!column_exists(key)) R.fail(ptr, fmt::format("no column '{}'", key));
        R.object(v, ptr, {"average_s", "average_sd_s", "last_s", "last_sd_s"});
        ReferenceValues r;
        if (v.contains("average_s")) r.average_s = R.number(v["average_s"], ptr + "/average_s");
        if (v.contains("average_sd_s")) r.average_sd_s = R.number(v["average_sd_s"], ptr + "/average_sd_s");
        if (v.contains("last_s")) r.last_s = R.number(v["last_s"], ptr + "/last_s");
        if (v.contains("last_sd_s")) r.last_sd_s = R.number(v["last_sd_s"], ptr + "/last_sd_s");
        c.reference[key] = r;
      }
    }
  }
  if (root.contains("expected_order")) {
    const json& order = root["expected_order"];
    if (!order.is_array()) R.fail("/expected_order", "expected an array of column keys, slowest first");
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::string key = R.string(order[k], fmt::format("/expected_order/{}", k));
      if (!column_exists(key)) R.fail(fmt::format("/expected_order/{}", k), fmt::format("no column '{}'", key));
      c.expected_order.push_back(key);
    }
  }
  return c;
}

StudyConfig load_study_config(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& e) {
    throw ScenarioError(path, "/", e.what());
  }
  return parse_study_config(text, path);
}

std::string study_config_to_json(const StudyConfig& c) {
  ordered_json j;
  j["title"] = c.title;
  j["assignment_starts"] = c.assignment_starts;
  j["columns"] = ordered_json::array();
  for (const StudyColumn& col : c.columns) {
    ordered_json cj{{"key", col.key}, {"title", col.title}, {"routing", kRoutingNames[static_cast<int>(col.routing)]}};
    if (col.routing == ColumnRouting::Equilibrium) cj["start"] = col.start;
    if (!col.queue.empty()) cj["queue"] = col.queue;
    j["columns"].push_back(cj);
  }
  if (!c.reference_label.empty()) {
    ordered_json ref{{"label", c.reference_label}};
    if (!c.reference_source.empty()) ref["source"] = c.reference_source;
    ordered_json cols = ordered_json::object();
    for (const auto& [key, r] : c.reference) {
      ordered_json v = ordered_json::object();
      if (std::isfinite(r.average_s)) v["average_s"] = r.average_s;
      if (std::isfinite(r.average_sd_s)) v["average_sd_s"] = r.average_sd_s;
      if (std::isfinite(r.last_s)) v["last_s"] = r.last_s;
      if (std::isfinite(r.last_sd_s)) v["last_sd_s"] = r.last_sd_s;
      cols[key] = v;
    }
    ref["columns"] = cols;
    j["reference"] = ref;
  }
  if (!c.expected_order.empty()) j["expected_order"] = c.expected_order;
  if (!c.route_note.empty()) j["route_note"] = c.route_note;
  return j.dump(2) + "\n";
}

}  // namespace pedroute
