// The periodic corridor (sim/periodic_corridor.hpp) and Weidmann's relation, for the
// fundamental-diagram tests and bench/fd_sweep.
#pragma once

#include <cmath>

#include "sim/periodic_corridor.hpp"

namespace pedroute::test {

using pedroute::FdPoint;
using pedroute::periodic_fd;
using pedroute::PeriodicCorridor;

// Weidmann (1993): v(ρ) = 1.34·(1 − exp(−1.913·(1/ρ − 1/5.4))).
inline double weidmann_speed(double rho) { return 1.34 * (1.0 - std::exp(-1.913 * (1.0 / rho - 1.0 / 5.4))); }

}  // namespace pedroute::test
