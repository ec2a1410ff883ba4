// Calibration bookkeeping: the score is the worse of the two relative errors and the best point is
// the one that minimises it (the sweep itself runs in `pedroute calibrate`).
#include <gtest/gtest.h>

#include "roca2014/calibration.hpp"
#include "scenario/scenario.hpp"

namespace pedroute {
namespace {

TEST(Calibration, ScoreIsTheWorseOfBothErrors) {
  CalibrationPoint p;
  p.error_average = -0.02;
  p.error_last = 0.07;
  EXPECT_DOUBLE_EQ(p.score(), 0.07);
  p.error_last = -0.01;
  EXPECT_DOUBLE_EQ(p.score(), 0.02);
}

TEST(Calibration, BestPointMinimisesTheScore) {
  std::vector<CalibrationPoint> points(3);
  points[0].error_average = 0.01, points[0].error_last = 0.20;   // good average, bad last
  points[1].error_average = -0.04, points[1].error_last = 0.04;  // balanced
  points[2].error_average = 0.10, points[2].error_last = 0.00;
  EXPECT_EQ(&best_point(points), &points[1]);
}

TEST(Calibration, CaseStudyDoorsHaveTheRequestedWidths) {
  const Scenario s = case_study_scenario({1.7, 0.9});
  ASSERT_EQ(s.geometry.lines.size(), 6u);
  for (const CountingLine& line : s.geometry.lines) {
    const double width = norm(line.segment.b - line.segment.a);
    EXPECT_NEAR(width, line.name.size() <= 8 ? 1.7 : 0.9, 1e-12) << line.name;  // "door-x12" vs "door-x30-y5"
  }
  EXPECT_NEAR(area_of(s.geometry.areas[0].polygon) * 2.5, 321.0, 1e-9);  // 2.5 P/m² in the origin
}

TEST(Calibration, AModelReachesEveryTypeOfTheCaseStudy) {
  // `pedroute calibrate --model`: the door widths are the point's, the model the file's (as verify's).
  ModelSettings model;
  model.params.tau_s = 0.5;
  model.types = builtin_pedestrian_types(model.params);
  for (PedestrianType& t : model.types) t.radius_min = 0.18, t.radius_max = 0.23;
  const Scenario plain = calibration_scenario({1.7, 0.9});
  const Scenario with_model = calibration_scenario({1.7, 0.9}, &model);
  EXPECT_EQ(scenario_to_json(plain), scenario_to_json(case_study_scenario({1.7, 0.9})));
  EXPECT_EQ(with_model.geometry.lines.size(), plain.geometry.lines.size());
  EXPECT_EQ(with_model.model.params.tau_s, 0.5);
  ASSERT_FALSE(with_model.model.types.empty());
  for (const PedestrianType& t : with_model.model.types) {
    EXPECT_EQ(t.params.tau_s, 0.5) << t.name;
    EXPECT_EQ(t.radius_min, 0.18) << t.name;
    EXPECT_EQ(t.radius_max, 0.23) << t.name;
  }
}

}  // namespace
}  // namespace pedroute
