#include "common/apportion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace pedroute {

std::vector<int> counts_from_shares(const std::vector<double>& shares, int total) {
  std::vector<int> counts(shares.size(), 0);
  if (shares.empty() || total <= 0) return counts;
  double sum = 0.0;
  for (double s : shares) sum += std::max(0.0, s);
  if (!(sum > 0.0)) throw std::invalid_argument("counts_from_shares: shares must have a positive sum");
  std::vector<double> frac(shares.size());
  int assigned = 0;
  for (std::size_t r = 0; r < shares.size(); ++r) {
    const double exact = total * std::max(0.0, shares[r]) / sum;
    counts[r] = static_cast<int>(std::floor(exact));
    frac[r] = exact - counts[r];
    assigned += counts[r];
  }
  // Largest remainder; ties go to the lower index.
  std::vector<std::size_t> order(shares.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frac[a] > frac[b]; });
  for (std::size_t k = 0; assigned < total; k = (k + 1) % order.size(), ++assigned) ++counts[order[k]];
  // Rounding of total·s/sum can push a floor one above the exact quota: take it back from the largest.
  while (assigned > total) {
    --*std::max_element(counts.begin(), counts.end());
    --assigned;
  }
  return counts;
}

}  // namespace pedroute
