// Exit choice by the dynamic potential's capacity estimate, at the level of the simulation: a dense
// crowd in a 20 m × 20 m room with an exit in the middle of each wall, two of them 2.4 m wide and two
// 1.2 m (verify's exit-widths layout). Reference: the fluid model of a balanced evacuation (every
// queue empties at the same time), whose shares are proportional to the exits' capacities: 2/3
// through the wide exits. The reference
// definition of the dynamic potential prices a queue per metre whatever its door and sends barely
// more than the nearest-exit share (1/2) through the wide exits (the negative control).
#include <gtest/gtest.h>

#include <cstdio>

#include "scenario/scenario.hpp"
#include "sim/simulation.hpp"
#include "verify/layouts.hpp"

namespace pedroute {
namespace {

double wide_share(QueueEstimate queue, int seeds) {
  const Scenario sc = verify::unequal_exit_room(350, queue, "unequal-exits");
  const World world = build_world(sc, /*with_dynamic_potential=*/true);
  const int west = world.area_index("west"), east = world.area_index("east");
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    RunOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.dynamic_potential = true;
    const RunResult r = simulate(world, o);
    int wide = 0, arrived = 0;
    for (const PedestrianRecord& p : r.pedestrians) {
      if (p.exit < 0) continue;
      ++arrived;
      wide += p.exit == west || p.exit == east;
    }
    EXPECT_EQ(arrived, 350) << "seed " << seed;
    sum += static_cast<double>(wide) / arrived;
  }
  return sum / seeds;
}

TEST(DynamicCapacity, WideExitsCarryTheirShareOfTheCapacity) {
  const double capacity = wide_share(QueueEstimate::Capacity, 5);
  const double reference = wide_share(QueueEstimate::Reference, 5);
  std::printf("share through the wide exits over 5 seeds: capacity estimate %.3f, reference %.3f (fluid model 0.667)\n",
              capacity, reference);
  EXPECT_NEAR(capacity, 2.0 / 3.0, 0.05);
  EXPECT_LT(reference, 0.6);
}

}  // namespace
}  // namespace pedroute
