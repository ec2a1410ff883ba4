#include "study/tail_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "sim/line_flow.hpp"

namespace pedroute {
namespace {

// Ranks 1..n with ties sharing their average rank.
std::vector<double> average_ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = r;
    i = j + 1;
  }
  return rank;
}

}  // namespace

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 3) return NAN;
  const std::vector<double> rx = average_ranks({x.begin(), x.begin() + static_cast<long>(n)});
  const std::vector<double> ry = average_ranks({y.begin(), y.begin() + static_cast<long>(n)});
  const double mean = 0.5 * static_cast<double>(n + 1);  // mean rank, ties or not
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx <= 0.0 || syy <= 0.0) return NAN;
  return sxy / std::sqrt(sxx * syy);
}

TailDiagnostics tail_diagnostics(const RunResult& result) {
  std::vector<double> v0, arrival;
  for (const PedestrianRecord& p : result.pedestrians)
    if (std::isfinite(p.arrival_s)) v0.push_back(p.v0), arrival.push_back(p.arrival_s);
  TailDiagnostics d;
  d.speed_arrival_correlation = spearman(v0, arrival);
  if (v0.empty()) return d.last_decile_speed_ratio = NAN, d;
  std::vector<std::size_t> order(v0.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return arrival[a] < arrival[b]; });
  const std::size_t tail = std::max<std::size_t>(1, order.size() / 10);
  double tail_sum = 0.0;
  for (std::size_t k = order.size() - tail; k < order.size(); ++k) tail_sum += v0[order[k]];
  const double all = std::accumulate(v0.begin(), v0.end(), 0.0) / static_cast<double>(v0.size());
  d.last_decile_speed_ratio = (tail_sum / static_cast<double>(tail)) / all;
  return d;
}

SpeedSorting speed_sorting(const RunResult& result, std::size_t line) {
  const std::vector<double> crossing = first_crossing_by_pedestrian(result.lines.at(line), result.pedestrians.size());
  std::vector<std::pair<double, double>> crossed;  // (first crossing, v0), in crossing order
  for (std::size_t k = 0; k < crossing.size(); ++k)
    if (!std::isnan(crossing[k])) crossed.emplace_back(crossing[k], result.pedestrians[k].v0);
  std::ranges::sort(crossed);
  std::vector<double> t, v0;
  for (const auto& [time, speed] : crossed) t.push_back(time), v0.push_back(speed);
  SpeedSorting s;
  s.rho = spearman(v0, t);
  const std::size_t fifth = v0.size() / 5;
  if (fifth == 0) return s.first_fifth_v0 = s.last_fifth_v0 = NAN, s;
  const auto mean = [&](auto first) {
    return std::accumulate(first, first + static_cast<std::ptrdiff_t>(fifth), 0.0) / static_cast<double>(fifth);
  };
  s.first_fifth_v0 = mean(v0.begin()), s.last_fifth_v0 = mean(v0.rbegin());
  return s;
}

std::vector<DoorDischarge> door_discharge(const RunResult& result) {
  std::vector<DoorDischarge> out;
  for (const LineCounts& line : result.lines) {
    DoorDischarge d;
    d.line = line.name;
    // The direction most pedestrians crossed in (lines are drawn either way round a door).
    d.times_s = crossing_times(line, line.backward > line.forward ? -1 : +1);
    d.crossings = static_cast<int>(d.times_s.size());
    if (d.crossings > 0) d.first_s = d.times_s.front(), d.last_s = d.times_s.back();
    const double q = steady_flow(d.times_s);
    d.flow_p_s = std::isnan(q) ? 0.0 : q;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace pedroute
