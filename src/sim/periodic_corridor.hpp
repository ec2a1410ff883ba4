// sim: a periodic straight corridor — the Social Force Model on its own (no fields, no demand),
// desired direction +x, the x coordinate wrapped at the corridor's length. Pedestrians within a
// search radius of either end are copied as ghosts across the seam each step, so every pedestrian
// sees exactly the neighbours it would see in an endless corridor (the model reacts to the k nearest
// within `search_radius`). Density is then exact (N / (L·W)) and the speed is measured in the steady
// state, as a fundamental diagram is defined, instead of in a finite block that a rarefaction wave
// eats from its front. The fundamental-diagram validation and verify's rimea-16 (a ring of one
// file) run it.
#pragma once

#include <cstdint>
#include <vector>

#include "model/parameters.hpp"
#include "model/pedestrian_type.hpp"

namespace pedroute {

struct PeriodicCorridor {
  double length_m = 60.0;
  double width_m = 3.0;
  double dt_s = 0.05;
  double warmup_s = 40.0;   // from the lattice start to the steady state
  double measure_s = 40.0;  // averaging window
  double v0_mean = 1.34, v0_sd = 0.26;  // Weidmann (1993) free speeds, normal, clipped to [0.3, 2.5]
  double radius_min = PedestrianType{}.radius_min, radius_max = PedestrianType{}.radius_max;
  // One file only (a ring): every sample_every_s of the averaging window, each walker's line density and
  // speed, measured as single-file experiments are (see LineSample). 0 = none.
  double sample_every_s = 0.0;
};

// One walker at one instant of a single file, as the Jülich single-file collection measures it: the 1-D
// Voronoi line density 2 / (x_front - x_behind), the walker's cell reaching halfway to each neighbour, and
// the speed along the corridor over a window of LineSample::window_s centred on the instant.
struct LineSample {
  static constexpr double window_s = 0.6;  // ±5 frames at 16 fps, as PedPy's individual speed (≈ 0.625 s)
  double line_density;                     // P/m
  double speed;                            // m/s
};

struct FdPoint {
  double density;        // P/m², exact
  double speed;          // mean velocity along the corridor over agents and time [m/s]
  double axis_offset_m;  // mean distance of the centres from the corridor's axis (one file: ≈ 0)
  double slowest_v0;     // the smallest free speed drawn (it leads a file that cannot pass) [m/s]
  std::vector<LineSample> line_samples;  // when PeriodicCorridor::sample_every_s > 0 (one file)
};

// ρ·L·W pedestrians start on a jittered hexagonal lattice (rows along the corridor), walk for
// warmup_s, then are averaged over measure_s. A pure function of its arguments.
FdPoint periodic_fd(double rho, std::uint64_t seed, const SocialForceParams& params, const PeriodicCorridor& c = {});

}  // namespace pedroute
