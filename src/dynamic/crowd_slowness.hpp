// dynamic: the slowness the crowd adds to the cells of the dynamic potential's grid (spec §7;
// Kretz et al. 2011, arXiv:1107.2004; docs/dynamic-potential.md "Occupancy").
// The reference tool defines g as the delay of a dense group a pedestrian must walk around, so a
// dense group must cost 1 + g per metre whatever the cell size. With Occupancy::Density (default)
// the bodies are smoothed over a kernel of fixed physical radius into a density ρ, and a cell's
// added slowness is min(1, ρ/ρ_sat) times the kernel-weighted mean of the pedestrians' own
// g·(1 + h·cos) terms: a group at or above ρ_sat is a solid obstacle of slowness 1 + g (standing),
// and a sparse crowd slows down in proportion to its density. The two body-disc rules are kept
// for comparison (bench/dynamic_variants.sh).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "field/grid.hpp"
#include "dynamic/dynamic_settings.hpp"

namespace pedroute {

// One pedestrian as the field sees it: where, how big, and its added slowness g·(1 + h·cos) ≥ 0.
struct BodyDelay {
  Vec2 position;
  double radius;
  double extra;
};

// Boundary correction of the density kernel (Occupancy::Density): per cell the walkable share of
// the kernel around it (1 where the kernel lies wholly on walkable cells, and everywhere for the
// body-disc rules). Depends on the grid and settings only, so it is computed once per scenario.
std::vector<double> kernel_coverage(const Grid& grid, const DynamicPotentialSettings& settings);

class CrowdSlowness {
 public:
  CrowdSlowness() = default;
  // grid: the dynamic potential's coarse grid; settings: occupancy rule, ρ_sat, kernel radius;
  // coverage: kernel_coverage(grid, settings). Grid and coverage must outlive this object.
  CrowdSlowness(const Grid& grid, const DynamicPotentialSettings& settings, std::span<const double> coverage);

  // slowness = base + the crowd's added slowness, per cell; base is +∞ where not walkable (kept).
  // Independent of the order of `bodies`; allocates nothing after the first call.
  void apply(std::span<const BodyDelay> bodies, std::span<const double> base, std::vector<double>& slowness);
  // Occupancy::Density: the pedestrians the last apply() put on cell idx, and their density there
  // (boundary-corrected, P/m²). 0 for the body-disc rules.
  double people(int idx) const;
  double density(int idx) const;

 private:
  void stamp_density(const BodyDelay& body);
  void stamp_disc(const BodyDelay& body, std::span<const double> base, std::vector<double>& slowness) const;

  GridSpec spec_;
  std::span<const std::uint8_t> walkable_;
  DynamicPotentialSettings settings_;
  std::span<const double> coverage_;  // walkable share of the kernel around each cell (boundary correction)
  // Sums in fixed point (2^-40 units), so that they are exact and do not depend on the bodies' order.
  std::vector<std::int64_t> mass_;      // Σ normalised kernel weights (bodies in the cell)
  std::vector<std::int64_t> weighted_;  // Σ normalised kernel weights × extra
};

// Smoothing kernel (biweight, compact support R): (1 − d²/R²)² for d < R, else 0. Unnormalised;
// every body's weights are normalised over the cells they fall on, so the cell size does not
// change a body's mass.
inline double biweight(double d2, double r2) {
  const double u = 1.0 - d2 / r2;
  return u > 0.0 ? u * u : 0.0;
}

}  // namespace pedroute
