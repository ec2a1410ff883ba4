#include "verify/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pedroute::verify {

double ks_statistic(std::vector<double> samples, const std::function<double(double)>& cdf) {
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(samples.size());
  double d = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double f = cdf(samples[i]);
    d = std::max({d, std::abs(f - static_cast<double>(i) / n), std::abs(static_cast<double>(i + 1) / n - f)});
  }
  return d;
}

double ks_critical_value(int n, double alpha) { return std::sqrt(-std::log(alpha / 2.0) / 2.0) / std::sqrt(n); }

double weidmann_speed(double density) { return 1.34 * (1.0 - std::exp(-1.913 * (1.0 / density - 1.0 / 5.4))); }

double uniform_cdf(double x, double lo, double hi) {
  if (hi <= lo) return x < lo ? 0.0 : 1.0;
  return std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
}

double overall_flow(const std::vector<double>& t) {
  if (t.size() < 2 || t.back() <= t.front()) return NAN;
  return static_cast<double>(t.size() - 1) / (t.back() - t.front());
}

int arrived_count(const RunResult& run) {
  return static_cast<int>(std::count_if(run.pedestrians.begin(), run.pedestrians.end(),
                                        [](const PedestrianRecord& p) { return std::isfinite(p.arrival_s); }));
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return NAN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const double k = static_cast<double>(values.size() - 1) * q / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(k));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (k - static_cast<double>(lo));
}

}  // namespace pedroute::verify
