#include "verify/bottleneck_experiment.hpp"

#include <cmath>

#include "sim/line_flow.hpp"
#include "study/tail_diagnostics.hpp"

namespace pedroute::verify {

std::span<const BottleneckExperiment> bottleneck_experiments() {
  // docs/data/bottleneck-experiments.csv, whose header names the sources.
  static constexpr BottleneckExperiment kRuns[] = {
      {"ao-300", 348, 3.00, 1.06, 7.162, 2.387, 3.393, 0.719, 2.971, {{-2.250, -8.500}, {4.000, -0.530}}, 0.990},
      {"gate-050", 75, 0.50, 0.95, 1.154, 2.307, 3.266, 0.713, 1.999, {{-2.800, 0.000}, {2.800, 6.700}}, 0.941},
  };
  return kRuns;
}

OrderKept order_kept(const RunResult& run, std::size_t line, const std::vector<Vec2>& start_by_id, const Box& waiting_area,
                     Vec2 gap_centre) {
  const std::vector<double> crossing = first_crossing_by_pedestrian(run.lines.at(line), run.pedestrians.size());
  std::vector<double> distance, time, v0;
  for (std::size_t k = 0; k < crossing.size() && k < start_by_id.size(); ++k) {
    const Vec2 p = start_by_id[k];
    if (!contains(waiting_area, p) || std::isnan(crossing[k])) continue;  // closed box, as the script's test
    distance.push_back(norm(p - gap_centre)), time.push_back(crossing[k]), v0.push_back(run.pedestrians[k].v0);
  }
  return {spearman(distance, time), spearman(v0, time)};
}

}  // namespace pedroute::verify
