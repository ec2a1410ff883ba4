// `pedroute verify --model FILE`: the model section is read alone (a full scenario file or just
// {"model": ...}), bad input stops at its pointer, and every test scenario takes the model's time
// step, parameters and radii while it keeps its own speeds and run length; the written scenario
// carries them (what `pedroute simulate` reruns).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scenario/scenario.hpp"
#include "verify/context.hpp"
#include "verify/layouts.hpp"

namespace pedroute::verify {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

const char* kModel = R"({"model": {
  "time_step_s": 0.04,
  "parameters": {"tau_s": 0.5, "a_iso": 2.0},
  "types": [{"name": "M30-50", "radius": {"min": 0.21, "max": 0.22}, "parameters": {"b_iso": 0.3}},
            {"name": "weidmann", "radius": {"min": 0.18, "max": 0.23}}]
}})";

const PedestrianType& type_named(const Scenario& s, const std::string& name) {
  const PedestrianType* t = s.model.find_type(name);
  if (t == nullptr) throw std::logic_error("no type " + name);
  return *t;
}

TEST(VerifyModel, EveryTypeTakesTheModelsParametersAndRadiiButKeepsItsSpeed) {
  const ModelSettings model = load_model_section(write_temp("pedroute_verify_model.json", kModel));
  const Scenario before = straight_corridor(40.0, 2.0, 1.33, "corridor");
  Scenario s = before;
  apply_model(model, s);

  EXPECT_EQ(s.model.time_step_s, 0.04);
  EXPECT_EQ(s.model.max_time_s, before.model.max_time_s);  // the test's run length
  EXPECT_EQ(s.model.params.tau_s, 0.5);
  ASSERT_EQ(s.model.types.size(), before.model.types.size());
  // A type the model names: its parameters (global ones plus its own) and its radii.
  const PedestrianType& m = type_named(s, "M30-50");
  EXPECT_EQ(m.params.tau_s, 0.5);
  EXPECT_EQ(m.params.b_iso, 0.3);
  EXPECT_EQ(m.radius_min, 0.21);
  EXPECT_EQ(m.radius_max, 0.22);
  // A built-in the model does not change: the global parameters, the built-in radii.
  const PedestrianType& f = type_named(s, "F<30");
  EXPECT_EQ(f.params.a_iso, 2.0);
  EXPECT_EQ(f.params.b_iso, SocialForceParams{}.b_iso);
  EXPECT_EQ(f.radius_min, PedestrianType{}.radius_min);
  // The test's own fixed-speed walker: global parameters, the body of the model's "weidmann" type.
  const PedestrianType& walker = type_named(s, "fixed-133cm/s");
  EXPECT_EQ(walker.params.tau_s, 0.5);
  EXPECT_EQ(walker.params.b_iso, SocialForceParams{}.b_iso);
  EXPECT_EQ(walker.radius_min, 0.18);
  EXPECT_EQ(walker.radius_max, 0.23);
  // Speeds are the test's.
  for (std::size_t k = 0; k < s.model.types.size(); ++k) {
    EXPECT_EQ(s.model.types[k].speed.a, before.model.types[k].speed.a) << s.model.types[k].name;
    EXPECT_EQ(s.model.types[k].speed.b, before.model.types[k].speed.b) << s.model.types[k].name;
  }

  // The scenario file verify writes carries all of it.
  const Scenario back = parse_scenario(scenario_to_json(s), "round trip");
  EXPECT_EQ(back.model.time_step_s, 0.04);
  EXPECT_EQ(type_named(back, "M30-50").params.b_iso, 0.3);
  EXPECT_EQ(type_named(back, "fixed-133cm/s").radius_max, 0.23);
  EXPECT_EQ(type_named(back, "F<30").params.a_iso, 2.0);
}

TEST(VerifyModel, TheDefaultModelChangesNothing) {
  // A file with an empty model section is the defaults: the scenario is unchanged, field by field
  // as the file format sees it.
  const ModelSettings model = load_model_section(write_temp("pedroute_verify_model_empty.json", R"({"model": {}})"));
  const Scenario before = straight_corridor(40.0, 2.0, 1.0, "corridor");
  Scenario s = before;
  apply_model(model, s);
  EXPECT_EQ(scenario_to_json(s), scenario_to_json(before));
}

