// The study configuration (docs/study.md): defaults, the paper's file, errors with pointers.
#include <gtest/gtest.h>

#include "scenario/scenario_error.hpp"
#include "study/study_config.hpp"
#include <filesystem>

namespace pedroute {
namespace {

std::string pointer_of(const std::string& text) {
  try {
    parse_study_config(text, "study.json");
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "study.json");
    return e.pointer();
  }
  return "(accepted)";
}

TEST(StudyConfig, DefaultIsTheSeedsThreeColumnsWithoutReference) {
  const StudyConfig c = parse_study_config("{}", "study.json");
  ASSERT_EQ(c.columns.size(), 3u);
  EXPECT_EQ(c.columns[0].routing, ColumnRouting::Shortest);
  EXPECT_EQ(c.columns[1].routing, ColumnRouting::Equilibrium);
  EXPECT_EQ(c.columns[1].start, "equal");
  EXPECT_EQ(c.columns[2].routing, ColumnRouting::DynamicPotential);
  EXPECT_TRUE(c.reference.empty());
}

TEST(StudyConfig, ThePapersCaseRoundTrips) {
  const StudyConfig c = load_study_config((std::filesystem::path(PEDROUTE_SOURCE_DIR) / "cases/roca2014/study.json").string());
  EXPECT_EQ(c.assignment_starts, (std::vector<std::string>{"equal", "shortest-97"}));
  EXPECT_EQ(c.reference_label, "paper");
  EXPECT_DOUBLE_EQ(c.reference.at("before").average_s, 187.1);  // the seed's Table 1
  EXPECT_EQ(c.expected_order, (std::vector<std::string>{"before", "equilibrium", "one_shot"}));
  const std::string once = study_config_to_json(c);
  EXPECT_EQ(study_config_to_json(parse_study_config(once, "again.json")), once);
}

TEST(StudyConfig, ErrorsNameThePointer) {
  EXPECT_EQ(pointer_of(R"({"colums": []})"), "/colums");
  EXPECT_EQ(pointer_of(R"({"columns": [{"key": "a", "routing": "fastest"}]})"), "/columns/0/routing");
  EXPECT_EQ(pointer_of(R"({"columns": [{"key": "a", "routing": "shortest"}, {"key": "a", "routing": "shortest"}]})"),
            "/columns/1/key");
  EXPECT_EQ(pointer_of(R"({"columns": [{"key": "e", "routing": "equilibrium", "start": "shortest-97"}]})"),
            "/columns/0/start");
  EXPECT_EQ(pointer_of(R"({"reference": {"columns": {"nope": {"average_s": 1}}}})"), "/reference/columns/nope");
  EXPECT_EQ(pointer_of(R"({"expected_order": ["before", "after"]})"), "/expected_order/1");
  EXPECT_EQ(pointer_of("{"), "/");
}

}  // namespace
}  // namespace pedroute
