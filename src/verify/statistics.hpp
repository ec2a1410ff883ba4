// verify: the small statistics the criteria need — Kolmogorov–Smirnov distance and its critical
// value, Weidmann's fundamental diagram, flow through a counting line.
#pragma once

#include <functional>
#include <vector>

#include "sim/line_flow.hpp"
#include "sim/simulation.hpp"

namespace pedroute::verify {

// One-sample KS statistic D = sup |F_n(x) − F(x)| of `samples` against the CDF `cdf`.
double ks_statistic(std::vector<double> samples, const std::function<double(double)>& cdf);
// Asymptotic critical value c(α)/√n, c(α) = √(−ln(α/2)/2) (c(0.05) = 1.358, c(0.01) = 1.628).
double ks_critical_value(int n, double alpha);

// Weidmann (1993) speed–density relation: v = 1.34·(1 − exp(−1.913·(1/ρ − 1/5.4))) [m/s], ρ in P/m².
double weidmann_speed(double density);

// CDF of the uniform distribution on [lo, hi].
double uniform_cdf(double x, double lo, double hi);

// crossing_times() and steady_flow() (10th–90th percentile) come from sim/line_flow.hpp.
// Flow over the whole period [P/s]: (n − 1)/(t_last − t_first); NaN with fewer than 2 crossings.
double overall_flow(const std::vector<double>& sorted_times);

double mean(const std::vector<double>& values);

// The q-th percentile (0 ≤ q ≤ 100), linear between the closest ranks (numpy's default, as the scripts
// that derive the experiments' bands use); NaN for no values.
double percentile(std::vector<double> values, double q);

// How many of the run's pedestrians arrived.
int arrived_count(const RunResult& run);

}  // namespace pedroute::verify
