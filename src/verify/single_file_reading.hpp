// verify: how rimea-16 runs the model's single file and reads it against the experiments' band
// (verify/single_file_band.hpp): the ring, its numbers of walkers and seeds, and the samples judged bin by
// bin. verify's rimea-16 and bench/rimea16_seed_sets (the verdict over disjoint seed sets) share it.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "model/pedestrian_type.hpp"
#include "sim/periodic_corridor.hpp"
#include "verify/single_file_band.hpp"

namespace pedroute::verify {

// The ring: the experiments' oval's length, the narrowest corridor the bodies fit (single_file_ring_width_m),
// free speeds of persons who could pass one another (persons_free_speeds), 120 s to settle from the lattice
// start (the fastest need up to a lap of relative motion to close up behind the slowest), 60 s measured,
// every walker sampled every 0.5 s.
PeriodicCorridor single_file_ring(const PedestrianType& body, double time_step_s);

// The rings' numbers of walkers: the CroMa runs' 4 ... 24, then the same step up to what a file of the
// default bodies holds.
std::span<const int> single_file_walkers();

// Seeds per ring, in both modes. The edge bins hold few independent walkers per seed (at 0.2-0.4 P/m the
// ends of a closed-up ring of 8, at 2.8-3.2 P/m compressed transients), so a verdict on few seeds is a
// draw: bench/rimea16_seed_sets shows 4 of 10 disjoint 3-seed sets failing one edge bin, each a
// different one, and none of 4 disjoint 10-seed sets (the minimum for a band). On 20 seeds the
// 3.4-3.6 P/m bin reaches kMinSamplesPerBin and fails (docs/verification.md, rimea-16).
inline constexpr int kSingleFileSeeds = 10;

// The comparator's smallest number of points for a bin's percentiles (SingleFileComparator's default N).
inline constexpr std::size_t kMinSamplesPerBin = 50;

// The band's bin holding a line density; nullptr beyond the band.
const SingleFileBin* single_file_bin_of(double line_density);

// One bin of the band as the model's samples fill it: their number, and, when there are at least
// kMinSamplesPerBin (judged), their 10/50/90 % speeds and whether the median lies in the band's 10-90 %.
struct SingleFileBinReading {
  const SingleFileBin* bin;
  std::size_t samples;
  bool judged;
  double m10, m50, m90;
  bool pass;
};
// Every bin with at least one sample, in the band's order; negative speeds are dropped, as the band's
// derivation drops the experiments' (scripts/rimea16_band).
std::vector<SingleFileBinReading> read_single_file(std::span<const LineSample> samples);

}  // namespace pedroute::verify
