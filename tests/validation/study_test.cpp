// `pedroute study` end to end on a small two-route scenario (the seed's Figure 1 obstacle, 30
// pedestrians, 3 assignment iterations): every promised file, Table 1 JSON of the promised shape with
// statistics that match the per-run CSV, and a rerun that leaves no stale file behind.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include <nlohmann/json.hpp>

#include "common/files.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {
namespace {

using test_support::run_cli;

namespace fs = std::filesystem;

TEST(Study, SmallScenarioEndToEnd) {
  const fs::path dir = fs::temp_directory_path() / "pedroute_study_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Scenario s = load_scenario(fs::path(PEDROUTE_SOURCE_DIR) / "scenarios" / "figure1-obstacle.json");
  s.assignment.max_iterations = 3;
  s.output.density_times_s = {5.0};
  write_file_atomically(dir / "scenario.json", scenario_to_json(s));
  const fs::path out = dir / "study";
  ASSERT_EQ(run_cli("study " + (dir / "scenario.json").string() + " --runs 3 --out " + out.string()), 0);
  for (const char* f : {"report.html", "report.md", "table1.json", "table1.csv", "runs.csv", "routes.json", "routes.png",
                        "fig7_travel_times.png", "fig8_route_choice.png", "assignment_equal.csv",
                        "density_before_5s.png", "density_one_shot_5s.png", "density_equilibrium_5s.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "study.partial"));

  const auto table = nlohmann::json::parse(read_file(out / "table1.json"));
  EXPECT_EQ(table["runs"], 3);
  // The column statistics are the mean of the per-run values in runs.csv (an independent reduction).
  std::istringstream runs(read_file(out / "runs.csv"));
  std::string line;
  std::getline(runs, line);
  double sum_before = 0;
  int n_before = 0;
  while (std::getline(runs, line)) {
    if (line.rfind("before,", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    sum_before += std::stod(cells[5]);
    ++n_before;
  }
  ASSERT_EQ(n_before, 3);
  EXPECT_NEAR(table["before"]["average"]["mean"].get<double>(), sum_before / 3, 1e-3);
  for (const char* column : {"before", "equilibrium", "one_shot"})
    for (const char* stat : {"average", "last"}) {
      const double mean = table[column][stat]["mean"], sd = table[column][stat]["sd"];
      EXPECT_GT(mean, 5.0) << column;  // 30 pedestrians need more than 5 s to walk 16 m
      EXPECT_GE(sd, 0.0);
    }
  EXPECT_GE(table["before"]["last"]["mean"].get<double>(), table["before"]["average"]["mean"].get<double>());
  const std::string html = read_file(out / "report.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  // The players: the three columns' representative runs in one page, embedded in the report.
  const std::string players = read_file(out / "players.html");
  const std::string open = "<script id=\"pedroute-data\" type=\"application/json\">";
  const std::size_t at = players.find(open) + open.size();
  const auto meta = nlohmann::json::parse(players.substr(at, players.find("</script>", at) - at));
  ASSERT_EQ(meta["runs"].size(), 3u);
  for (const auto& run : meta["runs"]) EXPECT_EQ(run["peds"]["id"].size(), 30u) << run["title"];
  EXPECT_NE(meta["runs"][2]["title"].get<std::string>().find("dynamic potential"), std::string::npos);
  EXPECT_NE(html.find("<iframe title=\"The representative runs"), std::string::npos);

  // A rerun replaces the study whole: a stray file from before does not survive.
  std::ofstream(out / "stale.txt") << "old";
  ASSERT_EQ(run_cli("study " + (dir / "scenario.json").string() + " --runs 3 --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_EQ(nlohmann::json::parse(read_file(out / "table1.json")), table);  // same seeds, same numbers
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedroute

namespace pedroute {
namespace {

// The general study (docs/study.md): two groups, one leaving by either of two exits, a timetable,
// and a configuration with two columns. Per column the exits account for every pedestrian.
TEST(Study, AnyGroupsExitsAndColumnsFromAConfiguration) {
  const fs::path dir = fs::temp_directory_path() / "pedroute_general_study_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_file_atomically(dir / "scenario.json", R"({
    "name": "two exits",
    "geometry": {"walkable": [[[0,0],[20,0],[20,8],[0,8]]],
      "areas": [{"name": "hall", "kind": "origin", "polygon": [[6,0.5],[14,0.5],[14,7.5],[6,7.5]]},
                {"name": "west", "kind": "destination", "polygon": [[0,0],[1,0],[1,8],[0,8]]},
                {"name": "east", "kind": "destination", "polygon": [[19,0],[20,0],[20,8],[19,8]]}]},
    "demand": [{"name": "both", "origin": "hall", "destination": ["west", "east"], "count": 30},
               {"name": "train", "origin": "hall", "destination": "east", "timetable": [{"time_s": 5, "count": 10}]}],
    "assignment": {"max_iterations": 2}})");
  write_file_atomically(dir / "study.json", R"({"title": "two columns",
    "columns": [{"key": "static", "routing": "shortest"}, {"key": "dynamic", "routing": "dynamic-potential"}],
    "reference": {"label": "guess", "columns": {"static": {"average_s": 10}}}})");
  const fs::path out = dir / "study";
  ASSERT_EQ(run_cli("study " + (dir / "scenario.json").string() + " --config " + (dir / "study.json").string() +
                    " --runs 2 --out " + out.string()),
            0);
  const auto table = nlohmann::json::parse(read_file(out / "table1.json"));
  EXPECT_TRUE(table.contains("static") && table.contains("dynamic") && !table.contains("equilibrium"));
  std::map<std::string, double> arrived;  // per column: mean pedestrians over the exits
  std::istringstream exits(read_file(out / "exits.csv"));
  std::string line;
  std::getline(exits, line);
  EXPECT_EQ(line, "column,exit,arrived_mean,arrived_sd,mean_travel_time_s,sd_s");
  int rows = 0;
  while (std::getline(exits, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    arrived[cells[0]] += std::stod(cells[2]);
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // two columns × two exits
  EXPECT_DOUBLE_EQ(arrived["static"], 40.0);
  EXPECT_DOUBLE_EQ(arrived["dynamic"], 40.0);
  const std::string groups = read_file(out / "groups.csv");
  EXPECT_NE(groups.find("static,train,"), std::string::npos);
  const std::string md = read_file(out / "report.md");
  EXPECT_NE(md.find("# two columns"), std::string::npos);
  EXPECT_NE(md.find("guess: average"), std::string::npos);
  // A configuration error names the file and pointer and exits 2, writing nothing.
  write_file_atomically(dir / "bad.json", R"({"columns": [{"key": "x", "routing": "fastest"}]})");
  EXPECT_EQ(run_cli("study " + (dir / "scenario.json").string() + " --config " + (dir / "bad.json").string() +
                    " --runs 2 --out " + (dir / "bad").string()),
            2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pedroute
