// verify: a corridor experiment's fundamental diagram, the speed band of the Jülich "UO" runs per
// density, shown beside Weidmann's relation wherever the model's speed-density relation is judged.
#pragma once

#include <optional>
#include <span>

namespace pedroute::verify {

// Speed percentiles of the experiment's frames with `rho` P/m² in the measurement area (m/s).
struct CorridorBin {
  double rho, v10, v50, v90;
};

// docs/data/uo-corridor-band.csv: Zhang et al. (2011), corridor 1.8 m wide, classic density in a
// 3.6 m² area (derived by scripts/corridor_fd_band from the trajectories PedPy ships; a unit test
// checks that the two agree). Densities are N / 3.6 for N = 1 … 13 people in the area.
std::span<const CorridorBin> corridor_experiment_band();

// The band at `rho`, linear between the two neighbouring densities of the table; nothing outside it.
std::optional<CorridorBin> corridor_experiment_band_at(double rho);

}  // namespace pedroute::verify
