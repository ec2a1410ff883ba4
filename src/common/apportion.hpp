// Share → count rounding: the one largest-remainder split that scenario route shares, the
// simulation's demand and the assignment's loads all use, so a share vector means the same counts
// everywhere.
#pragma once

#include <vector>

namespace pedroute {

// Largest-remainder split of `total` into counts proportional to `shares` (negative shares count as 0;
// ties go to the lower index; sum = total exactly). Throws std::invalid_argument if no share is positive.
std::vector<int> counts_from_shares(const std::vector<double>& shares, int total);

}  // namespace pedroute
