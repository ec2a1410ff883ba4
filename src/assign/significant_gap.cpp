#include "assign/significant_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pedroute {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool known(double t) { return std::isfinite(t); }

double squared_or_zero(double se) { return known(se) ? se * se : 0.0; }

}  // namespace

std::vector<double> route_standard_errors(const std::vector<RouteCosts>& runs, int n_routes) {
  std::vector<double> se(n_routes, kNaN);
  for (int r = 0; r < n_routes; ++r) {
    // Two passes in replication order: the result does not depend on who ran which replication.
    double sum = 0.0;
    int n = 0;
    for (const RouteCosts& run : runs)
      if (run.arrived.at(r) > 0 && known(run.mean_travel_time_s.at(r))) sum += run.mean_travel_time_s[r], ++n;
    if (n < 2) continue;
    const double mean = sum / n;
    double squares = 0.0;
    for (const RouteCosts& run : runs)
      if (run.arrived[r] > 0 && known(run.mean_travel_time_s[r]))
        squares += (run.mean_travel_time_s[r] - mean) * (run.mean_travel_time_s[r] - mean);
    se[r] = std::sqrt(squares / (n - 1) / n);
  }
  return se;
}

GapTerms gap_terms(const std::vector<int>& counts, const std::vector<double>& times,
                   const std::vector<double>& standard_errors, double z, int probe) {
  GapTerms g;
  int fastest = -1;
  for (std::size_t r = 0; r < counts.size(); ++r)
    if (counts[r] > 0 && known(times[r]) && (fastest < 0 || times[r] < times[fastest])) fastest = static_cast<int>(r);
  if (fastest < 0) return g;
  g.any = true;
  g.noise_known = known(standard_errors.at(fastest));
  const double t_min = times[fastest], se_min2 = squared_or_zero(standard_errors[fastest]);
  for (std::size_t r = 0; r < counts.size(); ++r) {
    if (counts[r] <= 0 || !known(times[r])) continue;
    const double f = counts[r], excess = times[r] - t_min, chosen = std::max(0, counts[r] - probe);
    g.excess += f * excess;
    g.total += f * times[r];
    if (static_cast<int>(r) == fastest) continue;
    g.noise_known = g.noise_known && known(standard_errors[r]);
    const double margin = z * std::sqrt(squared_or_zero(standard_errors[r]) + se_min2);
    g.significant += chosen * std::max(0.0, excess - margin);
    g.band += chosen * margin;
  }
  return g;
}

GapMeasures gap_measures(const std::vector<GapTerms>& terms) {
  GapTerms sum;
  sum.noise_known = true;
  for (const GapTerms& t : terms) {
    if (!t.any) continue;
    sum.any = true;
    sum.noise_known = sum.noise_known && t.noise_known;
    sum.excess += t.excess, sum.significant += t.significant, sum.band += t.band, sum.total += t.total;
  }
  if (!sum.any) return {kNaN, kNaN, kNaN};
  if (!(sum.total > 0.0)) return {0.0, 0.0, sum.noise_known ? 0.0 : kNaN};
  return {sum.excess / sum.total, sum.significant / sum.total, sum.noise_known ? sum.band / sum.total : kNaN};
}

}  // namespace pedroute
