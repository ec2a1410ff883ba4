// What a scenario says about a multi-class assignment: the "assignment" block's slice_s and
// min_class_pedestrians (docs/scenario-format.md), and the groups `pedroute assign` chooses and
// checks (scenario/assignment_group.hpp), with errors naming the file and JSON pointer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scenario/assignment_group.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_error.hpp"

namespace pedroute {
namespace {

using json = nlohmann::ordered_json;
const std::string kFile = "classes.json";

// Room 10 m × 4 m; group "fixed" (count, two routes), "stream" (a flow, two routes), "single" (one route).
json scenario() {
  return json::parse(R"({
    "name": "classes",
    "geometry": {
      "walkable": [[[0,0],[10,0],[10,4],[0,4]]],
      "areas": [
        {"name": "o", "kind": "origin", "polygon": [[0,0],[2,0],[2,4],[0,4]]},
        {"name": "i", "kind": "intermediate", "polygon": [[4,0],[5,0],[5,4],[4,4]]},
        {"name": "d", "kind": "destination", "polygon": [[8,0],[10,0],[10,4],[8,4]]}
      ]
    },
    "demand": [
      {"name": "fixed", "origin": "o", "destination": "d", "count": 10,
       "routes": [{"areas": ["d"], "share": 0.5}, {"areas": ["i", "d"], "share": 0.5}]},
      {"name": "stream", "origin": "o", "destination": "d", "flow": [{"start_s": 0, "end_s": 60, "per_hour": 600}],
       "routes": [{"areas": ["d"], "share": 0.5}, {"areas": ["i", "d"], "share": 0.5}]},
      {"name": "single", "origin": "o", "destination": "d", "count": 5, "routes": [{"areas": ["d"], "share": 1}]}
    ],
    "assignment": {"method": "gawron", "slice_s": 30, "min_class_pedestrians": 5}
  })");
}

template <class F>
std::string error_pointer(F f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), kFile);
    EXPECT_NE(std::string(e.what()).find(e.pointer()), std::string::npos);
    return e.pointer();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(AssignmentScenario, SliceSettingsParseAndRoundTrip) {
  const Scenario s = parse_scenario(scenario().dump(), kFile);
  EXPECT_EQ(s.assignment.slice_s, 30.0);
  EXPECT_EQ(s.assignment.min_class_pedestrians, 5);
  const Scenario again = parse_scenario(scenario_to_json(s), kFile);
  EXPECT_EQ(again.assignment.slice_s, 30.0);
  EXPECT_EQ(again.assignment.min_class_pedestrians, 5);
  // Old files: no slicing, the documented minimum.
  json old = scenario();
  old["assignment"] = {{"method", "seed"}};
  const Scenario o = parse_scenario(old.dump(), kFile);
  EXPECT_EQ(o.assignment.slice_s, 0.0);
  EXPECT_EQ(o.assignment.min_class_pedestrians, 40);
}

TEST(AssignmentScenario, BadSliceSettingsNameTheirPointer) {
  json j = scenario();
  j["assignment"]["slice_s"] = -1;
  EXPECT_EQ(error_pointer([&] { parse_scenario(j.dump(), kFile); }), "/assignment/slice_s");
  j = scenario();
  j["assignment"]["min_class_pedestrians"] = 0;
  EXPECT_EQ(error_pointer([&] { parse_scenario(j.dump(), kFile); }), "/assignment/min_class_pedestrians");
  j = scenario();
  j["assignment"]["min_class_pedestrians"] = 2.5;
  EXPECT_EQ(error_pointer([&] { parse_scenario(j.dump(), kFile); }), "/assignment/min_class_pedestrians");
}

TEST(AssignmentScenario, EveryGroupWithTwoRoutesByDefaultFlowsIncluded) {
  const Scenario s = parse_scenario(scenario().dump(), kFile);
  const std::vector<AssignmentGroup> all = assignment_groups(s, {}, kFile);
  ASSERT_EQ(all.size(), 2u);  // "single" has nothing to choose
  EXPECT_EQ(all[0].index, 0);
  EXPECT_EQ(all[0].total, 10);
  EXPECT_EQ(all[1].index, 1);
  EXPECT_EQ(all[1].total, 10);  // 600/h for 60 s
  EXPECT_EQ(all[1].route_names, (std::vector<std::string>{"route 1", "route 2"}));
  const std::vector<AssignmentGroup> named = assignment_groups(s, {"stream", "stream"}, kFile);
  ASSERT_EQ(named.size(), 1u);
  EXPECT_EQ(named[0].index, 1);
}

TEST(AssignmentScenario, GroupsThatCannotBeAssignedAreNamed) {
  const Scenario s = parse_scenario(scenario().dump(), kFile);
  EXPECT_EQ(error_pointer([&] { assignment_groups(s, {"nobody"}, kFile); }), "/demand");
  EXPECT_EQ(error_pointer([&] { assignment_groups(s, {"single"}, kFile); }), "/demand/2/routes");
  Scenario empty_flow = s;
  empty_flow.demand[1].flow[0].per_hour = 0.0;
  EXPECT_EQ(error_pointer([&] { assignment_groups(empty_flow, {"stream"}, kFile); }), "/demand/1");
  Scenario none = s;
  for (DemandGroup& d : none.demand) d.routes.clear();
  EXPECT_EQ(error_pointer([&] { assignment_groups(none, {}, kFile); }), "/demand");
}

}  // namespace
}  // namespace pedroute
