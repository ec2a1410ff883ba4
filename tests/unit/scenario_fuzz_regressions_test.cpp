// Every input the fuzzers ever turned into a failure (fuzz/regressions/, the parser's and the run's)
// and every seed of the corpus gets the parser target's verdict here too, in the ordinary build: a
// Scenario whose --expand output parses back to itself, or a ScenarioError naming the file and a
// JSON pointer — nothing else. (What the run's inputs broke further on has its own unit test.)
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/files.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;

int check_every_input_in(const fs::path& dir) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const std::string text = read_file(entry.path());
    std::string expanded;
    try {
      expanded = scenario_to_json(parse_scenario(text, "fuzz.json"));
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), "fuzz.json");
      EXPECT_EQ(e.pointer().substr(0, 1), "/") << e.what();
      continue;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ScenarioError: " << e.what();
      continue;
    }
    EXPECT_EQ(scenario_to_json(parse_scenario(expanded, "expanded.json")), expanded);
  }
  return count;
}

// Inputs that once ended otherwise (exit 1, a crash, an --expand that moved): coordinates near the
// largest double, a number beyond double range, a grid past 2^31 cells, a stair's `up` of length √2;
// and whatever the fuzzers find later.
TEST(FuzzInputs, RegressionsEndInAScenarioOrAPointedError) {
  EXPECT_GE(check_every_input_in(fs::path(PEDROUTE_SOURCE_DIR) / "fuzz" / "regressions" / "scenario"), 4);
  check_every_input_in(fs::path(PEDROUTE_SOURCE_DIR) / "fuzz" / "regressions" / "run");
}

TEST(FuzzInputs, SeedCorpusEndsInAScenarioOrAPointedError) {
  EXPECT_GE(check_every_input_in(fs::path(PEDROUTE_SOURCE_DIR) / "fuzz" / "corpus" / "scenario"), 5);
}

}  // namespace
}  // namespace pedroute
