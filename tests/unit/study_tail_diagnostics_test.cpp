// Tail diagnostics: Spearman's ρ against hand-computed values, and the speed/arrival diagnostics, the
// sorting by speed at a line and door discharge on hand-made run results.
#include <cmath>

#include <gtest/gtest.h>

#include "study/tail_diagnostics.hpp"

namespace pedroute {
namespace {

TEST(Spearman, MonotoneRelationsGivePlusOrMinusOne) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4, 5}, {2, 4, 8, 16, 32}), 1.0);  // any increasing map
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4, 5}, {9, 7, 5, 3, 1}), -1.0);
}

TEST(Spearman, MatchesTheTextbookFormulaWithoutTies) {
  // ρ = 1 − 6 Σd²/(n(n² − 1)); ranks y = (2, 1, 4, 3, 5): Σd² = 4, ρ = 1 − 24/120 = 0.8.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {20, 10, 40, 30, 50}), 0.8, 1e-12);
}

TEST(Spearman, TiesShareTheirAverageRank) {
  // x ranks (1.5, 1.5, 3, 4), y ranks (1, 2, 3, 4): Pearson of the ranks = 0.9486832980505138.
  EXPECT_NEAR(spearman({1, 1, 2, 3}, {1, 2, 3, 4}), 0.9486832980505138, 1e-12);
  EXPECT_TRUE(std::isnan(spearman({1, 1, 1}, {1, 2, 3})));  // constant variable
  EXPECT_TRUE(std::isnan(spearman({1, 2}, {1, 2})));        // too few pairs
}

TEST(TailDiagnostics, SlowestLastGivesMinusOneAndALowSpeedRatio) {
  RunResult r;
  for (int k = 0; k < 20; ++k) {
    PedestrianRecord p;
    p.id = k;
    p.v0 = 1.5 - 0.05 * k;       // slower ...
    p.arrival_s = 10.0 + 2.0 * k;  // ... arrive later
    r.pedestrians.push_back(p);
  }
  PedestrianRecord stuck;  // never arrived: ignored
  stuck.v0 = 3.0;
  r.pedestrians.push_back(stuck);
  const TailDiagnostics d = tail_diagnostics(r);
  EXPECT_DOUBLE_EQ(d.speed_arrival_correlation, -1.0);
  // Last 10 % = the two slowest, v0 0.60 and 0.55; mean of all 20 = 1.025.
  EXPECT_NEAR(d.last_decile_speed_ratio, 0.575 / 1.025, 1e-12);
}

TEST(SpeedSorting, FastestFirstGivesMinusOneAndItsFifthsMeans) {
  // 10 pedestrians; pedestrian k (v0 1.0 + 0.1 k) first crosses at 20 − k s, so the fastest cross first.
  // Pedestrian 3 is pushed back across the line and forward again later: its first crossing counts.
  // Pedestrian 10 never crosses: ignored.
  RunResult r;
  LineCounts line;
  for (int k = 0; k < 11; ++k) {
    PedestrianRecord p;
    p.id = k, p.v0 = 1.0 + 0.1 * k;
    r.pedestrians.push_back(p);
    if (k < 10) line.crossings.push_back({20.0 - k, k, +1});
  }
  line.crossings.push_back({17.5, 3, -1});
  line.crossings.push_back({18.5, 3, +1});
  r.lines.push_back(line);
  const SpeedSorting s = speed_sorting(r, 0);
  EXPECT_DOUBLE_EQ(s.rho, -1.0);
  EXPECT_NEAR(s.first_fifth_v0, 0.5 * (1.9 + 1.8), 1e-12);  // the first two across
  EXPECT_NEAR(s.last_fifth_v0, 0.5 * (1.0 + 1.1), 1e-12);   // the last two
  // Fewer than 5 across: ρ as far as it goes, the fifths undefined.
  r.lines[0].crossings.resize(4);
  EXPECT_TRUE(std::isnan(speed_sorting(r, 0).first_fifth_v0));
}

TEST(DoorDischarge, ConstantHeadwayGivesItsFlowAndIgnoresBackwardCrossings) {
  RunResult r;
  LineCounts line;
  line.name = "door";
  for (int k = 0; k < 50; ++k) line.crossings.push_back({5.0 + 0.5 * k, k, +1});  // 2 P/s
  line.crossings.push_back({7.2, 99, -1});
  r.lines.push_back(line);
  r.lines.push_back(LineCounts{"unused", 0, 0, {}});
  const std::vector<DoorDischarge> d = door_discharge(r);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].crossings, 50);
  EXPECT_NEAR(d[0].flow_p_s, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(d[0].first_s, 5.0);
  EXPECT_DOUBLE_EQ(d[0].last_s, 29.5);
  EXPECT_EQ(d[1].crossings, 0);
  EXPECT_EQ(d[1].flow_p_s, 0.0);
}

}  // namespace
}  // namespace pedroute
