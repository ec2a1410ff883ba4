// study: what a study compares, as data (a study configuration file, docs/study.md): its columns
// (shortest path, equilibrium from a named assignment start, dynamic potential), the assignment
// starts it runs, and optionally reference values to quote beside each column (e.g. a paper's
// table) with the order they predict. The default is the three columns of the seed's Table 1 with
// one assignment start and no reference; the paper's own configuration is cases/roca2014/study.json.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace pedroute {

enum class ColumnRouting {
  Shortest,          // no routes: everyone on the shortest path to the nearest destination
  Equilibrium,       // the routes at the shares an assignment start converged to
  DynamicPotential,  // no routes: the dynamic potential (one-shot assignment)
};

struct StudyColumn {
  std::string key;    // names files and table rows: "before", "equilibrium", ...
  std::string title;  // for people
  ColumnRouting routing = ColumnRouting::Shortest;
  std::string start;  // Equilibrium: the assignment start whose final shares it simulates
  std::string queue;  // DynamicPotential: "reference" or "capacity" (docs/dynamic-potential.md); "": the scenario's
};

struct ReferenceValues {
  double average_s = NAN, average_sd_s = NAN, last_s = NAN, last_sd_s = NAN;
};

struct StudyConfig {
  std::string title = "pedroute study";
  std::vector<StudyColumn> columns = {
      {"before", "before assignment (all on the shortest path)", ColumnRouting::Shortest, "", ""},
      {"equilibrium", "equilibrium (shares from the equal start)", ColumnRouting::Equilibrium, "equal", ""},
      {"one_shot", "one-shot assignment (dynamic potential)", ColumnRouting::DynamicPotential, "", ""}};
  std::vector<std::string> assignment_starts = {"equal"};  // initial shares ("equal", "shortest-97")
  std::string reference_label;                      // e.g. "paper"; empty: no reference
  std::string reference_source;                     // where the values come from
  std::map<std::string, ReferenceValues> reference;  // by column key
  std::vector<std::string> expected_order;          // column keys, slowest first (e.g. the paper's claim)
  std::string route_note;                           // a sentence under the route table
};

// Parses a study configuration; errors are ScenarioError (file, JSON pointer, reason). Checks that
// column keys are unique and non-empty, every equilibrium column names a listed start, references
// and the expected order name existing columns.
StudyConfig parse_study_config(const std::string& json_text, const std::string& file_label);
StudyConfig load_study_config(const std::string& path);
std::string study_config_to_json(const StudyConfig& config);  // round-trips through parse

}  // namespace pedroute
