// assign: the relative gap judged against its own noise. With R ≥ 2 replications per iteration,
// each loaded route's pooled mean has a standard error from the spread of the replications' route
// means (between replications, because the pedestrians of one run queue together and their times
// are correlated: a per-pedestrian spread would understate it). Only the part of a route's excess
// over the fastest route that lies beyond z standard errors of the difference counts.
#pragma once

#include <vector>

#include "assign/assignment.hpp"

namespace pedroute {

inline constexpr double kGapNoiseZ = 2.0;  // deviations beyond ≈ 95 % of noise alone count

// Per route, the standard error of the pooled mean: sd of the replications' route means (over
// replications where the route had arrivals, n − 1 in the denominator) / √n. NaN where fewer than
// two replications had arrivals on the route (R = 1: everywhere).
std::vector<double> route_standard_errors(const std::vector<RouteCosts>& runs, int n_routes);

// Numerators and denominator of one class's gaps, so that classes can be summed.
struct GapTerms {
  double excess = 0.0;       // Σ f_r (t_r − t_min)
  double significant = 0.0;  // Σ (f_r − probe) max(0, (t_r − t_min) − z·√(SE_r² + SE_min²))
  double band = 0.0;         // Σ_{r ≠ fastest} (f_r − probe) z·√(SE_r² + SE_min²): what noise alone can make
  double total = 0.0;        // Σ f_r t_r
  bool any = false;          // some loaded route had a time
  bool noise_known = false;  // the fastest route and every other loaded route have a standard error
};

// Over routes with f_r > 0 and a known time; an unknown standard error counts as 0 (the deviation
// counts in full), so without replications' spread the significant gap is the raw gap. `probe`
// pedestrians per route (the better methods' min_pedestrians_per_route) are kept there by the
// method, not chosen: the significant excess and the band weigh each route by f_r − probe (a route
// with only its probe adds nothing), the raw excess and the total by f_r.
GapTerms gap_terms(const std::vector<int>& counts, const std::vector<double>& times,
                   const std::vector<double>& standard_errors, double z = kGapNoiseZ, int probe = 0);

struct GapMeasures {
  double raw = 0.0;          // relative gap (as relative_gap())
  double significant = 0.0;  // only deviations the replications can tell from noise
  double noise_floor = 0.0;  // band / total: the raw gap noise alone could produce (z standard errors); NaN if unknown
};

// Sums the terms (one per class) and divides; NaN raw and significant gap when no class had a time.
GapMeasures gap_measures(const std::vector<GapTerms>& terms);

}  // namespace pedroute
