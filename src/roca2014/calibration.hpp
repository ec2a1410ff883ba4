// Calibration of the reconstructed case study's two free dimensions (door widths) against the
// seed's "before assignment" column only (case-study.md): a sweep over (w_s, w_d), each point run
// `runs` times with everybody on the shortest path; the other columns stay predictions.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "roca2014/case_study.hpp"
#include "study/replications.hpp"

namespace pedroute {

struct CalibrationPoint {
  CaseStudyDimensions dimensions;
  MeanSd average;  // mean global travel time over runs
  MeanSd last;     // last arrival over runs
  double error_average = 0.0;  // relative to the target (signed)
  double error_last = 0.0;
  double score() const;  // max(|error_average|, |error_last|): the worse of the two
};

struct CalibrationTarget {
  double average_s = 187.1;  // seed Table 1, "before assignment"
  double last_s = 335.0;
  double tolerance = 0.05;   // ±5 %
};

// The case study at these door widths, with `model` applied where given (scenario/model_override.hpp,
// `pedroute calibrate --model`); nullptr: the scenario's own model, the defaults.
Scenario calibration_scenario(const CaseStudyDimensions& dimensions, const ModelSettings* model = nullptr);

std::vector<CalibrationPoint> calibrate(const std::vector<double>& single_door_widths,
                                        const std::vector<double>& double_door_widths, int runs, std::uint64_t seed,
                                        int threads, const CalibrationTarget& target = {},
                                        const std::function<void(int done, int total)>& progress = {},
                                        const ModelSettings* model = nullptr);

// The point with the lowest score (ties: the first).
const CalibrationPoint& best_point(const std::vector<CalibrationPoint>& points);

}  // namespace pedroute
