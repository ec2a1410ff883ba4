// verify: the guideline tests, one function per test (grouped by layout family in tests_*.cpp).
// Each writes its scenarios and figures through the context and returns its result.
#pragma once

#include <vector>

#include "verify/context.hpp"
#include "verify/verdict.hpp"

namespace pedroute::verify {

TestResult rimea_1_corridor(const TestContext& ctx);       // tests_corridor.cpp
TestResult imo_1_corridor(const TestContext& ctx);
TestResult rimea_2_stairs_up(const TestContext& ctx);      // tests_stairs.cpp
TestResult rimea_3_stairs_down(const TestContext& ctx);
TestResult rimea_13_stair_congestion(const TestContext& ctx);
TestResult rimea_6_corner(const TestContext& ctx);         // tests_corner.cpp
TestResult imo_6_corner(const TestContext& ctx);
TestResult rimea_15_crowd_corner(const TestContext& ctx);
TestResult rimea_11_route_choice(const TestContext& ctx);   // tests_route_choice.cpp
TestResult exits_of_unequal_width(const TestContext& ctx);
TestResult rimea_4_fundamental_diagram(const TestContext& ctx);  // tests_fundamental.cpp
TestResult rimea_16_single_file(const TestContext& ctx);   // tests_single_file.cpp
std::vector<TestResult> rimea_7_imo_7_demographics(const TestContext& ctx);  // tests_demographics.cpp
TestResult imo_4_exit_flow(const TestContext& ctx);        // tests_exits.cpp
TestResult bottleneck_band(const TestContext& ctx);
std::vector<TestResult> rimea_9_imo_9_large_room(const TestContext& ctx);
TestResult rimea_12_bottlenecks(const TestContext& ctx);   // tests_bottlenecks.cpp
TestResult imo_8_counterflow(const TestContext& ctx);      // tests_counterflow.cpp
TestResult rimea_10_assigned_exits(const TestContext& ctx);  // tests_routes.cpp
TestResult imo_10_assigned_exits(const TestContext& ctx);
std::vector<TestResult> rimea_5_imo_5_premovement(const TestContext& ctx);  // tests_premovement.cpp
std::vector<TestResult> not_applicable_tests();            // tests_not_applicable.cpp

}  // namespace pedroute::verify
