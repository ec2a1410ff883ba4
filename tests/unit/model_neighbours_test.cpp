// model/neighbours.hpp: NeighbourGrid::nearest (k nearest, with and without the search hint) and
// nearest_within (the block scan used with the hint) against brute force, including agents outside
// the grid's box (clamped into border cells) and a dense cluster with exact distance ties (order by index).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "model/neighbours.hpp"

namespace pedroute {
namespace {

void expect_brute_force(const std::vector<Vec2>& pos, const NeighbourGrid& grid, int a, int k, double cut) {
  std::vector<std::pair<double, int>> all;
  for (int b = 0; b < static_cast<int>(pos.size()); ++b) {
    if (b == a) continue;
    const double dx = pos[a].x - pos[b].x, dy = pos[a].y - pos[b].y, d2 = dx * dx + dy * dy;
    if (d2 <= cut * cut) all.push_back({d2, b});
  }
  std::sort(all.begin(), all.end());
  Neighbour out[32];
  const int n = grid.nearest_within(a, k, cut, out);
  ASSERT_EQ(n, std::min<int>(k, static_cast<int>(all.size()))) << a;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(out[i].index, all[i].second);
    EXPECT_EQ(out[i].dist2, all[i].first);
  }
}

TEST(NeighbourGridWithin, MatchesBruteForce) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> ux(-1.5, 21.5), uy(-1.5, 9.5);  // some outside the box
  std::vector<Vec2> pos(900);
  for (auto& p : pos) p = {ux(gen), uy(gen)};
  NeighbourGrid grid({{0, 0}, {20, 8}}, 1.0);
  grid.build(pos);
  for (int k : {1, 8, 20})
    for (double cut : {0.3, 1.1, 2.7, 1e300})  // 1e300: the block clamped before the int conversion
      for (int a = 0; a < 900; a += 5) expect_brute_force(pos, grid, a, k, cut);
}

TEST(NeighbourGridWithin, TiesAreOrderedByIndex) {
  // A square lattice: many neighbours at exactly equal distances.
  std::vector<Vec2> pos;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) pos.push_back({0.25 + 0.5 * i, 0.25 + 0.5 * j});
  NeighbourGrid grid({{0, 0}, {6, 6}}, 1.0);
  grid.build(pos);
  for (int k : {4, 8, 12})
    for (int a = 0; a < static_cast<int>(pos.size()); a += 3) expect_brute_force(pos, grid, a, k, 1.0);
}

TEST(NeighbourGrid, MatchesBruteForceKNearest) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> ux(0.0, 30.0), uy(0.0, 12.0);
  std::vector<Vec2> pos(700);
  for (auto& p : pos) p = {ux(gen), uy(gen)};
  NeighbourGrid grid({{0, 0}, {30, 12}}, 1.0);
  grid.build(pos);
  for (int k : {1, 8, 20}) {
    // Up to a radius far past the grid (1e300, which the format allows: found by the run fuzzer,
    // whose ring count then overflowed an int and the search found nobody).
    for (double radius : {0.7, 2.0, 5.0, 1e6, 1e300}) {
      for (int a = 0; a < 700; a += 7) {
        std::vector<std::pair<double, int>> all;
        for (int b = 0; b < 700; ++b) {
          if (b == a) continue;
          const double dx = pos[a].x - pos[b].x, dy = pos[a].y - pos[b].y, d2 = dx * dx + dy * dy;
          if (d2 <= radius * radius) all.push_back({d2, b});
        }
        std::sort(all.begin(), all.end());
        Neighbour out[32];
        const int n = grid.nearest(a, k, radius, out);
        ASSERT_EQ(n, std::min<int>(k, static_cast<int>(all.size())));
        for (int i = 0; i < n; ++i) {
          EXPECT_EQ(out[i].index, all[i].second);
          EXPECT_DOUBLE_EQ(out[i].dist2, all[i].first);
        }
      }
    }
  }
}

TEST(NeighbourGrid, HintNeverChangesTheResult) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> ux(0.0, 20.0), uy(0.0, 10.0), uh(0.0, 3.0);
  std::vector<Vec2> pos(400);
  for (auto& p : pos) p = {ux(gen), uy(gen)};
  NeighbourGrid grid({{0, 0}, {20, 10}}, 1.0);
  grid.build(pos);
  for (int a = 0; a < 400; ++a) {
    Neighbour exact[32], hinted[32];
    const int n = grid.nearest(a, 8, 5.0, exact);
    const int m = grid.nearest(a, 8, 5.0, uh(gen), hinted);  // hints too small and too large
    ASSERT_EQ(n, m);
    for (int i = 0; i < n; ++i) EXPECT_EQ(exact[i].index, hinted[i].index);
  }
}

}  // namespace
}  // namespace pedroute
