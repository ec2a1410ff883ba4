#include "verify/single_file_reading.hpp"

#include <cmath>

#include "verify/statistics.hpp"
#include "verify/verdict.hpp"

namespace pedroute::verify {

PeriodicCorridor single_file_ring(const PedestrianType& body, double time_step_s) {
  PeriodicCorridor ring;
  ring.length_m = single_file_experiment_ring_length_m();
  ring.radius_min = body.radius_min, ring.radius_max = body.radius_max;
  ring.width_m = single_file_ring_width_m(ring.radius_max);
  ring.dt_s = time_step_s;
  ring.warmup_s = 120.0;
  ring.measure_s = 60.0;
  const FreeSpeeds free = persons_free_speeds();
  ring.v0_mean = free.mean;
  ring.v0_sd = free.sd;
  ring.sample_every_s = 0.5;
  return ring;
}

std::span<const int> single_file_walkers() {
  static constexpr int kWalkers[] = {4, 8, 12, 16, 20, 24, 28, 31};
  return kWalkers;
}

const SingleFileBin* single_file_bin_of(double line_density) {
  for (const SingleFileBin& b : single_file_band())
    if (line_density >= b.rho_min && line_density < b.rho_max) return &b;
  return nullptr;
}

std::vector<SingleFileBinReading> read_single_file(std::span<const LineSample> samples) {
  const std::span<const SingleFileBin> bins = single_file_band();
  std::vector<std::vector<double>> by_bin(bins.size());  // one pass over the samples
  for (const LineSample& s : samples)
    if (const SingleFileBin* b = single_file_bin_of(s.line_density); b != nullptr && s.speed >= 0.0)
      by_bin[static_cast<std::size_t>(b - bins.data())].push_back(s.speed);
  std::vector<SingleFileBinReading> out;
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const std::vector<double>& speeds = by_bin[k];
    if (speeds.empty()) continue;
    SingleFileBinReading r{&bins[k], speeds.size(), speeds.size() >= kMinSamplesPerBin, NAN, NAN, NAN, false};
    if (r.judged) {
      r.m10 = percentile(speeds, 10), r.m50 = percentile(speeds, 50), r.m90 = percentile(speeds, 90);
      r.pass = holds(r.m50, bins[k].v10, bins[k].v90);  // as the report's check
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace pedroute::verify
