// verify: RiMEA 16's reference, the speed band of single-file experiments per line-density bin.
#pragma once

#include <span>

namespace pedroute::verify {

// Speed percentiles of the experiments in one line-density bin [rho_min, rho_max) (P/m, m/s).
struct SingleFileBin {
  double rho_min, rho_max, v10, v50, v90;
};

// docs/data/rimea16-band.csv (derived by scripts/rimea16_band from the Jülich single-file
// collection; a unit test checks that the two agree).
std::span<const SingleFileBin> single_file_band();

}  // namespace pedroute::verify
