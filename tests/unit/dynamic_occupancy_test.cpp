// The dynamic potential's occupancy keeps g's meaning: a dense group is a solid
// obstacle of slowness 1 + g, so crossing a standing block across a corridor costs g seconds per
// metre of block more than the empty corridor, whatever the cell size; a moving block costs
// g(1 − h) walking to the goal and g(1 + h) walking against it (spec §7; Kretz et al. 2011).
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "dynamic/dynamic_potential.hpp"
#include "../support/dynamic_test_support.hpp"

namespace pedroute {
namespace {

Polygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

// Corridor 24 m × 3 m (a whole number of cells of 0.15, 0.3 and 0.5 m), destination x ∈ [23, 24].
// The block fills x ∈ [12, 16] across the whole width, so no path avoids it.
struct Corridor {
  Geometry geometry;
  Polygon destination = rect(23.0, 0.0, 24.0, 3.0);
  static constexpr double kBlockX0 = 12.0, kDepth = 4.0, kWidth = 3.0;
  Corridor() {
    geometry.walkable.push_back(rect(0, 0, 24.0, kWidth));
    geometry.areas.push_back({"exit", AreaKind::Destination, destination});
  }
};

using test::Crowd;
using test::static_field;

// cols × rows bodies on a lattice over the block, each jittered by up to ±0.1 m (deterministic LCG),
// radii 0.20–0.25 m (the model's range), velocity `speed_along` × v0 along the static direction
// (−1: to the goal at v0, 0: standing, +1: against it at v0).
Crowd block(int cols, int rows, double speed_along, const DistanceField& s) {
  std::uint32_t state = 2024u;
  auto uniform = [&] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  Crowd c;
  const double ax = Corridor::kDepth / cols, ay = Corridor::kWidth / rows;
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      const Vec2 p{Corridor::kBlockX0 + (i + 0.5) * ax + 0.2 * (uniform() - 0.5), (j + 0.5) * ay + 0.2 * (uniform() - 0.5)};
      const double v0 = 1.3;
      c.id.push_back(static_cast<int>(c.id.size()));
      c.destination.push_back(0);
      c.position.push_back(p);
      c.velocity.push_back(-speed_along * v0 * s.direction(p));
      c.v0.push_back(v0);
      c.radius.push_back(0.20 + 0.05 * uniform());
    }
  return c;
}

// Added travel time per metre of block [s/m]: T through the block minus T of the empty corridor,
// 4 m upstream of it on the centre line, divided by the depth.
double delay_per_metre(double cell_size, Occupancy occupancy, int cols, int rows, double speed_along) {
  const Corridor cor;
  const GridSettings gs;  // wall penalty on, as in a scenario
  const DistanceField s = static_field(cor.geometry, cor.destination, gs);
  DynamicPotentialSettings st;
  st.cell_size = cell_size;
  st.occupancy = occupancy;
  const DynamicPotentialSetup setup = dynamic_potential_setup(cor.geometry, cor.destination, st, gs);
  DynamicPotential dp(setup, s);
  const Vec2 probe{Corridor::kBlockX0 - 4.0, 0.5 * Corridor::kWidth};
  dp.update(Crowd{}.view(), 0);
  const double empty = dp.travel_time().value(probe);
  dp.update(block(cols, rows, speed_along, s).view(), 0);
  return (dp.travel_time().value(probe) - empty) / Corridor::kDepth;
}

struct Density {
  double per_m2;
  int cols, rows;  // cols × rows = per_m2 × 12 m²
};
constexpr Density kDensities[] = {{2.5, 6, 5}, {3.0, 6, 6}, {5.0, 10, 6}};
constexpr double kCellSizes[] = {0.15, 0.3, 0.5};

// The definition: a standing dense group costs g per metre. Band (0.8–1.1)·g: the smoothed edges of
// the block add a little (the kernel spreads a saturated block by up to a few tenths of a metre), the
// jitter leaves thin spots that the front may cut through; either is a fraction of a 4 m block.
TEST(DynamicOccupancy, StandingBlockCostsGPerMetreAtEveryCellSize) {
  const double g = DynamicPotentialSettings{}.g;
  for (double h : kCellSizes)
    for (const Density& d : kDensities) {
      const double per_m = delay_per_metre(h, Occupancy::Density, d.cols, d.rows, 0.0);
      std::printf("density occupancy, cell %.2f m, %.1f P/m2: %.3f s/m = %.2f g\n", h, d.per_m2, per_m, per_m / g);
      EXPECT_GE(per_m, 0.8 * g) << "cell " << h << " m, " << d.per_m2 << " P/m2";
      EXPECT_LE(per_m, 1.1 * g) << "cell " << h << " m, " << d.per_m2 << " P/m2";
    }
}

// Below the saturation density the cost falls with the density (φ = ρ/ρ_sat): a standing block at
// 1 P/m² (bodies 1 m apart, further than the kernel's 0.7 m reach of each other's centres) costs well
// under g, and less than at 2 P/m². Not exactly ρ/ρ_sat·g: between bodies 1 m apart the smoothed
// density dips and the front takes the dips, so the check is an ordering and an upper bound.
TEST(DynamicOccupancy, SparseBlockCostsLessThanADenseOne) {
  const DynamicPotentialSettings st;
  for (double h : kCellSizes) {
    const double one = delay_per_metre(h, Occupancy::Density, 4, 3, 0.0);   // 1 P/m²
    const double two = delay_per_metre(h, Occupancy::Density, 6, 4, 0.0);   // 2 P/m²
    std::printf("cell %.2f m: 1 P/m2 %.3f s/m = %.2f g (rho/rho_sat = %.2f), 2 P/m2 %.3f s/m = %.2f g (%.2f)\n", h, one,
                one / st.g, 1.0 / st.saturation_density, two, two / st.g, 2.0 / st.saturation_density);
    EXPECT_LT(one, 1.0 / st.saturation_density * st.g * 1.1);
    EXPECT_LT(one, two);
    EXPECT_LT(two, st.g);
  }
}

// The direction term as the formula gives it (1 + g(1 + h·cos)): walking to the goal at v0 the
// block costs g(1 − h) = 0.45 s/m, against it g(1 + h) = 2.55 s/m. Same band as the standing block,
// for the same reasons (the density part is the same; only the mean g(1 + h·cos) differs).
TEST(DynamicOccupancy, MovingBlockCostsTheDirectionTerm) {
  const DynamicPotentialSettings st;
  for (double h : kCellSizes)
    for (const Density& d : {kDensities[0], kDensities[2]}) {
      const double with = delay_per_metre(h, Occupancy::Density, d.cols, d.rows, -1.0);
      const double against = delay_per_metre(h, Occupancy::Density, d.cols, d.rows, 1.0);
      std::printf("cell %.2f m, %.1f P/m2: to the goal %.3f s/m (g(1-h) = %.3f), against %.3f s/m (g(1+h) = %.3f)\n", h,
                  d.per_m2, with, st.g * (1 - st.h), against, st.g * (1 + st.h));
      EXPECT_GE(with, 0.8 * st.g * (1 - st.h));
      EXPECT_LE(with, 1.1 * st.g * (1 - st.h));
      EXPECT_GE(against, 0.8 * st.g * (1 + st.h));
      EXPECT_LE(against, 1.1 * st.g * (1 + st.h));
    }
}

// The earlier body-disc rules for comparison (docs/dynamic-potential.md): they depend on the cell
// size, which is why they are not the default. Checked only for that dependence: on 0.15 m cells the
// front threads between the bodies (well under g), on 0.5 m cells a body covers whole cells.
TEST(DynamicOccupancy, BodyDiscRulesDependOnTheCellSize) {
  const double g = DynamicPotentialSettings{}.g;
  for (Occupancy o : {Occupancy::BodyCentre, Occupancy::BodyOverlap}) {
    double at[3];
    for (int k = 0; k < 3; ++k) {
      at[k] = delay_per_metre(kCellSizes[k], o, kDensities[1].cols, kDensities[1].rows, 0.0);
      std::printf("%s, cell %.2f m, 3 P/m2: %.3f s/m = %.2f g\n", occupancy_name(o), kCellSizes[k], at[k], at[k] / g);
    }
    EXPECT_LT(at[0], 0.8 * g) << occupancy_name(o);
    EXPECT_GT(at[2] - at[0], 0.2 * g) << occupancy_name(o);
  }
}

}  // namespace
}  // namespace pedroute
