// Sample statistics of a set of values: the one mean / standard deviation every report uses.
#pragma once

#include <cmath>
#include <vector>

namespace pedroute {

// NaN where undefined: mean of none, sd of fewer than two. sd is the sample standard deviation
// (n − 1), computed in two passes (no cancellation for large, similar values).
struct SampleStats {
  int count = 0;
  double mean = NAN;
  double sd = NAN;
  double max = NAN;
};

SampleStats sample_stats(const std::vector<double>& values);

}  // namespace pedroute
