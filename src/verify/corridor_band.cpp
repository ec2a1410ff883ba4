#include "verify/corridor_band.hpp"

namespace pedroute::verify {

std::span<const CorridorBin> corridor_experiment_band() {
  // rho, v10, v50, v90: docs/data/uo-corridor-band.csv, whose header names the source.
  static constexpr CorridorBin kBand[] = {
      {0.2778, 1.180, 1.343, 1.560},
      {0.5556, 1.202, 1.381, 1.538},
      {0.8333, 1.126, 1.343, 1.500},
      {1.1111, 0.975, 1.179, 1.412},
      {1.3889, 0.902, 1.054, 1.250},
      {1.6667, 0.626, 0.967, 1.115},
      {1.9444, 0.537, 0.845, 1.017},
      {2.2222, 0.407, 0.584, 0.850},
      {2.5000, 0.340, 0.439, 0.627},
      {2.7778, 0.311, 0.369, 0.456},
      {3.0556, 0.297, 0.345, 0.401},
      {3.3333, 0.297, 0.336, 0.369},
      {3.6111, 0.283, 0.331, 0.364},
  };
  return kBand;
}

std::optional<CorridorBin> corridor_experiment_band_at(double rho) {
  const auto band = corridor_experiment_band();
  for (std::size_t k = 1; k < band.size(); ++k) {
    const CorridorBin& a = band[k - 1];
    const CorridorBin& b = band[k];
    if (rho < a.rho || rho > b.rho) continue;
    const double t = (rho - a.rho) / (b.rho - a.rho);
    const auto mix = [t](double u, double v) { return u + t * (v - u); };
    return CorridorBin{rho, mix(a.v10, b.v10), mix(a.v50, b.v50), mix(a.v90, b.v90)};
  }
  return std::nullopt;
}

}  // namespace pedroute::verify
