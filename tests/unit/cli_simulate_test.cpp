// `pedroute simulate` end to end on the RiMEA-1 corridor: every promised file, a travel time inside
// RiMEA's 26–34 s band, trajectory rows for the whole walk; bad input is exit status 2.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../support/cli.hpp"
#include <nlohmann/json.hpp>
#include <sqlite3.h>

namespace pedroute {
namespace {

using test_support::run_cli;

TEST(CliSimulate, CorridorRunWritesEverything) {
  const auto out = std::filesystem::temp_directory_path() / "pedroute_cli_simulate";
  std::filesystem::remove_all(out);
  const std::string scenario = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json";
  ASSERT_EQ(run_cli("simulate " + scenario + " --seed 3 --density-times 10 --out " + out.string()), 0);
  for (const char* f : {"summary.json", "pedestrians.csv", "lines.csv", "trajectories.sqlite", "trajectories.csv",
                        "density_10s.csv", "density_10s.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  std::ifstream in(out / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["arrived"], 1);
  EXPECT_GE(summary["mean_travel_time_s"].get<double>(), 26.0 * 38.0 / 40.0);  // origin and destination are 1 m deep
  EXPECT_LE(summary["mean_travel_time_s"].get<double>(), 34.0);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2((out / "trajectories.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT COUNT(*), MAX(pos_x) FROM trajectory_data", -1, &stmt, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
  const double seconds = summary["mean_travel_time_s"].get<double>();
  EXPECT_NEAR(sqlite3_column_int(stmt, 0), seconds * 10.0, 2.0);  // one row per 0.1 s frame
  EXPECT_GT(sqlite3_column_double(stmt, 1), 38.5);                 // walked up to the destination
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  std::filesystem::remove_all(out);
}

TEST(CliSimulate, BrokenScenarioIsExitStatus2AndWritesNothing) {
  const auto dir = std::filesystem::temp_directory_path() / "pedroute_cli_simulate_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.json") << R"({"geometry": {"walkable": [[[0,0],[1,0]]]}})";
  EXPECT_EQ(run_cli("simulate " + (dir / "bad.json").string() + " --out " + (dir / "out").string()), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
  std::filesystem::remove_all(dir);
}

// The last line states the travel time summary.json holds, and "nobody arrived" when it holds null
// (the corridor's walker needs 26-34 s; stopped at 2 s, nobody has arrived).
TEST(CliSimulate, LastLineStatesTheMeanTravelTimeOrNobodyArrived) {
  const auto dir = std::filesystem::temp_directory_path() / "pedroute_cli_simulate_last_line";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json");
  nlohmann::json scenario = nlohmann::json::parse(in);
  for (const double max_time_s : {2.0, 60.0}) {
    scenario["model"]["max_time_s"] = max_time_s;
    std::ofstream(dir / "corridor.json") << scenario.dump();
    const auto run = test_support::run_cli_output("simulate " + (dir / "corridor.json").string() +
                                                  " --no-trajectories --out " + (dir / "out").string());
    ASSERT_EQ(run.status, 0) << run.err;
    std::ifstream summary_file(dir / "out" / "summary.json");
    const auto summary = nlohmann::json::parse(summary_file);
    EXPECT_EQ(run.out.find("nan"), std::string::npos) << run.out;
    if (summary["mean_travel_time_s"].is_null()) {
      EXPECT_EQ(max_time_s, 2.0);
      EXPECT_NE(run.out.find("1 pedestrians, nobody arrived (stopped at 2 s with 1 present)"), std::string::npos) << run.out;
    } else {
      EXPECT_EQ(max_time_s, 60.0);
      const std::string mean = fmt::format("mean travel time {:.1f} s", summary["mean_travel_time_s"].get<double>());
      EXPECT_NE(run.out.find("1 arrived, " + mean), std::string::npos) << run.out;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pedroute