TEST(VerifyModel, AScenarioFileGivesItsModelSectionAndNothingElseIsRead) {
  // The case study with a model of its own: the section equals what the scenario parser makes of it.
  std::ifstream in(std::filesystem::path(PEDROUTE_SOURCE_DIR) / "scenarios" / "case-study.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["model"]["time_step_s"] = 0.04;
  j["model"]["parameters"]["tau_s"] = 0.45;
  j["model"]["types"] = nlohmann::json::parse(R"([{"name": "weidmann", "radius": {"min": 0.19, "max": 0.24}}])");
  const auto file = write_temp("pedroute_verify_model_scenario.json", j.dump());
  const ModelSettings model = load_model_section(file);
  const Scenario scenario = load_scenario(file);
  EXPECT_EQ(model.time_step_s, 0.04);
  EXPECT_EQ(model.params.tau_s, 0.45);
  EXPECT_EQ(model.params.tau_s, scenario.model.params.tau_s);
  ASSERT_EQ(model.types.size(), scenario.model.types.size());
  EXPECT_EQ(reference_type(model).radius_min, 0.19);
  EXPECT_EQ(reference_type(model).radius_max, scenario.model.find_type("weidmann")->radius_max);
  // The rest of the file is not read: a geometry the scenario parser rejects does not matter.
  j["geometry"] = "not a geometry";
  EXPECT_THROW((void)load_scenario(write_temp("pedroute_verify_model_badgeo.json", j.dump())), ScenarioError);
  EXPECT_EQ(load_model_section(write_temp("pedroute_verify_model_badgeo.json", j.dump())).params.tau_s, 0.45);
}

TEST(VerifyModel, TextAndFileGiveTheSameModelAndTheTextsLabelInErrors) {
  const ModelSettings from_file = load_model_section(write_temp("pedroute_verify_model_text.json", kModel));
  const ModelSettings from_text = parse_model_section(kModel, "<dict>");
  EXPECT_EQ(from_text.time_step_s, from_file.time_step_s);
  EXPECT_EQ(from_text.params.tau_s, from_file.params.tau_s);
  EXPECT_EQ(from_text.params.a_iso, from_file.params.a_iso);
  ASSERT_EQ(from_text.types.size(), from_file.types.size());
  for (std::size_t k = 0; k < from_text.types.size(); ++k) {
    EXPECT_EQ(from_text.types[k].name, from_file.types[k].name);
    EXPECT_EQ(from_text.types[k].radius_min, from_file.types[k].radius_min);
    EXPECT_EQ(from_text.types[k].params.b_iso, from_file.types[k].params.b_iso);
  }
  try {
    (void)parse_model_section(R"({"model": {"parameters": {"tau_s": -1}}})", "<dict>");
    ADD_FAILURE() << "accepted a negative tau";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "<dict>");
    EXPECT_EQ(e.pointer(), "/model/parameters/tau_s");
  }
}

std::string pointer_of(const std::string& name, const std::string& text) {
  try {
    (void)load_model_section(write_temp(name, text));
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.file().find(name), std::string::npos);
    return e.pointer();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "(accepted)";
}

TEST(VerifyModel, BadModelFilesStopAtTheirPointer) {
  EXPECT_EQ(pointer_of("pedroute_vm_no_model.json", R"({"geometry": {}})"), "/");
  EXPECT_EQ(pointer_of("pedroute_vm_array.json", R"([1, 2])"), "/");
  EXPECT_EQ(pointer_of("pedroute_vm_tau.json", R"({"model": {"parameters": {"tau_s": -1}}})"), "/model/parameters/tau_s");
  EXPECT_EQ(pointer_of("pedroute_vm_radius.json",
                       R"({"model": {"types": [{"name": "weidmann", "radius": {"min": 0.3, "max": 0.2}}]}})"),
            "/model/types/0/radius/max");
  EXPECT_THROW((void)load_model_section(std::filesystem::temp_directory_path() / "pedroute_vm_missing.json"),
               ScenarioError);
}

}  // namespace
}  // namespace pedroute::verify

namespace pedroute::verify {
namespace {

// `pedroute verify --dynamic-potential`: every scenario a test writes (and so runs and reruns) walks by
// the dynamic potential; without the flag the test's own setting stands.
TEST(VerifyNavigation, DynamicPotentialFlagSwitchesEveryWrittenScenario) {
  for (const bool flag : {false, true}) {
    VerifyOptions options;
    options.out = std::filesystem::temp_directory_path() / (flag ? "pedroute_verify_dp_on" : "pedroute_verify_dp_off");
    options.dynamic_potential = flag;
    const TestContext ctx(options);
    std::vector<std::string> files;
    const World world = ctx.scenario("corridor", straight_corridor(40.0, 2.0, 1.33, "corridor"), files);
    EXPECT_EQ(world.input.dynamic_potential.enabled, flag);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(load_scenario(options.out / files.front()).dynamic_potential.enabled, flag);
  }
}

}  // namespace
}  // namespace pedroute::verify
