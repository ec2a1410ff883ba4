#include "roca2014/calibration.hpp"

#include "scenario/model_override.hpp"

#include <algorithm>
#include <cmath>

#include "sim/world.hpp"

namespace pedroute {

double CalibrationPoint::score() const { return std::max(std::abs(error_average), std::abs(error_last)); }

Scenario calibration_scenario(const CaseStudyDimensions& dimensions, const ModelSettings* model) {
  Scenario s = case_study_scenario(dimensions);
  if (model != nullptr) apply_model(*model, s);
  return s;
}

std::vector<CalibrationPoint> calibrate(const std::vector<double>& single_door_widths,
                                        const std::vector<double>& double_door_widths, int runs, std::uint64_t seed,
                                        int threads, const CalibrationTarget& target,
                                        const std::function<void(int, int)>& progress, const ModelSettings* model) {
  std::vector<CalibrationPoint> points;
  const int total = static_cast<int>(single_door_widths.size() * double_door_widths.size());
  for (double ws : single_door_widths) {
    for (double wd : double_door_widths) {
      CalibrationPoint p;
      p.dimensions = {ws, wd};
      const World world = build_world(calibration_scenario(p.dimensions, model));
      // Common random numbers: the same seeds at every point, so differences come from the geometry.
      const ColumnResult column = run_replications(world, RunOptions{}, runs, seed, threads);
      p.average = column.average;
      p.last = column.last;
      p.error_average = (p.average.mean - target.average_s) / target.average_s;
      p.error_last = (p.last.mean - target.last_s) / target.last_s;
      points.push_back(p);
      if (progress) progress(static_cast<int>(points.size()), total);
    }
  }
  return points;
}

const CalibrationPoint& best_point(const std::vector<CalibrationPoint>& points) {
  return *std::min_element(points.begin(), points.end(),
                           [](const CalibrationPoint& a, const CalibrationPoint& b) { return a.score() < b.score(); });
}

}  // namespace pedroute
